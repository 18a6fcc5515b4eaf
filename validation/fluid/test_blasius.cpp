// Validation: laminar flat plate at M = 0.1 with Weiss-Smith preconditioning
// against the Blasius similarity solution (Blasius 1908; Howarth 1938).
//
// Reference: our own shooting solution of f''' + ½ f f'' = 0, f(0) = f'(0) = 0,
// f'(∞) = 1 (RK4), itself checked against the published constants in
// validation/fluid/data/blasius.csv (f''(0), u/U at η = 1, 2, 3, 5). The solver's
// answer is compared with it:
//   C_f(x) = 2 μ ∂u/∂y|_w against 2 f''(0)/√Re_x = 0.664/√Re_x over the middle of the plate,
//   u/U at three stations against f'(η), η = y √(U/(ν x)).
// The plate is x ∈ [0, 1] (Re_L = 1e5 on it), with a symmetry plane upstream
// (grid_generators' flat_plate), velocity inflow, pressure outflow, a
// characteristic far field on top and symmetry on the span faces (one cell: 2D).
//
// Default suite (validation_blasius): the coarse and medium grids, values on the
// medium grid and the error decreasing from coarse to medium.
// Full study (validation_blasius_convergence, labels validation long): four grids,
// observed orders, and with FSI_WRITE_TABLES=1 the table
// validation/fluid/blasius_convergence.md is rewritten.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"
#include "fluid/surface_loads.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

// ---------------------------------------------------------------- Blasius ----

// State (f, f', f'') of the Blasius equation; f''' = −½ f f''.
using State = std::array<double, 3>;
State blasius_rhs(const State& s) {
  return {s[1], s[2], -0.5 * s[0] * s[2]};
}

constexpr double kEtaMax = 12.0;  // f' − 1 ~ exp(−η²/4): below 1e-15 by η = 12
constexpr double kStep = 1.0e-3;  // RK4 error ~ h⁴: far below the 5 published digits

// RK4 from η = 0 with f''(0) = s; returns the states at η = m·kStep.
std::vector<State> integrate_blasius(double s) {
  const int n = static_cast<int>(std::lround(kEtaMax / kStep));
  std::vector<State> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  State y{0.0, 0.0, s};
  out.push_back(y);
  auto axpy = [](const State& a, double h, const State& b) {
    return State{a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]};
  };
  for (int m = 0; m < n; ++m) {
    const State k1 = blasius_rhs(y);
    const State k2 = blasius_rhs(axpy(y, 0.5 * kStep, k1));
    const State k3 = blasius_rhs(axpy(y, 0.5 * kStep, k2));
    const State k4 = blasius_rhs(axpy(y, kStep, k3));
    for (int v = 0; v < 3; ++v) y[v] += kStep / 6.0 * (k1[v] + 2.0 * k2[v] + 2.0 * k3[v] + k4[v]);
    out.push_back(y);
  }
  return out;
}

struct Blasius {
  double fpp0 = 0.0;
  std::vector<State> table;
  // f'(η) by cubic Hermite interpolation of (f', f'') between RK4 nodes; 1 beyond the table.
  double fp(double eta) const {
    if (eta <= 0.0) return 0.0;
    const double t = eta / kStep;
    const auto m = static_cast<std::size_t>(t);
    if (m + 1 >= table.size()) return 1.0;
    const double u = t - static_cast<double>(m);
    const State& a = table[m];
    const State& b = table[m + 1];
    const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
    const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
    return h00 * a[1] + h10 * kStep * a[2] + h01 * b[1] + h11 * kStep * b[2];
  }
};

// Shooting on f''(0) by bisection on f'(η_max) − 1 (monotone in s).
Blasius solve_blasius() {
  double lo = 0.2, hi = 0.5;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double g = integrate_blasius(mid).back()[1] - 1.0;
    (g > 0.0 ? hi : lo) = mid;
  }
  Blasius b;
  b.fpp0 = 0.5 * (lo + hi);
  b.table = integrate_blasius(b.fpp0);
  return b;
}

const Blasius& blasius() {
  static const Blasius b = solve_blasius();
  return b;
}

