// Validation: two more Sze, Liu & Lo (2004) benchmarks run from a .msh file of
// cases/shell/meshes and a case file of cases/shell/ alone (no code): pull-out of an
// open cylinder and the hinged roof snap-through (arc length). Each run must reach
// the final load; the checks are the qualitative behaviour Sze et al. describe
// (validation/shell/data/sze2004_nonlinear.csv), and the end values are reported.
// The slit annular plate and the hemisphere, whose tables are in the repository,
// are asserted over the whole curve on a mesh family in test_sze_curves.cpp.
// The default build runs shortened versions (fewer load steps); the `long` build
// (SHELLVAL_LONG) runs the case files as shipped.
#include <cmath>

#include "shell_case_support.hpp"

namespace {
using namespace fsi;

using shellval::Edits;
using shellval::kLong;

std::string curve;  // end values, written as a table after the last test

shellval::CaseRun run(const std::string& file, const Edits& shortened) {
  const auto r = shellval::run_case(file, kLong ? Edits{} : shortened, kLong ? "_long" : "");
  // Newton ends on λ = 1; arc length stops at the first step with λ ≥ 1.
  EXPECT_GE(r.summary.load_factor, 1.0 - 1e-12) << file << " did not reach the final load";
  const auto& lf = r.history.at("load_factor");
  EXPECT_GE(lf.size(), 2u);
  return r;
}

double last(const shellval::CaseRun& r, const std::string& col) {
  return r.history.at(col).back();
}

TEST(SzeNonlinear, PullOutOfAnOpenCylinder) {
  const auto r = run("pullout_cylinder.toml", {{"steps = 40", "steps = 20"}});
  // Ovalisation: the load point A moves out, the free end above it (B) less, the free end
  // 90° away (C) moves in.
  const double wa = last(r, "A_uz"), wb = last(r, "B_uz"), uc = last(r, "C_uy");
  EXPECT_GT(wa, 0.0);
  EXPECT_GT(wb, 0.0);
  EXPECT_LT(wb, wa);
  EXPECT_LT(uc, 0.0);
  curve += fmt::format(
      "| pull-out cylinder | P = 40000 | {} | w_A = {:.3f}, w(L/2, 0, R) = {:.3f}, -v(L/2, R, 0) = {:.3f} "
      "|\n",
      r.summary.steps, wa, wb, -uc);
  fsi::testing::report_at_least("validation: pull-out cylinder (Sze 2004)", "final load factor",
                                r.summary.load_factor, 1.0);
}

TEST(SzeNonlinear, HingedRoofSnapThrough) {
  const auto r = run("hinged_roof.toml", {{"arc_initial_increment = 0.02", "arc_initial_increment = 0.05"},
                                          {"arc_max_growth = 1.25", "arc_max_growth = 2.0"}});
  const auto& lf = r.history.at("load_factor");
  const auto& w = r.history.at("centre_uz");
  // A limit point: the load factor has an interior maximum, after which it falls.
  double peak = 0, w_peak = 0, fall = 0;
  for (std::size_t i = 0; i < lf.size(); ++i) {
    if (lf[i] > peak && fall == 0) {
      peak = lf[i];
      w_peak = w[i];
    }
    if (peak > 0 && lf[i] < peak) fall = std::max(fall, peak - lf[i]);
  }
  // The curve of Sze et al. falls from the limit load (~2230 of P_max = 3000) to negative loads
  // before it rises again: a fall of at least a tenth of the peak cannot be a Newton wiggle
  // (the steps converge to 1e-8 of the load), only a limit point.
  EXPECT_GT(fall, 0.1 * peak) << "no limit point on the path";
  // Centre deflection at P = P_max: linear interpolation between the steps around λ = 1 on the
  // last rising branch.
  const std::size_t n = lf.size();
  ASSERT_GE(n, 3u);
  const double t = (1.0 - lf[n - 2]) / (lf[n - 1] - lf[n - 2]);
  const double w1 = -(w[n - 2] + t * (w[n - 1] - w[n - 2]));
  curve += fmt::format(
      "| hinged roof, h = 12.7 | P = 3000 | {} | limit P = {:.0f} at w = {:.2f}; w = {:.2f} at P_max "
      "(interpolated between lambda = {:.3f} and {:.3f}) |\n",
      r.summary.steps, 3000 * peak, -w_peak, w1, lf[n - 2], lf[n - 1]);
  fsi::testing::report_at_least("validation: hinged roof (Sze 2004)",
                                "drop of the load after the limit point", fall / peak, 0.1);
  shellval::write_table(
      kLong ? "sze2004_nonlinear_long.md" : "sze2004_nonlinear.md",
      "# Sze et al. (2004) nonlinear benchmarks run from case files\n\n"
      "Regenerate: `FSI_UPDATE_VALIDATION_TABLES=1 build/<dir>/tests/validation_shell_sze_nonlinear" +
          std::string(kLong ? "_long" : "") +
          "`.\n\n| problem | final load | steps | end values |\n|---|---|---|---|\n" + curve);
}

}  // namespace
