// Validation: the whole load-deflection curves of two Sze, Liu & Lo (2004)
// benchmarks (Finite Elem. Anal. Des. 40:1551), run from the shipped case files
// of cases/shell/ on a family of meshes (halving the cell size each time):
//   3.3 slit annular plate under a lifting line force (W_A, W_B),
//   3.4 hemisphere with an 18° hole under alternating radial point loads (u_A, -u_B).
// Every tabulated row (validation/shell/data/sze2004_*_curve.csv) is compared with
// the computed curve at the same load level (the load steps are chosen so that every
// tabulated level is a converged step; in between, linear interpolation).
//
// What is asserted, per problem:
//  - mesh convergence: the largest relative deviation from the table over the whole
//    curve decreases at every refinement;
//  - the finest mesh agrees with the table, row by row, within a bound made of the
//    measured discretisation error of that mesh, the change from the next coarser mesh
//    |u_h - u_2h| (an upper estimate of |u_h - u| for convergence of order >= 1, which
//    the three-mesh order confirms), plus the reference's own uncertainty (kReference
//    below) and the table's rounding (3 decimals: 5e-4). The Newton tolerance of the case
//    files (relative residual 1e-5 and 1e-8) moves the displacements by < 1e-4 relative.
// The default build runs the coarser meshes (under a minute on two cores); the `long`
// build (SHELLVAL_LONG) adds a finer mesh and twice the load steps, and both write their
// measured tables (sze2004_curves.md, sze2004_curves_long.md).
//
// Load convention of the hemisphere (problem 3.4): P is the full point load of the
// whole shell; each load point of the quarter model lies on a symmetry plane and carries
// P/2, i.e. 200 at P_max = 400 (cases/shell/hemisphere_nonlinear.toml).
#include <algorithm>
#include <array>
#include <cmath>

#include "io/gmsh_writer.hpp"
#include "io/surface_mesher.hpp"
#include "shell_case_support.hpp"

namespace {
using namespace fsi;

using shellval::Edits;
using shellval::kLong;

std::string tables;  // measured tables, rewritten after each problem

// Relative uncertainty allowed for the reference itself: Sze et al.'s table is one S4R
// solution on one mesh (10 x 80, 16 x 16), without an error estimate. Its own error shows
// on the slit plate: at q_max our W_A is 13.614, 13.816, 13.840 on the 5, 10, 20 meshes
// (changes falling 8.6x, order 3.1; Richardson limit 13.843), 0.35 % below the table's
// 13.891, more than |u_h - u_2h| of the 20 x 160 mesh (0.17 %). 0.5 % covers that offset.
constexpr double kReference = 0.005;

/// The computed curve y(λ) at λ = level: the value of a converged step when the level is
/// one, else quadratic interpolation through the three steps nearest to it (step cuts
/// shift the load grid off the tabulated levels), with the unloaded state (0, 0) starting
/// the curve. `spread` is |quadratic − linear| there, a generous estimate of the
/// interpolation error (the quadratic's own error is of higher order).
struct AtLevel {
  double value = NAN, spread = 0;
};
AtLevel at_level(std::vector<double> lf, std::vector<double> y, double level) {
  lf.insert(lf.begin(), 0.0);
  y.insert(y.begin(), 0.0);
  for (std::size_t i = 1; i < lf.size(); ++i) {
    if (std::abs(lf[i] - level) < 1e-12) return {y[i], 0.0};
    if (lf[i] < level) continue;
    const double lin = y[i - 1] + (level - lf[i - 1]) / (lf[i] - lf[i - 1]) * (y[i] - y[i - 1]);
    // Three points: i - 1, i and the nearer of i - 2, i + 1.
    std::size_t j = i + 1 < lf.size() ? i + 1 : i - 2;
    if (i >= 2 && i + 1 < lf.size() && level - lf[i - 2] < lf[i + 1] - level) j = i - 2;
    const std::array<std::size_t, 3> n{i - 1, i, j};
    double quad = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      double w = 1;
      for (std::size_t b = 0; b < 3; ++b)
        if (b != a) w *= (level - lf[n[b]]) / (lf[n[a]] - lf[n[b]]);
      quad += w * y[n[a]];
    }
    return {quad, std::abs(quad - lin)};
  }
  ADD_FAILURE() << "load level " << level << " not reached";
  return {};
}

struct Problem {
  std::string title, case_file, reference;
  std::string col_a, col_b;    // reference columns
  std::string hist_a, hist_b;  // history columns of the computed curve
  double sign_a, sign_b;       // computed -> reference sign
  std::string shipped_mesh;    // mesh file named in the case file
  std::vector<int> levels;     // refinement levels of the family (mesh n)
  int shipped_level;           // the level of shipped_mesh
  std::string steps_line;      // "steps = N" as in the case file
  io::TriMesh (*mesh)(int n);
};