// validation/fluid/data/blasius.csv: quantity,eta,value,source
struct ReferenceRow {
  std::string quantity;
  double eta = 0.0;
  double value = 0.0;
  std::string source;
};
std::vector<ReferenceRow> read_reference() {
  const std::string path = fsi::testing::source_path("validation/fluid/data/blasius.csv");
  std::ifstream in(path);
  if (!in) ADD_FAILURE() << "cannot open " << path;
  std::vector<ReferenceRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    ReferenceRow r;
    std::string eta, value;
    std::getline(ss, r.quantity, ',');
    std::getline(ss, eta, ',');
    std::getline(ss, value, ',');
    std::getline(ss, r.source);
    r.eta = eta.empty() ? 0.0 : std::stod(eta);
    r.value = std::stod(value);
    rows.push_back(r);
  }
  return rows;
}

// ------------------------------------------------------------ flat plate ----

constexpr double kMach = 0.1;
constexpr double kReynolds = 1.0e5;  // Re_L on the unit plate: δ99(x = 1) ≈ 0.016
// Middle of the plate for C_f: away from the leading-edge singularity (Re_x ≥ 2.5e4)
// and from the outflow boundary, which the plate reaches.
constexpr double kCfFrom = 0.25, kCfTo = 0.75;
constexpr std::array<double, 3> kStations = {0.3, 0.5, 0.7};
constexpr double kEtaProfileMax = 8.0;  // profile compared over 0 < η ≤ 8 (u/U > 0.9999 beyond 6)

struct Level {
  std::string name;
  int ni_upstream, ni_plate, nj;
  double first_height;  // wall-normal size of the first cell
  int iterations;       // pseudo-time budget (then a quarter more to measure the iteration error)
};

// Each level doubles the cells in both directions and halves the first cell.
// Cells across δ99 at mid-plate (x = 0.5): coarse ~7, medium ~14, fine ~28, extra fine ~56.
// Budgets: the runs stop at a residual drop of 1e-10 (measured: coarse 510, medium 647,
// fine 674, extra fine 820 iterations); the budget is headroom.
const std::vector<Level>& levels() {
  static const std::vector<Level> l = {
      {"coarse", 4, 16, 16, 4.0e-4, 1200},
      {"medium", 8, 32, 32, 2.0e-4, 1200},
      {"fine", 16, 64, 64, 1.0e-4, 1600},
      {"extra fine", 32, 128, 128, 5.0e-5, 2400},
  };
  return l;
}

struct PlateResult {
  std::string name;
  std::size_t cells = 0;
  int iterations = 0;
  double drop = 1.0;
  double seconds = 0.0;
  double cf_error = 0.0;       // max over the middle of |C_f √Re_x / 0.664 − 1|, 0.664 = 2 f''(0)
  double cf_edge_error = 0.0;  // the same with U_e for U∞ (PlateMeasure::cf_edge_ratio)
  double cf_mean_ratio = 0.0;  // mean of C_f √Re_x / (2 f''(0)) there
  std::array<double, 3> profile_error{};  // max |u/U − f'(η)| per station
  std::array<double, 3> station_x{};
  double profile_error_max = 0.0;
  double edge_velocity = 0.0;     // U_e/U∞ (largest of the stations)
  double iteration_change = 0.0;  // max change of C_f/Blasius and u/U_e over the last quarter of the run
  // Skin-friction drag of the plate faces with 0.25 <= x <= 0.75 by fluid::SurfaceLoads (the
  // wall-face momentum flux of the residual, the path the coupled cases' loads take) over
  // the Blasius drag of the same faces, U∞-based: Σ_f 0.332 ρU∞² A_f / √Re_x(x_f).
  double drag_ratio = 0.0;
};

// C_f √Re_x / (2 f''(0)) at the plate cells in the middle, and u/U_e with the Blasius
// f'(η) at the cells of the three stations (η = y √(U_e/(ν x)) ≤ kEtaProfileMax).
struct PlateMeasure {
  std::vector<double> cf_ratio;       // C_f √Re_x / (2 f''(0)), U∞-based (the usual definition)
  std::vector<double> cf_edge_ratio;  // the same with the local edge velocity U_e for U∞
  std::array<std::vector<double>, 3> u, blasius;
  std::array<double, 3> station_x{};
  double edge_velocity = 0.0;  // largest U_e/U∞ of the stations
};

