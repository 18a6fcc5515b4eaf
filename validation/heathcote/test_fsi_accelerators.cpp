// Issue 12, "sub-iterations per step: Aitken vs IQN-ILS": the shipped flexible-wing
// coupled case (cases/heathcote/flexible_fsi.toml) reduced to the tiny wing grid
// (3,840 cells), a 4 × 8 plate and half a period at 16 steps per period from rest, run
// with IQN-ILS (the case's settings: 4 reused steps, filter 1e-2; every sub-iteration's
// fluid solve judged from the step's first residual, at least one Newton step) and with
// Aitken (ω_max 0.5). Asserted: every step of both converges; IQN-ILS needs no more
// sub-iterations per step on average than Aitken (measured 5.0 against 6.4; 5.5 against
// 6.8 with the earlier per-call criterion and no reuse, validation/heathcote/fsi_plunge.md);
// both reach the same coupled solution (tip histories within 1e-3 of the tip's range:
// the interface tolerance is 1e-4 relative, so two accelerators may differ by a few
// times that; measured 2.8e-5). Label long (about 1.3 min on one core).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "case_text.hpp"
#include "coupling/plunge_case.hpp"
#include "support/csv_table.hpp"
#include "support/plunge_schema.hpp"
#include "support/report.hpp"

namespace fs = std::filesystem;
using namespace fsi;

namespace {

struct AcceleratorRun {
  coupling::PlungeRunSummary summary;
  std::vector<double> tip;
};

AcceleratorRun run(const std::string& accelerator, const std::string& omega) {
  std::string t = fsi::testing::read_text(fsi::testing::source_path("cases/heathcote/flexible_fsi.toml"));
  fsi::testing::set_value(t, "grid", "level", "\"tiny\"");
  fsi::testing::set_value(t, "mesh", "nx", "4");
  fsi::testing::set_value(t, "mesh", "ny", "8");
  fsi::testing::set_value(t, "time", "steps_per_period", "16");
  fsi::testing::set_value(t, "time", "periods", "0.5");
  fsi::testing::set_value(t, "response", "periods", "0.25");
  fsi::testing::set_value(t, "coupling", "accelerator", "\"" + accelerator + "\"");
  fsi::testing::set_value(t, "coupling", "omega", omega);
  static const CaseSchema s = fsi::testing::fsi_plunge_schema();
  const CaseFile c = CaseFile::parse(t, "flexible_fsi.toml", s);
  const fs::path dir = fs::temp_directory_path() / ("fsi_accelerators_" + accelerator);
  fs::remove_all(dir);
  io::OutputDir out(dir);
  AcceleratorRun r;
  r.summary = coupling::run_fsi_plunge_case(c, out, false).at(0);
  std::vector<std::string> h;
  const auto rows = fsi::testing::read_csv(dir / "flexible_fsi_history.csv", h);
  const auto col = static_cast<std::size_t>(std::find(h.begin(), h.end(), "tip_z") - h.begin());
  for (const auto& row : rows) r.tip.push_back(row.at(col));
  fs::remove_all(dir);
  return r;
}

}  // namespace

TEST(FsiAccelerators, IqnIlsNeedsNoMoreSubiterationsThanAitkenForTheSameSolution) {
  const AcceleratorRun iqn = run("iqn_ils", "0.1");
  const AcceleratorRun aitken = run("aitken", "0.5");
  EXPECT_EQ(iqn.summary.unconverged_steps, 0);
  EXPECT_EQ(aitken.summary.unconverged_steps, 0);
  fsi::testing::report("tiny flexible wing, IQN-ILS", "mean sub-iterations", iqn.summary.mean_subiterations,
                       0.0, true);
  fsi::testing::report("tiny flexible wing, Aitken", "mean sub-iterations", aitken.summary.mean_subiterations,
                       0.0, true);
  EXPECT_LE(iqn.summary.mean_subiterations, aitken.summary.mean_subiterations);
  ASSERT_EQ(iqn.tip.size(), aitken.tip.size());
  double diff = 0.0, lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < iqn.tip.size(); ++i) {
    diff = std::max(diff, std::abs(iqn.tip[i] - aitken.tip[i]));
    lo = std::min(lo, iqn.tip[i]);
    hi = std::max(hi, iqn.tip[i]);
  }
  EXPECT_TRUE(fsi::testing::report_at_most("tiny flexible wing: IQN-ILS vs Aitken",
                                           "max |dz_tip| / tip range", diff / (hi - lo), 1e-3));
}
