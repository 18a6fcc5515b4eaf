// Static solvers: linear cantilever strip against beam theory, quadratic
// convergence of Newton-Raphson on the CR shell, Newton on an analytic
// problem, step cutting and its error message, and the cylindrical arc length
// through the limit points of a problem with a known equilibrium path.
#include "structure/static_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "io/surface_mesher.hpp"
#include "structure/arc_length.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/loads.hpp"
#include "structure/shell_model.hpp"
#include "structure/sparse_solver.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::structure;

/// Observed order of convergence of a step from its last three residuals above `floor`:
/// p = log(r_k/r_{k-1}) / log(r_{k-1}/r_{k-2}) (→ 2 for Newton in the asymptotic range).
/// Returns +inf when fewer than three residuals lie above the floor.
double final_order(const std::vector<IterationRecord>& it, double floor) {
  std::vector<double> r;
  for (const auto& i : it)
    if (i.residual > floor) r.push_back(i.residual);
  if (r.size() < 3) return INFINITY;
  const std::size_t k = r.size() - 1;
  return std::log(r[k] / r[k - 1]) / std::log(r[k - 1] / r[k - 2]);
}

// ---- analytic test systems -------------------------------------------------

/// Two uncoupled DOFs: r1 = g(u1) − λ, r2 = k u2 − λ/2 with g(u) = u(u − 1)(u − 2).
/// The path λ = g(u1) has limit points at u1 = 1 ∓ 1/√3, λ = ±2/(3√3).
class CubicSystem final : public StaticSystem {
 public:
  CubicSystem() {
    k_.resize(2, 2);
    k_.insert(0, 0) = 1.0;
    k_.insert(1, 1) = 1.0;
    k_.makeCompressed();
  }
  static double g(double u) { return u * (u - 1.0) * (u - 2.0); }
  static double dg(double u) { return 3 * u * u - 6 * u + 2; }
  int num_equations() const override { return 2; }
  void set_load_factor(double) override {}
  void evaluate(double lambda, VecX& r, VecX& q, bool tangent) override {
    q = Eigen::Vector2d(1.0, 0.5);
    r = Eigen::Vector2d(g(u_[0]) - lambda, kk * u_[1] - 0.5 * lambda);
    if (tangent) {
      k_.coeffRef(0, 0) = dg(u_[0]);
      k_.coeffRef(1, 1) = kk;
    }
  }
  const SparseMatrix& tangent() const override { return k_; }
  void apply_increment(const VecX& du) override { u_ += du; }
  void commit() override { committed_ = u_; }
  void revert() override { u_ = committed_; }
  Eigen::Vector2d u_ = Eigen::Vector2d::Zero(), committed_ = Eigen::Vector2d::Zero();
  double kk = 2.0;

 private:
  SparseMatrix k_;
};

TEST(Newton, AnalyticSystemConvergesQuadratically) {
  CubicSystem s;
  NewtonOptions o;
  o.steps = 4;
  o.final_load_factor = 0.3;  // below the limit point 0.3849
  o.tol_residual = 1e-12;
  o.tol_energy = 1e-24;
  const auto res = solve_newton(s, o);
  ASSERT_EQ(res.steps.size(), 4u);
  // exact: g(u1) = 0.3, u2 = 0.15/2
  EXPECT_NEAR(CubicSystem::g(s.u_[0]), 0.3, 1e-12);  // = tol_residual × |q| scale
  EXPECT_NEAR(s.u_[1], 0.075, 1e-14);
  // observed order from the last three residuals of each step above the round-off floor
  double worst = 10;
  for (const auto& st : res.steps)
    worst = std::min(worst, final_order(st.iterations, 1e-13));  // floor ≈ 1e3 ε
  // Newton on a smooth scalar root: order 2; 1.8 leaves room for the pre-asymptotic first iterations
  EXPECT_TRUE(fsi::testing::report_at_least("Newton: cubic test system", "observed order", worst, 1.8));
}

TEST(Newton, BeyondLimitPointFailsWithLoadLevelAndHistory) {
  CubicSystem s;
  NewtonOptions o;
  o.steps = 4;
  o.final_load_factor = 0.6;  // above the limit point 2/(3√3) = 0.3849 (u1 < 1 branch)
  o.max_iterations = 15;
  o.max_cuts = 3;
  try {
    solve_newton(s, o);
    // Newton may jump to the far branch u1 > 2 on a big enough step; a step size of 0.15 from
    // 0.3 does not (the tangent turns negative), so reaching here is a failure.
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("Last converged load factor"), std::string::npos) << m;
    EXPECT_NE(m.find("Relative residuals"), std::string::npos) << m;
    EXPECT_NE(m.find("arc_length"), std::string::npos) << m;
  }
}