PlateMeasure measure(const MultiblockGrid& g, const FlatPlateSpec& ps, const FreeStream& fs,
                     const FlowField& q) {
  PlateMeasure m;
  const auto& blk = g.block(0);
  const auto& lay = blk.layout();
  const double mu = fs.gas.viscosity, nu = mu / fs.density, uinf = fs.velocity.norm();
  const Blasius& bl = blasius();
  // Edge velocity U_e at column i: the displacement of the layer accelerates the outer
  // flow slightly above U∞ (the far field is 25 δ99 away); Blasius' U is the local U_e.
  // Taken as the largest u below η∞ = 12 (u/U_e − 1 < 1e-15 there in Blasius).
  auto edge_velocity = [&](int i) {
    const double x = blk.centre(i, 0, 0).x();
    double ue = 0.0;
    for (int j = 0; j < blk.nj(); ++j) {
      if (blk.centre(i, j, 0).y() * std::sqrt(uinf / (nu * x)) > kEtaMax) break;
      ue = std::max(ue, cell_q(q.block(0), lay.index(i, j, 0))[kU]);
    }
    return ue;
  };
  // Skin friction from the wall-face gradient the solver uses (ghost u = −u_1):
  // τ_w = μ u_1 / y_1, y_1 the first cell centre's wall distance; C_f = τ_w/(½ρU∞²).
  // Blasius with the edge velocity U_e: τ_w = f''(0) ρ U_e^{3/2} √(ν/x), so
  // C_f √Re_x / (2 f''(0)) = (U_e/U∞)^{3/2} with U∞-based C_f and Re_x; the edge-based
  // ratio divides that out (U_e/U∞ ≈ 1.007 here: a 1.1% offset that no grid removes).
  for (int i = ps.ni_upstream; i < blk.ni(); ++i) {
    const Vec3 c = blk.centre(i, 0, 0);
    if (c.x() < kCfFrom || c.x() > kCfTo) continue;
    const double u1 = cell_q(q.block(0), lay.index(i, 0, 0))[kU];
    const double cf = 2.0 * mu * u1 / c.y() / (fs.density * uinf * uinf);
    m.cf_ratio.push_back(cf * std::sqrt(uinf * c.x() / nu) / (2.0 * bl.fpp0));
    m.cf_edge_ratio.push_back(m.cf_ratio.back() / std::pow(edge_velocity(i) / uinf, 1.5));
  }
  for (std::size_t s = 0; s < kStations.size(); ++s) {
    int best = ps.ni_upstream;
    for (int i = ps.ni_upstream; i < blk.ni(); ++i)
      if (std::abs(blk.centre(i, 0, 0).x() - kStations[s]) <
          std::abs(blk.centre(best, 0, 0).x() - kStations[s]))
        best = i;
    const double x = blk.centre(best, 0, 0).x();
    const double ue = edge_velocity(best);
    for (int j = 0; j < blk.nj(); ++j) {
      const Vec3 c = blk.centre(best, j, 0);
      const double eta = c.y() * std::sqrt(ue / (nu * c.x()));
      if (eta > kEtaProfileMax) break;
      m.u[s].push_back(cell_q(q.block(0), lay.index(best, j, 0))[kU] / ue);
      m.blasius[s].push_back(bl.fp(eta));
    }
    m.station_x[s] = x;
    m.edge_velocity = std::max(m.edge_velocity, ue / uinf);
  }
  return m;
}

