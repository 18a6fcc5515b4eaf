// Heathcote plates, dry (in-vacuo): natural frequencies and the plunge response
// over the kG list of heathcote.md §1, run from cases/heathcote/*.toml.
// There is no published dry reference; the checks are physical: the first
// bending frequency against the beam estimate of heathcote.md §2, and the quasi-
// static limit of the sweep (tip follows the root at the lowest kG).
// Long: ~2 x 2240 HHT steps of the 936-triangle plate.
#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_text.hpp"
#include "core/case_file.hpp"
#include "io/output_dir.hpp"
#include "structure/dynamic_case.hpp"
#include "support/report.hpp"

using namespace fsi;

namespace {
// Each function is used by one of the two test programs built from this file.
[[maybe_unused]] structure::DynamicCaseSummary run_case(const std::string& name) {
  const CaseSchema s = fsi::testing::shell_dynamic_schema();
  const CaseFile c = CaseFile::load(fsi::testing::source_path("cases/heathcote/" + name + "_plate.toml"), s);
  const auto dir = std::filesystem::path(FSI_SOURCE_DIR) / "out" / "heathcote" / name;
  io::OutputDir out(dir);
  auto r = structure::run_dynamic_case(c, out, false);
  out.commit();
  return r;
}
// Reduced default version: the case file with one kG and 2 periods of 20 steps.
[[maybe_unused]] structure::DynamicCaseSummary run_reduced(const std::string& name) {
  const CaseSchema s = fsi::testing::shell_dynamic_schema();
  const auto file = fsi::testing::source_path("cases/heathcote/" + name + "_plate.toml");
  std::string text = fsi::testing::read_text(file);
  fsi::testing::set_value(text, "motion", "kG_list", "[1.82]");
  fsi::testing::set_value(text, "time", "periods", "2");
  fsi::testing::set_value(text, "time", "steps_per_period", "20");
  fsi::testing::set_value(text, "response", "periods", "1");
  const CaseFile c = CaseFile::parse(text, file, s, std::filesystem::path(file).parent_path());
  const auto dir = std::filesystem::temp_directory_path() / ("fsi_heathcote_reduced_" + name);
  io::OutputDir out(dir);
  auto r = structure::run_dynamic_case(c, out, false);
  out.commit();
  EXPECT_TRUE(std::filesystem::exists(dir / (name + "_sweep.csv")));
  EXPECT_TRUE(std::filesystem::exists(dir / (name + "_frequencies.csv")));
  return r;
}
}  // namespace

#ifdef FSI_HEATHCOTE_REDUCED
// Default (reduced) check: both plates' first in-vacuo bending frequency against the
// beam estimates of heathcote.md §2 (6.7 and 5.0 Hz; 10%, see below), and a short
// plunge at kG = 1.82 that must run and produce the sweep files.
TEST(HeathcoteDryReduced, FrequenciesAndShortPlunge) {
  for (const auto& [name, f1] :
       std::vector<std::pair<std::string, double>>{{"flexible", 6.7}, {"highly_flexible", 5.0}}) {
    const auto r = run_reduced(name);
    ASSERT_EQ(r.frequencies_hz.size(), 6u);
    EXPECT_TRUE(fsi::testing::report_at_most("Heathcote " + name + " (reduced), f1 vs beam estimate",
                                             "rel. difference", std::abs(r.frequencies_hz[0] - f1) / f1,
                                             0.10));
    ASSERT_EQ(r.amplitude_ratio.size(), 1u);
    EXPECT_TRUE(std::isfinite(r.amplitude_ratio[0]));
  }
}

#else
// heathcote.md §2 beam estimates of the first bending mode in vacuo: 6.7 Hz
// (flexible), 5.0 Hz (highly flexible), from E I / (mass per span) with the mass
// range quoted there; the plate (ν ≠ 0, finite chord) may differ by a few %, so 10%.
TEST(HeathcoteDry, FlexiblePlate) {
  const auto r = run_case("flexible");
  ASSERT_EQ(r.frequencies_hz.size(), 6u);
  EXPECT_TRUE(fsi::testing::report_at_most("Heathcote flexible, f1 vs beam estimate 6.7 Hz",
                                           "rel. difference", std::abs(r.frequencies_hz[0] - 6.7) / 6.7,
                                           0.10));
  ASSERT_EQ(r.amplitude_ratio.size(), 7u);
  // kG = 0.4 (0.38 Hz, f/f1 ~ 0.06-0.08): quasi-static; a base-excited cantilever has tip/root ~
  // 1 + 1.57 (f/f1)^2 (first-mode participation factor) ~ 1.006-1.01 (measured 1.0097, highly
  // flexible); bound 2%.
  EXPECT_TRUE(fsi::testing::report_at_most("Heathcote flexible, kG 0.4", "|amplitude ratio - 1|",
                                           std::abs(r.amplitude_ratio[0] - 1.0), 0.02));
}

TEST(HeathcoteDry, HighlyFlexiblePlate) {
  const auto r = run_case("highly_flexible");
  ASSERT_EQ(r.frequencies_hz.size(), 6u);
  EXPECT_TRUE(fsi::testing::report_at_most("Heathcote highly flexible, f1 vs beam estimate 5.0 Hz",
                                           "rel. difference", std::abs(r.frequencies_hz[0] - 5.0) / 5.0,
                                           0.10));
  ASSERT_EQ(r.amplitude_ratio.size(), 7u);
  EXPECT_TRUE(fsi::testing::report_at_most("Heathcote highly flexible, kG 0.4", "|amplitude ratio - 1|",
                                           std::abs(r.amplitude_ratio[0] - 1.0), 0.02));
}
#endif
