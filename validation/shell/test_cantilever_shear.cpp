// Validation: cantilever strip under an end shear force (Sze, Liu & Lo 2004,
// problem 3.1) run from the shipped case file cases/shell/cantilever_shear.toml
// (16 × 1 plate cells, 20 load steps) through the shell_static case, against
// the published tip displacements at every tabulated load level
// (validation/shell/data/sze2004_cantilever_shear.csv); and mesh convergence of
// the tip deflection at P_max on 8 × 1, 16 × 1, 32 × 1 cells.
#include <cmath>

#include "shell_case_support.hpp"

namespace {
using namespace fsi;

struct Level {
  double ratio, u, w;
};

std::vector<Level> reference() {
  std::vector<Level> v;
  for (const auto& r : shellval::read_reference("sze2004_cantilever_shear.csv")) {
    EXPECT_FALSE(r.at("source").empty());
    v.push_back({std::stod(r.at("load_ratio")), std::stod(r.at("minus_u_tip")), std::stod(r.at("w_tip"))});
  }
  return v;
}

// The value of column `col` at the step whose load factor is `ratio`.
double at_level(const shellval::History& h, const std::string& col, double ratio) {
  const auto& lf = h.at("load_factor");
  for (std::size_t i = 0; i < lf.size(); ++i)
    if (std::abs(lf[i] - ratio) < 1e-9) return h.at(col)[i];
  ADD_FAILURE() << "no step at load factor " << ratio;
  return NAN;
}

TEST(CantileverShear, EveryTabulatedLevelWithinHalfAPercent) {
  const auto ref = reference();
  ASSERT_EQ(ref.size(), 11u);
  const auto run = shellval::run_case("cantilever_shear.toml");
  EXPECT_DOUBLE_EQ(run.summary.load_factor, 1.0);
  double worst_u = 0, worst_w = 0;
  std::string table =
      "# Cantilever under end shear (Sze et al. 2004, 3.1), 16 x 1 cells: every tabulated level\n\n"
      "Regenerate: `FSI_UPDATE_VALIDATION_TABLES=1 build/<dir>/tests/validation_shell_cantilever_shear`\n\n"
      "| P/P_max | -u_tip | Sze | error | w_tip | Sze | error |\n|---|---|---|---|---|---|---|\n";
  for (const auto& l : ref) {
    const double u = -at_level(run.history, "tip_ux", l.ratio);
    const double w = at_level(run.history, "tip_uz", l.ratio);
    // The table gives 3 decimals: a value carries ±0.0005 of rounding, which is more than 1 %
    // of the smallest entry (−u = 0.026 at P/P_max = 0.05). An error counts as its excess over
    // that rounding, relative to the entry. Bound 0.5 %: the converged −u lies 0.11 % above
    // the table (16 x 1 and 32 x 1 agree to 4 digits, so this is the reference's offset) and
    // w on 16 x 1 is 0.08 % above its Richardson limit (convergence_cantilever_shear.md);
    // measured worst over the rows 0.13 %.
    const double eu = std::max(0.0, std::abs(u - l.u) - 0.0005) / l.u;
    const double ew = std::max(0.0, std::abs(w - l.w) - 0.0005) / l.w;
    table += fmt::format("| {} | {:.4f} | {} | {:+.2f} % | {:.4f} | {} | {:+.2f} % |\n", l.ratio, u, l.u,
                         100 * (u - l.u) / l.u, w, l.w, 100 * (w - l.w) / l.w);
    worst_u = std::max(worst_u, eu);
    worst_w = std::max(worst_w, ew);
    EXPECT_LE(eu, 0.005) << "P/P_max = " << l.ratio << ": -u_tip = " << u << " vs " << l.u;
    EXPECT_LE(ew, 0.005) << "P/P_max = " << l.ratio << ": w_tip = " << w << " vs " << l.w;
  }
  table +=
      "\nErrors are plain relative differences; the test subtracts the table's rounding (0.0005) first.\n";
  shellval::write_table("sze2004_cantilever_shear_16x1.md", table);
  EXPECT_TRUE(fsi::testing::report_at_most("validation: cantilever end shear (Sze 2004), 16x1",
                                           "max rel. error of -u_tip over the table", worst_u, 0.005));
  EXPECT_TRUE(fsi::testing::report_at_most("validation: cantilever end shear (Sze 2004), 16x1",
                                           "max rel. error of w_tip over the table", worst_w, 0.005));
}

TEST(CantileverShear, TipDeflectionConvergesWithTheMesh) {
  const auto ref = reference();
  const double w_ref = ref.back().w, u_ref = ref.back().u;
  std::vector<double> w, u;
  std::string table =
      "# Cantilever under end shear (Sze et al. 2004, 3.1): tip at P_max = 4\n\n"
      "Regenerate: `FSI_UPDATE_VALIDATION_TABLES=1 build/<dir>/tests/validation_shell_cantilever_shear`\n\n"
      "| mesh (cells) | -u_tip | w_tip | -u error | w error |\n|---|---|---|---|---|\n";
  for (int nx : {8, 16, 32}) {
    const auto run = shellval::run_case("cantilever_shear.toml", {{"nx = 16", fmt::format("nx = {}", nx)}},
                                        fmt::format("_{}", nx));
    ASSERT_DOUBLE_EQ(run.summary.load_factor, 1.0);
    u.push_back(-run.history.at("tip_ux").back());
    w.push_back(run.history.at("tip_uz").back());
    table += fmt::format("| {}x1 | {:.4f} | {:.4f} | {:+.2f} % | {:+.2f} % |\n", nx, u.back(), w.back(),
                         100 * (u.back() - u_ref) / u_ref, 100 * (w.back() - w_ref) / w_ref);
  }
  // Monotone approach with contracting changes: the observed ratio is ~2 (first order: the
  // facet polygon's chord error in the rotation at the tip); 1.5 leaves room for the
  // pre-asymptotic range of the 8-cell mesh.
  const double d1 = w[1] - w[0], d2 = w[2] - w[1];
  const double ratio = std::abs(d1 / d2);
  EXPECT_TRUE(fsi::testing::report_at_least("validation: cantilever end shear, 8/16/32x1",
                                            "ratio of successive w_tip changes", ratio, 1.5));
  EXPECT_GT(d1 * d2, 0.0) << "not monotone";
  const double p = std::log2(ratio);
  const double w_rich = w[2] + d2 / (std::pow(2.0, p) - 1.0);
  table += fmt::format(
      "| Richardson (p = {:.2f}) | | {:.4f} | | {:+.2f} % |\n\nReference (Sze et al. 2004): "
      "-u = {}, w = {}.\n",
      p, w_rich, 100 * (w_rich - w_ref) / w_ref, u_ref, w_ref);
  // Sze et al.'s figure is itself a converged finite-element value given to 3 decimals; 0.5 %
  // leaves room for the difference between their shell model and the Kirchhoff strip.
  EXPECT_TRUE(fsi::testing::report_at_most("validation: cantilever end shear, Richardson",
                                           "rel. error of extrapolated w_tip",
                                           std::abs(w_rich - w_ref) / w_ref, 0.005));
  shellval::write_table("convergence_cantilever_shear.md", table);
}

}  // namespace