struct Measured {
  std::vector<double> a, b;                // computed at the tabulated levels
  std::vector<double> spread_a, spread_b;  // interpolation error estimates (0 on a step)
  int steps = 0, iterations = 0;
};

Measured run_mesh(const Problem& p, int n, const std::vector<double>& levels) {
  const int steps = kLong ? 40 : 20;  // both put every tabulated level (multiples of 0.05) on a step
  Edits edits{{p.steps_line, fmt::format("steps = {}", steps)}};
  std::filesystem::path mesh_file;
  if (n != p.shipped_level) {
    mesh_file = std::filesystem::temp_directory_path() /
                fmt::format("fsi_sze_curves_{}_{}_{}.msh", ::getpid(), p.case_file, n);
    io::write_gmsh(p.mesh(n), mesh_file);
    edits.push_back({"\"" + p.shipped_mesh + "\"", "\"" + mesh_file.generic_string() + "\""});
  }
  const auto r = shellval::run_case(p.case_file, edits, fmt::format("_{}", n));
  if (!mesh_file.empty()) std::filesystem::remove(mesh_file);
  EXPECT_GE(r.summary.load_factor, 1.0 - 1e-12)
      << p.case_file << " n = " << n << " did not reach the final load";
  Measured m;
  m.steps = r.summary.steps;
  m.iterations = r.summary.iterations;
  const auto& lf = r.history.at("load_factor");
  for (double l : levels) {
    const AtLevel a = at_level(lf, r.history.at(p.hist_a), l), b = at_level(lf, r.history.at(p.hist_b), l);
    m.a.push_back(p.sign_a * a.value);
    m.b.push_back(p.sign_b * b.value);
    m.spread_a.push_back(a.spread);
    m.spread_b.push_back(b.spread);
  }
  return m;
}

double max_rel(const std::vector<double>& x, const std::vector<double>& ref) {
  double e = 0;
  for (std::size_t i = 0; i < x.size(); ++i) e = std::max(e, std::abs(x[i] - ref[i]) / std::abs(ref[i]));
  return e;
}