TEST(ArcLength, FollowsBothLimitPointsOfTheCubicPath) {
  CubicSystem s;
  ArcLengthOptions o;
  o.final_load_factor = 1.0;
  o.max_steps = 200;
  o.initial_increment = 0.05;
  o.tol_residual = 1e-12;
  o.tol_energy = 1e-24;
  o.max_growth = 1.0;  // keep Δl fixed so the sampling of the limit points is known
  double lam_max = -1, lam_min = 1, path_err = 0, u_last = 0;
  bool monotone_u = true;
  solve_arc_length(s, o, [&](const StepRecord& st) {
    if (s.u_[0] < 1.0) lam_max = std::max(lam_max, st.load_factor);
    if (s.u_[0] > 1.0 && s.u_[0] < 2.0) lam_min = std::min(lam_min, st.load_factor);
    path_err = std::max(path_err, std::abs(CubicSystem::g(s.u_[0]) - st.load_factor));
    path_err = std::max(path_err, std::abs(s.kk * s.u_[1] - 0.5 * st.load_factor));
    if (s.u_[0] < u_last) monotone_u = false;
    u_last = s.u_[0];
  });
  const double lim = 2.0 / (3.0 * std::sqrt(3.0));
  // the path must have passed the far branch: u1 > 2 where g = 1 at u1 ≈ 2.3247
  EXPECT_GT(s.u_[0], 2.0);
  EXPECT_TRUE(monotone_u) << "the arc length turned back on the path";
  // every converged point lies on the path to the residual tolerance (1e-12 of |q| ≈ 1)
  EXPECT_TRUE(fsi::testing::report_at_most("arc length: cubic path", "max |g(u) − λ|", path_err, 1e-10));
  // the discrete points bracket the limit loads: the largest sampled λ before the snap is within
  // the step's curvature error (Δl ≈ 0.05 → δλ ≈ |g''| Δl²/8 ≈ 1e-3) of the exact maximum
  EXPECT_TRUE(fsi::testing::report_at_most("arc length: cubic path", "|λ_max − 2/(3√3)|",
                                           std::abs(lam_max - lim), 3e-3));
  EXPECT_TRUE(fsi::testing::report_at_most("arc length: cubic path", "|λ_min + 2/(3√3)|",
                                           std::abs(lam_min + lim), 3e-3));
  EXPECT_LE(lam_max, lim + 1e-10);  // equilibrium points can never exceed the limit load
}

// ---- shell problems ----------------------------------------------------------

std::shared_ptr<IsotropicSection> strip_section(double nu = 0.0) {
  return std::make_shared<IsotropicSection>(1.2e6, nu, 0.1, 0.0);
}

// Clamped at its edge xmin; the mesh moved by shift_x along x.
ShellModel cantilever(double L, double b, int nx, int ny, double shift_x = 0.0) {
  io::PlateParams p;
  p.lx = L;
  p.ly = b;
  p.nx = nx;
  p.ny = ny;
  io::TriMesh mesh = io::make_plate(p);
  for (auto& x : mesh.nodes) x.x() += shift_x;
  ShellModel m(std::move(mesh), strip_section());
  BoundaryCondition bc;
  bc.group = "xmin";
  bc.type = BcType::clamped;
  apply(bc, m);
  m.finalize();
  return m;
}

TEST(LinearStatic, CantileverStripTipLoadMatchesBeamTheory) {
  // E = 1.2e6, ν = 0, L = 10, b = 1, h = 0.1 (EI = 100), tip shear P = 1e-3 (linear range).
  // With ν = 0 the plate strip has no anticlastic effect: Euler-Bernoulli w = PL³/3EI is exact.
  const double L = 10, b = 1, h = 0.1, E = 1.2e6, P = 1e-3;
  const double EI = E * b * h * h * h / 12.0;
  const double exact = P * L * L * L / (3 * EI);
  double worst = 0;
  for (int nx : {8, 16, 32}) {
    ShellModel m = cantilever(L, b, nx, 2);
    LoadSet loads(m);
    loads.add_line_load("xmax", Vec3(0, 0, P / b));
    ShellStaticSystem sys(m, loads);
    solve_linear(sys);
    double w = 0;
    for (int n : m.node_group("xmax")) w += m.displacement(n).z();
    w /= static_cast<double>(m.node_group("xmax").size());
    worst = std::max(worst, std::abs(w - exact) / exact);
  }
  // DKT strips: 9e-4 at 8 × 2 elements, ≤ 1e-4 beyond (measured); 1.5e-3 bounds all three meshes
  EXPECT_TRUE(fsi::testing::report_at_most("linear static: cantilever strip", "tip deflection rel. error",
                                           worst, 1.5e-3));
}

