// core/progress: format_duration's three forms and its "?" for unknown times;
// Progress prints the first update, the last step always, at most one line per
// min_interval in between, an ETA only when the total is known, and a final
// "done in" line.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/log.hpp"
#include "core/progress.hpp"

namespace {
std::vector<std::string> lines(const std::ostringstream& out) {
  std::vector<std::string> l;
  std::stringstream ss(out.str());
  std::string s;
  while (std::getline(ss, s)) l.push_back(s);
  return l;
}
}  // namespace

TEST(Progress, FormatDuration) {
  EXPECT_EQ(fsi::format_duration(0.0), "0.0s");
  EXPECT_EQ(fsi::format_duration(12.34), "12.3s");
  EXPECT_EQ(fsi::format_duration(59.94), "59.9s");
  EXPECT_EQ(fsi::format_duration(185.0), "3m05s");
  EXPECT_EQ(fsi::format_duration(3599.4), "59m59s");
  EXPECT_EQ(fsi::format_duration(3720.0), "1h02m");
  EXPECT_EQ(fsi::format_duration(-1.0), "?");
  EXPECT_EQ(fsi::format_duration(NAN), "?");
  EXPECT_EQ(fsi::format_duration(INFINITY), "?");
}

TEST(Progress, PrintsFirstAndLastAndThrottlesBetween) {
  std::ostringstream out;
  const auto saved = fsi::log::level();
  fsi::log::set_sink(out);
  fsi::log::set_level(fsi::log::Level::info);
  {
    // An interval far longer than the test: only the first and the last step print.
    fsi::Progress p("solve", 50, 3600.0);
    for (long s = 1; s <= 50; ++s) p.update(s, 1.0 / static_cast<double>(s), "x");
    p.finish("ok");
  }
  {
    fsi::Progress p("open", 0, 0.0);  // unknown total: no ETA; interval 0: every step
    p.update(1, 0.5);
    p.update(2, 0.25);
  }
  fsi::log::set_sink(std::cerr);
  fsi::log::set_level(saved);
  const auto l = lines(out);
  ASSERT_EQ(l.size(), 5u) << out.str();
  EXPECT_EQ(l[0].rfind("solve step 1/50  residual 1.000e+00  elapsed ", 0), 0u) << l[0];
  EXPECT_NE(l[0].find("ETA "), std::string::npos);
  EXPECT_NE(l[0].find("  x"), std::string::npos);
  EXPECT_EQ(l[1].rfind("solve step 50/50  residual 2.000e-02", 0), 0u) << l[1];
  EXPECT_EQ(l[2].rfind("solve done in ", 0), 0u) << l[2];
  EXPECT_NE(l[2].find("  ok"), std::string::npos);
  EXPECT_EQ(l[3].rfind("open step 1  residual 5.000e-01  elapsed ", 0), 0u) << l[3];
  EXPECT_EQ(l[3].find("ETA"), std::string::npos);
  EXPECT_EQ(l[4].rfind("open step 2  residual 2.500e-01", 0), 0u) << l[4];
}

// Static Newton with step cuts: steps are counted, not rounded from the load
// fraction (round(λ/Δλ_nominal) printed "step 3" twice after a cut), and the ETA
// comes from the fraction done.
TEST(Progress, FractionUpdatesCountStepsAndPrintTheLastFraction) {
  std::ostringstream out;
  const auto saved = fsi::log::level();
  fsi::log::set_sink(out);
  fsi::log::set_level(fsi::log::Level::info);
  {
    fsi::Progress p("static", 4, 0.0);
    // nominal Δλ = 0.25; the third step was cut in half: λ = 0.25, 0.5, 0.625, 0.75, 1
    const double lambda[] = {0.25, 0.5, 0.625, 0.75, 1.0};
    for (long s = 1; s <= 5; ++s) p.update_fraction(s, lambda[s - 1], 0.0);
  }
  fsi::log::set_sink(std::cerr);
  fsi::log::set_level(saved);
  const auto l = lines(out);
  ASSERT_EQ(l.size(), 5u) << out.str();
  for (long s = 1; s <= 5; ++s)
    EXPECT_EQ(l[static_cast<std::size_t>(s - 1)].rfind("static step " + std::to_string(s) + " (", 0), 0u)
        << l[static_cast<std::size_t>(s - 1)];
  EXPECT_NE(l[2].find("(62.5%)"), std::string::npos) << l[2];
  EXPECT_NE(l[4].find("(100.0%)"), std::string::npos) << l[4];
  EXPECT_NE(l[4].find("ETA 0.0s"), std::string::npos) << l[4];
}