void study(const Problem& p) {
  std::vector<double> level, ra, rb;
  for (const auto& row : shellval::read_reference(p.reference)) {
    EXPECT_FALSE(row.at("source").empty());
    level.push_back(std::stod(row.at("load_ratio")));
    ra.push_back(std::stod(row.at(p.col_a)));
    rb.push_back(std::stod(row.at(p.col_b)));
  }
  ASSERT_EQ(level.size(), 11u) << "every row of Sze's table";
  std::vector<Measured> runs;
  for (int n : p.levels) runs.push_back(run_mesh(p, n, level));
  const std::size_t nm = runs.size();
  ASSERT_GE(nm, 2u);

  const std::string name = "validation: " + p.title + " (Sze 2004), whole curve";
  std::string t = fmt::format(
      "## {}\n\nMax. relative deviation from Sze's table over the 11 rows, per mesh:\n\n"
      "| mesh n | steps | Newton iterations | max rel. dev. {} | max rel. dev. {} | max interpolation |\n"
      "|---|---|---|---|---|---|\n",
      p.title, p.col_a, p.col_b);
  std::vector<double> err(nm);
  for (std::size_t k = 0; k < nm; ++k) {
    const double ea = max_rel(runs[k].a, ra), eb = max_rel(runs[k].b, rb);
    err[k] = std::max(ea, eb);
    const double spread = std::max(*std::max_element(runs[k].spread_a.begin(), runs[k].spread_a.end()),
                                   *std::max_element(runs[k].spread_b.begin(), runs[k].spread_b.end()));
    t += fmt::format("| {} | {} | {} | {:.4f} | {:.4f} | {:.1e} |\n", p.levels[k], runs[k].steps,
                     runs[k].iterations, ea, eb, spread);
    fsi::testing::report(name, fmt::format("max rel. deviation, mesh {}", p.levels[k]), err[k], NAN, true);
  }
  // Mesh convergence over the whole curve: the deviation from the table falls at every refinement.
  for (std::size_t k = 1; k < nm; ++k)
    EXPECT_LT(err[k], err[k - 1]) << p.title << ": no convergence from mesh " << p.levels[k - 1] << " to "
                                  << p.levels[k];
  // Observed order of the mesh-to-mesh change (three meshes): max over the curve.
  if (nm >= 3) {
    const double d1 =
        std::max(max_rel(runs[nm - 2].a, runs[nm - 3].a), max_rel(runs[nm - 2].b, runs[nm - 3].b));
    const double d2 =
        std::max(max_rel(runs[nm - 1].a, runs[nm - 2].a), max_rel(runs[nm - 1].b, runs[nm - 2].b));
    const double order = std::log2(d1 / d2);
    t += fmt::format("\nObserved order of the mesh-to-mesh change (meshes {}, {}, {}): {:.2f}\n",
                     p.levels[nm - 3], p.levels[nm - 2], p.levels[nm - 1], order);
    // >= 1 makes |u_h - u_2h| an upper estimate of the error of u_h (used in the bound below).
    EXPECT_TRUE(fsi::testing::report_at_least(name, "observed order of |u_h - u_2h|", order, 1.0));
  }

  // Row by row on the finest mesh: |u_h - u_Sze| <= |u_h - u_2h| + kReference |u_Sze| + 5e-4.
  const auto& f = runs[nm - 1];
  const auto& c = runs[nm - 2];
  t += fmt::format(
      "\nRows, finest mesh n = {} against Sze (bound: |u_h - u_2h| + {} |u_Sze| + 5e-4 + interpolation):\n\n"
      "| load ratio | {} Sze | n = {} | n = {} | bound | {} Sze | n = {} | n = {} | bound |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      p.levels[nm - 1], kReference, p.col_a, p.levels[nm - 2], p.levels[nm - 1], p.col_b, p.levels[nm - 2],
      p.levels[nm - 1]);
  double worst = 0;  // largest deviation / bound over the rows
  for (std::size_t i = 0; i < level.size(); ++i) {
    const double ba =
        std::abs(f.a[i] - c.a[i]) + kReference * std::abs(ra[i]) + 5e-4 + f.spread_a[i] + c.spread_a[i];
    const double bb =
        std::abs(f.b[i] - c.b[i]) + kReference * std::abs(rb[i]) + 5e-4 + f.spread_b[i] + c.spread_b[i];
    EXPECT_LE(std::abs(f.a[i] - ra[i]), ba) << p.title << " " << p.col_a << " at " << level[i];
    EXPECT_LE(std::abs(f.b[i] - rb[i]), bb) << p.title << " " << p.col_b << " at " << level[i];
    worst = std::max({worst, std::abs(f.a[i] - ra[i]) / ba, std::abs(f.b[i] - rb[i]) / bb});
    t += fmt::format("| {:.2f} | {:.3f} | {:.4f} | {:.4f} | {:.4f} | {:.3f} | {:.4f} | {:.4f} | {:.4f} |\n",
                     level[i], ra[i], c.a[i], f.a[i], ba, rb[i], c.b[i], f.b[i], bb);
  }
  fsi::testing::report(name, "max over rows of |u_h - u_Sze| / bound", worst, 1.0, worst <= 1.0);
  tables += t + "\n";
  std::printf("%s\n", t.c_str());
  shellval::write_table(
      kLong ? "sze2004_curves_long.md" : "sze2004_curves.md",
      "# Sze et al. (2004) load-deflection curves, mesh convergence\n\n"
      "Regenerate: `FSI_UPDATE_VALIDATION_TABLES=1 build/<dir>/tests/validation_shell_sze_curves" +
          std::string(kLong ? "_long" : "") + "`.\n\n" + tables);
}

io::TriMesh slit_mesh(int n) {
  io::AnnulusParams a;  // Sze 3.3: R_i = 6, R_o = 10, n radial x 8n circumferential cells
  a.inner_radius = 6;
  a.outer_radius = 10;
  a.n_radial = n;
  a.n_circ = 8 * n;
  return io::make_slit_annulus(a);
}

io::TriMesh hemisphere_mesh(int n) {
  io::SphereParams s;  // Sze 3.4: quadrant of R = 10 with the 18° hole, n x n cells
  s.radius = 10;
  s.hole_deg = 18;
  s.n_polar = n;
  s.n_azimuth = n;
  return io::make_spherical_cap(s);
}

TEST(SzeCurves, SlitAnnularPlate) {
  study({"slit annular plate", "slit_annular_plate.toml", "sze2004_slit_annular_plate_curve.csv", "W_A",
         "W_B", "A_uz", "B_uz", 1.0, 1.0, "meshes/slit_annular_plate_10x80.msh",
         kLong ? std::vector<int>{5, 10, 20} : std::vector<int>{5, 10}, 10, "steps = 40", slit_mesh});
}

TEST(SzeCurves, HemisphereWithHole) {
  study({"hemisphere with 18° hole", "hemisphere_nonlinear.toml", "sze2004_hemisphere_curve.csv", "u_A",
         "minus_u_B", "A_ux", "B_uy", 1.0, -1.0, "meshes/hemisphere_18deg_hole_16x16.msh",
         kLong ? std::vector<int>{8, 16, 32, 64} : std::vector<int>{8, 16, 32}, 16, "steps = 40",
         hemisphere_mesh});
}

}  // namespace