PlateResult solve_plate(const Level& lv) {
  FlowConditions fc;
  fc.mach = kMach;
  fc.reynolds = kReynolds;
  const FreeStream fs = make_free_stream(fc);
  FlatPlateSpec ps;
  ps.plate_length = 1.0;
  ps.upstream = 0.25;
  ps.height = 0.4;  // 25 δ99(x = 1): the far field sees only the displacement flow
  ps.depth = 0.05;
  ps.ni_upstream = lv.ni_upstream;
  ps.ni_plate = lv.ni_plate;
  ps.nj = lv.nj;
  ps.nk = 1;
  ps.first_height = lv.first_height;
  ps.streamwise_stretching = 1.5;
  const MultiblockGrid g = flat_plate(ps);
  BoundaryConditions bcs(g, fs);  // defaults: velocity inflow u∞ T∞, outflow p∞, far field Q∞, adiabatic wall
  SpatialOptions so;
  so.set_preconditioning(true);
  Residual res(g, fs.gas, so);
  FlowField q(g, fs.primitive);
  // Initial guess: the free stream with an exponential wall layer of thickness √(νx/U)
  // (not the Blasius profile). A uniform start would not do: with the no-slip ghost
  // the first continuity residual is exactly zero, and the driver measures the drop
  // relative to it.
  const double nu0 = fs.gas.viscosity / fs.density;
  q.set_from_function(g, [&](const Vec3& x) {
    Vec5 v = fs.primitive;
    if (x.x() > 0.0) v[kU] *= 1.0 - std::exp(-x.y() / std::sqrt(nu0 * x.x()));
    return v;
  });
  SteadyOptions o;
  o.cfl_start = 1.0;
  o.cfl = 100.0;  // 300 breaks the line solves on the coarse grid
  o.cfl_ramp = 100;
  // Until the reference velocity had its free-stream floor (preconditioner.hpp) the
  // residual fell to ~1e-2..1e-5 and then crept or grew; now it falls to round-off. The
  // iteration error is measured as well: the run is continued by a quarter of its budget
  // and the change of C_f/Blasius and u/U_e is reported (iteration_change).
  o.max_iterations = lv.iterations;
  o.residual_drop = 1e-10;
  o.label = "Blasius " + lv.name;
  const SteadyResult sr = solve_steady(bcs, res, q, o);
  const PlateMeasure m1 = measure(g, ps, fs, q);
  o.cfl_start = o.cfl;
  o.cfl_ramp = 0;
  o.max_iterations = lv.iterations / 4;
  const SteadyResult sr2 = solve_steady(bcs, res, q, o);
  const PlateMeasure m2 = measure(g, ps, fs, q);

  PlateResult out;
  {
    FlowField r = q;
    bcs.apply(g, q);
    res.evaluate(q, r);
    SurfaceLoads loads(g, {"plate"});
    loads.set_reference_pressure(fs.pressure);
    loads.from_residual(res, q);
    const double nu = fs.gas.viscosity / fs.density, uinf = fs.velocity.norm();
    double drag = 0.0, blasius_drag = 0.0;
    for (std::size_t f = 0; f < loads.faces().size(); ++f) {
      const WallFace& w = loads.faces()[f];
      if (w.centre.x() < kCfFrom || w.centre.x() > kCfTo) continue;
      drag += loads.tractions()[f].x() * w.area;
      blasius_drag +=
          blasius().fpp0 * fs.density * uinf * uinf / std::sqrt(uinf * w.centre.x() / nu) * w.area;
    }
    out.drag_ratio = drag / blasius_drag;
  }
  out.name = lv.name;
  out.cells = g.cell_count();
  out.iterations = sr.iterations + sr2.iterations;
  out.drop = sr2.history.back()[0] / sr.history.front()[0];
  out.seconds = sr.seconds + sr2.seconds;
  for (std::size_t i = 0; i < m2.cf_ratio.size(); ++i) {
    out.cf_error = std::max(out.cf_error, std::abs(m2.cf_ratio[i] - 1.0));
    out.cf_edge_error = std::max(out.cf_edge_error, std::abs(m2.cf_edge_ratio[i] - 1.0));
    out.cf_mean_ratio += m2.cf_ratio[i] / static_cast<double>(m2.cf_ratio.size());
    out.iteration_change = std::max(out.iteration_change, std::abs(m2.cf_ratio[i] - m1.cf_ratio[i]));
  }
  for (std::size_t s = 0; s < kStations.size(); ++s) {
    const auto& u2 = m2.u[s];
    for (std::size_t j = 0; j < u2.size(); ++j) {
      out.profile_error[s] = std::max(out.profile_error[s], std::abs(u2[j] - m2.blasius[s][j]));
      out.iteration_change = std::max(out.iteration_change, std::abs(u2[j] - m1.u[s][j]));
    }
    out.station_x[s] = m2.station_x[s];
    out.profile_error_max = std::max(out.profile_error_max, out.profile_error[s]);
  }
  out.edge_velocity = m2.edge_velocity;
  std::printf(
      "%s: %zu cells, %d it (drop %.1e, %.1f s): C_f max err %.4f (U_e-based %.4f, mean ratio %.4f), profile "
      "err %.4f %.4f "
      "%.4f, U_e/U %.4f, iteration change %.1e, SurfaceLoads drag / Blasius %.4f\n",
      lv.name.c_str(), out.cells, out.iterations, out.drop, out.seconds, out.cf_error, out.cf_edge_error,
      out.cf_mean_ratio, out.profile_error[0], out.profile_error[1], out.profile_error[2], out.edge_velocity,
      out.iteration_change, out.drag_ratio);
  return out;
}