TEST(Newton, RollUpQuarterMomentQuadraticAndExact) {
  // Roll-up (Sze et al. 2004): L = 12, b = 1, h = 0.1, E = 1.2e6, ν = 0; M = π EI/(2L) bends the
  // strip into a quarter circle (α = ML/EI = π/2).
  const double L = 12, EI = 100.0;
  ShellModel m = cantilever(L, 1.0, 16, 1);
  const double alpha = M_PI / 2;
  const double M = alpha * EI / L;
  LoadSet loads(m);
  loads.add_point_moment("xmax", Vec3(0, -M, 0), Distribution::total);
  ShellStaticSystem sys(m, loads);
  NewtonOptions o;
  o.steps = 8;  // Δα = π/16 per step: the linear predictor of larger steps overstretches the strip
  o.tol_residual = 1e-8;
  o.tol_energy = 1e-16;
  const auto res = solve_newton(sys, o);
  double u = 0, w = 0;
  for (int n : m.node_group("xmax")) {
    u += m.displacement(n).x();
    w += m.displacement(n).z();
  }
  u /= 2;
  w /= 2;
  const double u_exact = -L * (1 - std::sin(alpha) / alpha);
  const double w_exact = L * (1 - std::cos(alpha)) / alpha;
  const double err = std::max(std::abs(u - u_exact), std::abs(w - w_exact)) / L;
  // 16 elements along a quarter circle: chord error of the facets ≈ (π/2/16)²/24 relative
  EXPECT_TRUE(fsi::testing::report_at_most("Newton: roll-up α = π/2", "tip error / L", err, 1e-3));
  // Quadratic convergence: the last three residuals of every step above the assembled round-off
  // floor (which is measured at 4e-11..5e-10 of the load here: EA L²/EI ~ 1e5 amplifies ε; 1e-8
  // keeps clear of it). Measured 1.66: the 3-point estimate lies below 2 while the Newton constant
  // r_{k+1}/r_k² still grows (0.3 → 10 here); linear or superlinear-but-not-quadratic convergence
  // would give ≤ 1.2, so 1.5 separates them.
  double worst = 10;
  for (const auto& st : res.steps) {
    worst = std::min(worst, final_order(st.iterations, 1e-8));
  }
  EXPECT_TRUE(fsi::testing::report_at_least("Newton: roll-up α = π/2", "observed order", worst, 1.5));
}

// The round-off floor of the Newton residual on the slender Sze strip (L = 10, h = 0.1,
// E = 1.2e6) under a small axial end load, 0.02 P_cr (P_cr = π² EI / 4L²): the
// membrane strain is ~5e-7, so the CR internal force is a small difference of
// O(element size) local coordinates. With positions handed to the element in absolute
// coordinates the floor was ~ε|x| E t per DOF: 2.1e-8 of |q| at the origin, 2.3e-6
// with the strip moved to x = 990 (so the default tolerance 1e-8 was out of reach).
// Positions relative to the element (ShellModel::element_state) make it ~ε h E t.
double residual_floor(double shift_x) {
  ShellModel m = cantilever(10.0, 1.0, 16, 2, shift_x);
  const double ei = 1.2e6 * 0.1 * 0.1 * 0.1 / 12.0,
               p_cr = std::numbers::pi * std::numbers::pi * ei / (4.0 * 100.0);
  LoadSet loads(m);
  loads.add_line_load("xmax", Vec3(-0.02 * p_cr, 0.0, 0.0));  // b = 1: N/m = N
  ShellStaticSystem sys(m, loads);
  SparseSolver solver(SparseSolver::Kind::lu);
  VecX r, q;
  std::vector<double> rel;
  sys.set_load_factor(1.0);
  for (int it = 0; it < 10; ++it) {  // plain Newton, past convergence: the floor
    sys.evaluate(1.0, r, q, true);
    rel.push_back(r.norm() / q.norm());
    solver.factorize(sys.tangent());
    sys.apply_increment(solver.solve(-r));
  }
  // Iterations 3..9: Newton has converged after 2 (linear regime); the rest is noise.
  return *std::max_element(rel.begin() + 3, rel.end());
}

TEST(Newton, ResidualFloorIsIndependentOfTheMeshPosition) {
  const double at_origin = residual_floor(0.0), far = residual_floor(990.0);
  // Measured 3.8e-9 and 3.4e-9 (before: 2.1e-8 and 2.3e-6). The default tolerance
  // 1e-8 must be reachable; a factor 3 between the two allows for the random
  // round-off pattern (absolute coordinates gave a factor 100 here).
  EXPECT_TRUE(fsi::testing::report_at_most("Newton floor: Sze strip, 0.02 P_cr axial, at the origin",
                                           "max |r| / |q| after convergence", at_origin, 1e-8));
  EXPECT_TRUE(fsi::testing::report_at_most("Newton floor: Sze strip, 0.02 P_cr axial, moved to x = 990",
                                           "max |r| / |q| after convergence", far, 1e-8));
  EXPECT_TRUE(fsi::testing::report_at_most("Newton floor: Sze strip, 0.02 P_cr axial",
                                           "floor ratio moved / at origin", far / at_origin, 3.0));
}

TEST(Newton, UnconstrainedModelGivesClearError) {
  io::PlateParams p;
  p.nx = 2;
  p.ny = 2;
  ShellModel m(io::make_plate(p), strip_section());
  m.finalize();
  LoadSet loads(m);
  loads.add_point_force("corner_11", Vec3(0, 0, 1), Distribution::per_node);
  ShellStaticSystem sys(m, loads);
  try {
    solve_linear(sys);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not constrained enough"), std::string::npos) << e.what();
  }
}

}  // namespace