bool full_study() {
#ifdef FSI_BLASIUS_FULL_STUDY
  return true;
#else
  return std::getenv("FSI_LONG_TESTS") != nullptr;
#endif
}

std::string convergence_table(const std::vector<PlateResult>& r) {
  std::string t;
  t += "# Blasius flat plate: grid convergence\n\n";
  t += fmt::format(
      "Laminar flat plate, M = {}, Re_L = {:.0e}, Weiss-Smith preconditioning on (reference velocity floor "
      "U_r >= {} |u_inf|), Roe/MUSCL (van Albada, eps = (K h)^3, K = {}), AF-ADI, CFL 100. Reference: "
      "Blasius solution by shooting (f''(0) = {:.5f}) in "
      "validation/fluid/test_blasius.cpp. "
      "C_f error (U_inf): max over {} <= x <= {} of |C_f sqrt(Re_x)/(2 f''(0)) - 1| with U_inf-based C_f "
      "and Re_x; C_f error (U_e): the same divided by (U_e/U_inf)^1.5, U_e the local edge velocity (Blasius' "
      "U; the far field at 25 delta99 leaves U_e = 1.007 U_inf, an offset of 1.1% in the U_inf-based ratio "
      "that no grid removes), whose orders are given. Profile error: max over "
      "0 < eta <= {} of |u/U_e - f'(eta)|, eta = y sqrt(U_e/(nu x)), at x = {}, {}, {} (U_e the edge "
      "velocity). "
      "Iteration change: largest change of C_f/Blasius or u/U_e over the last fifth of the pseudo-time "
      "iterations (the iteration error).\n\n",
      kMach, kReynolds, PreconditionerOptions{}.free_stream_fraction, MusclOptions{}.limiter_k,
      blasius().fpp0, kCfFrom, kCfTo, kEtaProfileMax, kStations[0], kStations[1], kStations[2]);
  t += "Regenerate: `FSI_WRITE_TABLES=1 build/<dir>/tests/validation_blasius_convergence` (writes this "
       "file).\n\n";
  t += "| grid | cells (i x j) | first cell | iterations | seconds | residual drop | iteration change | "
       "C_f error (U_inf) | C_f error (U_e) | order | profile error | order | mean C_f/Blasius | U_e/U |\n";
  t += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t l = 0; l < r.size(); ++l) {
    const Level& lv = levels()[l];
    const std::string oc =
        l == 0 ? "" : fmt::format("{:.2f}", std::log2(r[l - 1].cf_edge_error / r[l].cf_edge_error));
    const std::string op =
        l == 0 ? "" : fmt::format("{:.2f}", std::log2(r[l - 1].profile_error_max / r[l].profile_error_max));
    t += fmt::format(
        "| {} | {} ({} x {}) | {:.1e} | {} | {:.0f} | {:.1e} | {:.1e} | {:.4f} | {:.4f} | {} | {:.4f} | {} | "
        "{:.4f} | {:.4f} |\n",
        lv.name, r[l].cells, lv.ni_upstream + lv.ni_plate, lv.nj, lv.first_height, r[l].iterations,
        r[l].seconds, r[l].drop, r[l].iteration_change, r[l].cf_error, r[l].cf_edge_error, oc,
        r[l].profile_error_max, op, r[l].cf_mean_ratio, r[l].edge_velocity);
  }
  for (const auto& p : r)
    if (p.iteration_change > 1e-3)
      t += fmt::format(
          "\n**{}: not converged** (iteration change {:.1e} > 1e-3): the pseudo-time iteration (AF-ADI, "
          "CFL 100) does not settle on this grid, so its errors are not discretisation errors.\n",
          p.name, p.iteration_change);
  t += "\nProfile error per station:\n\n| grid |";
  for (double x : kStations) t += fmt::format(" x = {} |", x);
  t += "\n|---|---|---|---|\n";
  for (const auto& p : r)
    t += fmt::format("| {} | {:.4f} | {:.4f} | {:.4f} |\n", p.name, p.profile_error[0], p.profile_error[1],
                     p.profile_error[2]);
  t += "\n"
       "## Why no order is asserted\n"
       "\n"
       "The observed orders above (C_f with U_e: 0.52, 0.90, 0.84; profile: 0.74, 0.68, 0.98) lie between "
       "first and\n"
       "second order. A gate on them (formerly ≥ 0.5) cannot tell a first-order from a second-order scheme: "
       "the\n"
       "leading-edge singularity of the Blasius layer (C_f ~ x^-1/2, felt downstream of the excluded x < "
       "0.25), the\n"
       "maximum norms and a grid family that is not geometrically similar (doubling n_j at half the first "
       "cell lowers\n"
       "the wall-normal stretching ratio 1.38 → 1.20 → 1.10) all lower the observed order by amounts that "
       "cannot be\n"
       "bounded. The test therefore asserts the values against Blasius and that every refinement reduces "
       "both errors,\n"
       "and reports the orders without a bound. The order of the discretisation is asserted where the "
       "solution is\n"
       "smooth: the manufactured-solution study (`verification/fluid/test_mms.cpp`) requires observed orders "
       "≥ 1.9\n"
       "(L2) and ≥ 1.8 (L∞) for the same viscous Roe/MUSCL residual with preconditioning.\n";
  return t;
}

}  // namespace

TEST(Blasius, ShootingSolutionMatchesPublishedConstants) {
  const Blasius& b = blasius();
  const auto rows = read_reference();
  ASSERT_FALSE(rows.empty());
  int checked = 0;
  for (const auto& r : rows) {
    double mine = 0.0, tol = 0.0;
    if (r.quantity == "fpp0") {
      mine = b.fpp0;
      tol = 1e-5;  // published to 5 decimals (0.33206)
    } else if (r.quantity == "u_over_U") {
      mine = b.fp(r.eta);
      tol = 1e-4;  // published to 4 decimals
    } else if (r.quantity == "cf_sqrt_rex") {
      mine = 2.0 * b.fpp0;
      tol = 1e-3;  // published to 3 decimals (0.664)
    } else {
      continue;
    }
    ++checked;
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("Blasius shooting {} {}", r.quantity, r.eta),
                                             "abs. difference to " + r.source, std::abs(mine - r.value), tol))
        << r.quantity << " eta=" << r.eta << ": " << mine << " vs " << r.value;
  }
  EXPECT_GE(checked, 6);
}

TEST(Blasius, FlatPlateMatchesBlasius) {
  const std::size_t n = full_study() ? levels().size() : 2;
  std::vector<PlateResult> r;
  for (std::size_t l = 0; l < n; ++l) r.push_back(solve_plate(levels()[l]));
  // Iteration error: C_f/Blasius and u/U_e must move by less than 1e-3 over the last
  // fifth of the run, a tenth of the smallest bound below.
  for (const auto& p : r) {
    EXPECT_TRUE(fsi::testing::report_at_most("Blasius " + p.name, "iteration change of C_f and u/U_e",
                                             p.iteration_change, 1e-3));
    // Converged: the residual fell 8 orders (round-off stops it near 1e-11 here), so the
    // errors below are discretisation errors, not iteration errors.
    EXPECT_TRUE(fsi::testing::report_at_most("Blasius " + p.name, "residual drop", p.drop, 1e-8));
  }
  const std::string table = convergence_table(r);
  std::printf("%s\n", table.c_str());
  // Values on the medium grid (40 x 32 cells, first cell 2e-4 = 0.018 δ99 at mid-plate).
  const PlateResult& m = r[1];
  // 2% on C_f over the middle of the plate: the discretisation error of this grid, measured
  // as 1.5% with the local edge velocity (blasius_convergence.md; it halves with each
  // refinement, so it is grid error, not model error), plus a third for the U∞-based
  // figure's far-field offset (U_e = 1.007 U∞, 1.1% on C_f, which partly cancels it here:
  // measured 0.8%). The leading-edge region (x < 0.25, where the grid cannot resolve the
  // singularity) and the last quarter (the outflow boundary on the plate) are excluded.
  EXPECT_TRUE(fsi::testing::report_at_most("Blasius C_f medium grid", "max rel. error 0.25<=x<=0.75",
                                           m.cf_error, 0.02));
  // The same middle of the plate through fluid::SurfaceLoads (issue 11: the wall-face flux
  // the coupled loads use, not the cell gradient above): its drag against the Blasius drag
  // of those faces within the same 2% (a face-weighted mean of the local C_f errors; the
  // midpoint rule on x^-1/2 adds < 1e-4 there).
  EXPECT_TRUE(fsi::testing::report_at_most("Blasius drag by SurfaceLoads, medium grid",
                                           "|D / D_Blasius - 1| 0.25<=x<=0.75", std::abs(m.drag_ratio - 1.0),
                                           0.02));
  // 1% of U on u/U at each of the three stations: twice the discretisation error of this
  // grid (measured 0.52% at worst, x = 0.3; it falls to 0.16% on the 160 x 128 grid, so it
  // is grid error and the bound leaves room for its variation between compilers, not for
  // a model error).
  for (std::size_t s = 0; s < kStations.size(); ++s)
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("Blasius u/U medium grid x={}", kStations[s]),
                                             "max abs. error eta<=8", m.profile_error[s], 0.01));
  // Grid convergence: each refinement must reduce both errors (checked, and the observed
  // orders reported), but no order is asserted here. The measured orders, C_f 0.52, 0.90,
  // 0.84 and u/U 0.74, 0.68, 0.98 over the three refinements (blasius_convergence.md), lie
  // between first and second order, and no bound on them could tell a first-order from a
  // second-order scheme: the leading-edge singularity of the Blasius layer (C_f ~ x^-1/2,
  // felt downstream), the maxima (L-inf) and a grid family that is not geometrically similar
  // (doubling nj at half the first cell lowers the stretching ratio 1.38 -> 1.20 -> 1.10)
  // all pull the observed order down by amounts we cannot bound. The order of the
  // discretisation is shown where the solution is smooth: the manufactured-solution study
  // (verification/fluid/test_mms.cpp) asserts observed orders >= 1.9 (L2) and 1.8 (L-inf)
  // on the same viscous Roe/MUSCL residual with preconditioning. This test validates the
  // values against Blasius and that refining the grid brings them closer.
  for (std::size_t l = 1; l < r.size(); ++l) {
    const std::string tag = fmt::format("Blasius {}->{}", r[l - 1].name, r[l].name);
    EXPECT_LT(r[l].cf_edge_error, r[l - 1].cf_edge_error) << tag << ": C_f error (U_e) did not fall";
    EXPECT_LT(r[l].profile_error_max, r[l - 1].profile_error_max) << tag << ": u/U error did not fall";
    fsi::testing::report(tag, "observed order C_f (U_e), not asserted",
                         std::log2(r[l - 1].cf_edge_error / r[l].cf_edge_error), NAN, true);
    fsi::testing::report(tag, "observed order u/U, not asserted",
                         std::log2(r[l - 1].profile_error_max / r[l].profile_error_max), NAN, true);
  }
  if (full_study()) {
    // The same bounds on the finer grids: there the U∞-based C_f error tends to the far-field
    // offset (U_e = 1.007 U∞: measured 1.30% and 1.54%, while the U_e-based error falls to
    // 0.44%), and the profile error falls (0.32%, 0.16%).
    for (std::size_t l = 2; l < r.size(); ++l) {
      EXPECT_TRUE(fsi::testing::report_at_most("Blasius C_f " + r[l].name + " grid",
                                               "max rel. error 0.25<=x<=0.75", r[l].cf_error, 0.02));
      EXPECT_TRUE(fsi::testing::report_at_most("Blasius u/U " + r[l].name + " grid", "max abs. error eta<=8",
                                               r[l].profile_error_max, 0.01));
    }
    if (std::getenv("FSI_WRITE_TABLES") != nullptr) {
      std::ofstream out(fsi::testing::source_path("validation/fluid/blasius_convergence.md"));
      out << table;
    }
  }
}
