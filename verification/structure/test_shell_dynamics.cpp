// ShellDynamics (shell model + CR inertia + base motion as a DynamicProblem),
// checked against answers it does not produce: rigid-body free flight
// (invariance of the internal force, analytic kinetic energy, conservation of
// momentum), the equivalence of the moving-frame (seed eqs. 24-26) and
// absolute-frame formulations of a plunging cantilever, a residual round-off
// floor that does not depend on where the mesh lies, and tangent solves by GMRES
// with a step's first factorisation that leave Newton's iterations as they were.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>

#include "core/log.hpp"
#include "io/surface_mesher.hpp"
#include "structure/base_motion.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/hht.hpp"
#include "structure/loads.hpp"
#include "structure/shell_dynamics.hpp"
#include "structure/shell_model.hpp"
#include "support/report.hpp"

using namespace fsi;
using namespace fsi::structure;

namespace {

ShellModel plate_model(double lx, double ly, int nx, int ny, double E, double nu, double t, double rho) {
  io::PlateParams p;
  p.lx = lx;
  p.ly = ly;
  p.nx = nx;
  p.ny = ny;
  return ShellModel(io::make_plate(p), std::make_shared<IsotropicSection>(E, nu, t, rho));
}

// u_p = ½ a t² n: a support motion that every Newmark scheme integrates exactly
// (constant acceleration), so both frames must agree to solver tolerance.
class UniformAcceleration final : public BaseMotion {
 public:
  explicit UniformAcceleration(Vec3 a) : a_(a) {}
  std::string type() const override { return "uniform_acceleration"; }
  Vec3 displacement(double t) const override { return 0.5 * t * t * a_; }
  Vec3 velocity(double t) const override { return t * a_; }
  Vec3 acceleration(double) const override { return a_; }
  Vec3 rotation(double) const override { return Vec3::Zero(); }
  Vec3 angular_velocity(double) const override { return Vec3::Zero(); }
  Vec3 angular_acceleration(double) const override { return Vec3::Zero(); }

 private:
  Vec3 a_;
};

}  // namespace

// Free flight of an unsupported plate: translation + spin about its normal (a
// principal axis, the largest moment of inertia: stable). Exact solution: a rigid
// motion, zero internal force, constant kinetic energy and momenta.
TEST(ShellDynamics, FreeFlightRigidTranslationAndSpin) {
  const double lx = 1.0, ly = 0.5, t = 0.01, rho = 1000.0, E = 1e8;
  ShellModel model = plate_model(lx, ly, 4, 2, E, 0.3, t, rho);
  model.finalize();
  ShellDynamics problem(model, nullptr);
  const Vec3 v0(0.3, 0.2, 0.0), w0(0.0, 0.0, 2.0), c(0.5 * lx, 0.5 * ly, 0.0);
  const double m = rho * t * lx * ly;
  const double izz = rho * t * lx * ly * (lx * lx + ly * ly) / 12.0;
  // Analytic: ½ m |v_c|² + ½ I_zz ω² (the rotary inertia J has no component about the normal).
  const double ke_exact = 0.5 * m * v0.squaredNorm() + 0.5 * izz * w0.squaredNorm();  // at t = 0
  const Vec3 p_exact = m * v0;
  const Vec3 l_exact = m * c.cross(v0) + izz * w0;  // about the origin

  auto run = [&](int steps, const Vec3& w, double& ke_err, double& p_err, double& l_err, double& f_max) {
    HhtOptions o;
    o.alpha = 0.0;
    HhtIntegrator hht(problem, o);
    const VecX q0 = problem.reference_configuration();
    const VecX v = problem.rigid_velocity(v0, w, c);
    const double ke_ref = 0.5 * m * v0.squaredNorm() + 0.5 * izz * w.squaredNorm();
    const Vec3 l_ref = m * c.cross(v0) + izz * w;
    hht.initialize(0.0, q0, v, VecX::Zero(problem.num_unknowns()));
    const double h = 1.0 / steps;  // one second: ~1/3 of a revolution
    ke_err = p_err = l_err = f_max = 0.0;
    for (int k = 0; k < steps; ++k) {
      hht.solve_step(h);
      hht.commit();
      const DynamicState& s = hht.committed();
      f_max = std::max(f_max, s.static_residual.lpNorm<Eigen::Infinity>());
      Vec3 p, l;
      problem.momentum(s.q, s.v, s.time, p, l);
      ke_err = std::max(ke_err, std::abs(problem.kinetic_energy(s.q, s.v, s.time) - ke_ref) / ke_ref);
      p_err = std::max(p_err, (p - p_exact).norm() / p_exact.norm());
      l_err = std::max(l_err, (l - l_ref).norm() / l_ref.norm());
    }
  };
  // At t = 0 the interpolated rigid field is exact: energy and momenta exact to round-off.
  {
    const VecX q0 = problem.reference_configuration();
    const VecX v = problem.rigid_velocity(v0, w0, c);
    Vec3 p, l;
    problem.momentum(q0, v, 0.0, p, l);
    const double e0 = std::abs(problem.kinetic_energy(q0, v, 0.0) - ke_exact) / ke_exact;
    // 1e-13: a few hundred round-offs of the element sums.
    EXPECT_TRUE(fsi::testing::report_at_most("free flight t=0", "rel. kinetic energy error", e0, 1e-13));
    EXPECT_TRUE(fsi::testing::report_at_most("free flight t=0", "rel. angular momentum error",
                                             (l - l_exact).norm() / l_exact.norm(), 1e-13));
  }
  // (a) Pure translation: an exact rigid motion of the discrete system (Newmark is
  // exact for constant velocity), so the CR element sees only round-off deformation:
  // |f_int| ~ ε E t L ≈ 2e-16·1e8·0.01·1 = 2e-10 N; bound 1e-8 N (×50 for the sums).
  double ke0, p0, l0, f0;
  run(50, Vec3::Zero(), ke0, p0, l0, f0);
  EXPECT_TRUE(fsi::testing::report_at_most("free flight, translation", "max |f_int| [N]", f0, 1e-8));
  // Kinetic energy ½ m v² to round-off (1e-12: sums over 16 elements, 50 steps of drift).
  EXPECT_TRUE(
      fsi::testing::report_at_most("free flight, translation", "rel. kinetic energy error", ke0, 1e-12));
  // (b) Translation + spin. A spinning elastic plate is NOT force-free: the membrane
  // carries the centripetal force (stretch ~ ρω²L²/E = 1e-5 here), so f_int is not
  // at round-off. What is exact:
  double ke1, p1, l1, f1, ke2, p2, l2, f2;
  run(50, w0, ke1, p1, l1, f1);
  run(100, w0, ke2, p2, l2, f2);
  // Linear momentum: M constant and Σ f_int = 0 (a rigid-motion invariant element) →
  // conserved by any Newmark scheme to the Newton tolerance (bound 1e-9).
  EXPECT_TRUE(fsi::testing::report_at_most("free flight, spin", "rel. linear momentum drift",
                                           std::max(p1, p2), 1e-9));
  // Kinetic energy and angular momentum: the trapezoidal rule (α = 0) moves nodes on
  // chords: O(h²) drift (measured 3e-4 / 1.7e-4 at h = 0.01 s, ωh = 0.02) plus the
  // O(ρω²L²/E) = 1e-5 centrifugal stretch; bounds 1e-3 at h = 0.01 s and second
  // order between h = 0.02 and 0.01 (log2 ratio ≥ 1.8).
  EXPECT_TRUE(fsi::testing::report_at_most("free flight, spin", "rel. kinetic energy drift", ke2, 1e-3));
  EXPECT_TRUE(fsi::testing::report_at_most("free flight, spin", "rel. angular momentum drift", l2, 1e-3));
  EXPECT_TRUE(
      fsi::testing::report_at_least("free flight, spin", "energy drift order", std::log2(ke1 / ke2), 1.8));
  EXPECT_TRUE(fsi::testing::report_at_least("free flight, spin", "angular momentum drift order",
                                            std::log2(l1 / l2), 1.8));
}

// A cantilever strip whose root accelerates uniformly: moving frame (q relative to
// the support, load +M a_m) vs absolute frame (root displacement prescribed). With
// a constant support acceleration the Newmark formulas are exact for the support
// motion, so the absolute tip motions must agree to the Newton tolerance.
TEST(ShellDynamics, MovingFrameEqualsAbsoluteFrame) {
  auto tip_history = [](std::shared_ptr<const BaseMotion> motion, MotionFrame frame, int steps, double t_end,
                        std::vector<double>& tip) {
    ShellModel model = plate_model(1.0, 0.2, 8, 2, 7e10, 0.3, 0.002, 2700.0);
    BoundaryCondition bc;
    bc.group = "xmin";
    bc.type = BcType::clamped;
    apply(bc, model);
    model.finalize();
    ShellDynamicsOptions o;
    o.frame = frame;
    ShellDynamics problem(model, motion, o);
    HhtOptions ho;
    ho.alpha = -0.1;
    // Round-off floor of the CR internal force: ~ε E t L per node sum (4e-8 N measured
    // here); the absolute Newton tolerance 100 ε E t L = 3e-6 N sits above it.
    ho.absolute_tolerance = 100 * 2.2e-16 * 7e10 * 0.002 * 1.0;
    HhtIntegrator hht(problem, ho);
    const VecX q0 = problem.reference_configuration();
    VecX v0 = VecX::Zero(problem.num_unknowns());
    if (frame == MotionFrame::absolute)
      v0 = problem.rigid_velocity(motion->velocity(0.0), Vec3::Zero(), Vec3::Zero());
    hht.initialize(0.0, q0, v0, problem.initial_acceleration(q0, v0, 0.0));
    const int tip_node = model.node_group("corner_11")[0];
    tip.clear();
    for (int k = 0; k < steps; ++k) {
      hht.solve_step(t_end / steps);
      hht.commit();
      tip.push_back(problem.absolute_displacements(hht.committed().q, hht.committed().time)[tip_node].z());
    }
  };
  auto max_diff = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0, s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      d = std::max(d, std::abs(a[i] - b[i]));
      s = std::max(s, std::abs(a[i]));
    }
    return d / s;
  };
  if (std::getenv("FSI_DEBUG")) log::set_level(log::Level::debug);
  std::vector<double> a, b;
  auto acc = std::make_shared<UniformAcceleration>(Vec3(0.0, 0.0, 3.0));
  tip_history(acc, MotionFrame::moving, 60, 0.6, a);
  tip_history(acc, MotionFrame::absolute, 60, 0.6, b);
  // Newton stops at 1e-10 relative residual; the two runs differ by that, amplified
  // by the conditioning of the dynamic tangent (~1e2): bound 1e-7.
  EXPECT_TRUE(fsi::testing::report_at_most("moving vs absolute frame, uniform acceleration",
                                           "max rel. tip difference", max_diff(a, b), 1e-7));

  // A sinusoidal plunge: Newmark is not exact for the support motion, so the frames
  // differ by the O(h²) time-discretisation error; the difference must fall at second order.
  auto plunge = std::make_shared<PlungeMotion>(0.05, 2.0 * std::numbers::pi * 2.0, 0.0, Vec3::UnitZ());
  std::vector<double> c1, d1, c2, d2;
  tip_history(plunge, MotionFrame::moving, 50, 0.5, c1);
  tip_history(plunge, MotionFrame::absolute, 50, 0.5, d1);
  tip_history(plunge, MotionFrame::moving, 100, 0.5, c2);
  tip_history(plunge, MotionFrame::absolute, 100, 0.5, d2);
  const double e1 = max_diff(c1, d1), e2 = max_diff(c2, d2);
  // Bound 1e-2: the measured O(h²) gap at h = 5 ms (ωh = 0.06) is ~1e-3.
  EXPECT_TRUE(fsi::testing::report_at_most("moving vs absolute frame, plunge",
                                           "max rel. tip difference at dt/2", e2, 1e-2));
  EXPECT_TRUE(fsi::testing::report_at_least("moving vs absolute frame, plunge", "order of the difference",
                                            std::log2(e1 / e2), 1.7));
}

namespace {

// The round-off floor of the static residual r = f_int − f_ext that the HHT Newton
// iteration drives to zero, on the slender Sze strip (L = 10, b = 1, h = 0.1,
// E = 1.2e6, ν = 0) under a small axial end load 0.02 P_cr: the membrane strain is
// ~5e-7, so f_int is a small difference of O(element size) local coordinates. With
// absolute positions in the configuration the floor was ~ε|x| E t per DOF and grew
// with the distance of the mesh from the origin; with displacements and
// element-relative positions it is ~ε h E t wherever the mesh lies (as the static
// path, test_static_solver's Newton.ResidualFloorIsIndependentOfTheMeshPosition).
double dynamic_residual_floor(double shift_x) {
  io::PlateParams pp;
  pp.lx = 10.0;
  pp.ly = 1.0;
  pp.nx = 16;
  pp.ny = 2;
  io::TriMesh mesh = io::make_plate(pp);
  for (auto& x : mesh.nodes) x.x() += shift_x;
  ShellModel m(std::move(mesh), std::make_shared<IsotropicSection>(1.2e6, 0.0, 0.1, 3.1314e-4));
  BoundaryCondition bc;
  bc.group = "xmin";
  bc.type = BcType::clamped;
  apply(bc, m);
  m.finalize();
  const double ei = 1.2e6 * 0.1 * 0.1 * 0.1 / 12.0,
               p_cr = std::numbers::pi * std::numbers::pi * ei / (4.0 * 100.0);
  LoadSet loads(m);
  loads.add_line_load("xmax", Vec3(-0.02 * p_cr, 0.0, 0.0));
  ShellDynamics problem(m, nullptr, {}, &loads);
  const int n = problem.num_unknowns();
  const VecX zero = VecX::Zero(n);
  const double load = m.reduce(loads.reference_full()).norm();
  VecX q = problem.reference_configuration();
  DynamicEvaluation ev;
  std::vector<double> rel;
  for (int it = 0; it < 10; ++it) {  // plain Newton on r(q) = 0, past convergence: the floor
    problem.evaluate(q, zero, zero, 0.0, true, ev);
    rel.push_back(ev.static_residual.norm() / load);
    q = problem.retract(q, problem.solve(ev.stiffness, -ev.static_residual));
  }
  // Iterations 3..9: Newton has converged after 2 (linear regime); the rest is noise.
  return *std::max_element(rel.begin() + 3, rel.end());
}

}  // namespace

TEST(ShellDynamics, ResidualFloorIsIndependentOfTheMeshPosition) {
  const double at_origin = dynamic_residual_floor(0.0), far = dynamic_residual_floor(990.0);
  // The static path measures 3.8e-9 and 3.4e-9 here (absolute coordinates: 2.1e-8 and
  // 2.3e-6). 1e-8 is the static default tolerance; a factor 3 between the two allows
  // for the random round-off pattern (absolute coordinates gave a factor ~100).
  EXPECT_TRUE(
      fsi::testing::report_at_most("dynamic residual floor: Sze strip, 0.02 P_cr axial, at the origin",
                                   "max |r| / |f_ext| after convergence", at_origin, 1e-8));
  EXPECT_TRUE(fsi::testing::report_at_most("dynamic residual floor: Sze strip, moved to x = 990",
                                           "max |r| / |f_ext| after convergence", far, 1e-8));
  EXPECT_TRUE(fsi::testing::report_at_most("dynamic residual floor: Sze strip",
                                           "floor ratio moved / at origin", far / at_origin, 3.0));
}

namespace {

// The shell with an explicit (zero) inertia stiffness: HhtIntegrator then builds the
// dynamic tangent with Eigen's sparse sums and product instead of filling the fixed
// pattern in place; both must give the same steps.
class GenericTangentShell final : public DynamicProblem {
 public:
  explicit GenericTangentShell(ShellDynamics& p) : p_(p) {}
  int num_unknowns() const override { return p_.num_unknowns(); }
  VecX retract(const VecX& q, const VecX& d) const override { return p_.retract(q, d); }
  VecX difference(const VecX& a, const VecX& b, SparseMatrix* j) const override {
    return p_.difference(a, b, j);
  }
  void evaluate(const VecX& q, const VecX& v, const VecX& a, double t, bool tangents,
                DynamicEvaluation& out) override {
    p_.evaluate(q, v, a, t, tangents, out);
    if (tangents) out.inertia_stiffness = SparseMatrix(p_.num_unknowns(), p_.num_unknowns());
  }
  VecX solve(const SparseMatrix& a, const VecX& b) override { return p_.solve(a, b); }
  void start_newton_solve() override { p_.start_newton_solve(); }

 private:
  ShellDynamics& p_;
};

}  // namespace

TEST(ShellDynamics, FixedPatternTangentEqualsSparseAlgebra) {
  ShellModel model = plate_model(0.3, 0.1, 6, 2, 7e10, 0.3, 0.001, 2700.0);
  BoundaryCondition bc;
  bc.group = "xmin";
  bc.type = BcType::clamped;
  apply(bc, model);
  model.finalize();
  auto motion = std::make_shared<PlungeMotion>(0.01, 2.0 * std::numbers::pi * 20.0, 0.0, Vec3::UnitZ());
  std::vector<VecX> q[2];
  for (int generic = 0; generic < 2; ++generic) {
    ShellDynamics shell(model, motion);
    GenericTangentShell wrapped(shell);
    DynamicProblem& problem = generic ? static_cast<DynamicProblem&>(wrapped) : shell;
    HhtOptions ho;
    ho.alpha = -0.1;
    ho.absolute_tolerance = 100 * 2.2e-16 * 7e10 * 0.001 * 0.3;  // above the round-off floor
    HhtIntegrator hht(problem, ho);
    const VecX q0 = shell.reference_configuration(), v0 = VecX::Zero(shell.num_unknowns());
    hht.initialize(0.0, q0, v0, shell.initial_acceleration(q0, v0, 0.0));
    for (int k = 0; k < 20; ++k) {
      hht.solve_step(1e-3);
      hht.commit();
      q[generic].push_back(hht.committed().q);
    }
  }
  double worst = 0, scale = 0;
  for (std::size_t k = 0; k < q[0].size(); ++k) {
    worst = std::max(worst, (q[0][k] - q[1][k]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, q[0][k].head(3 * model.num_nodes()).lpNorm<Eigen::Infinity>());
  }
  // The same tangent up to the summation order of (c_m M + c_g C) D: round-off in
  // the Newton corrections, ~1e-12 of the motion after Newton's tolerance.
  EXPECT_GT(scale, 1e-4);
  EXPECT_TRUE(fsi::testing::report_at_most("HHT fixed-pattern tangent vs sparse algebra",
                                           "max |Δq| / max |q|", worst / scale, 1e-9));
}

namespace {

struct ReuseRun {
  std::vector<VecX> q;
  std::vector<int> iterations;
  long newton = 0, factorizations = 0, products = 0;
  bool redo_exact = false;
};

// A cantilever plate (clamped at y = 0 or x = 0) plunging with amplitude z0 at f,
// `steps` HHT steps of 1/(per_period f), with or without factor reuse.
ReuseRun plunging_plate(bool reuse, double lx, double ly, int nx, int ny, const std::string& clamp, double z0,
                        double f, int per_period, int steps) {
  ShellModel model = plate_model(lx, ly, nx, ny, 7e10, 0.3, 0.001, 2700.0);
  BoundaryCondition bc;
  bc.group = clamp;
  bc.type = BcType::clamped;
  apply(bc, model);
  model.finalize();
  auto motion = std::make_shared<PlungeMotion>(z0, 2.0 * std::numbers::pi * f, 0.0, Vec3::UnitZ());
  ShellDynamicsOptions so;
  so.reuse_factorization = reuse;
  ShellDynamics shell(model, motion, so);
  HhtOptions ho;
  ho.alpha = -0.1;
  ho.absolute_tolerance = 100 * 2.2e-16 * 7e10 * 0.001 * 0.3;  // above the round-off floor
  HhtIntegrator hht(shell, ho);
  const VecX q0 = shell.reference_configuration(), v0 = VecX::Zero(shell.num_unknowns());
  hht.initialize(0.0, q0, v0, shell.initial_acceleration(q0, v0, 0.0));
  const long f0 = shell.tangent_solver().num_factorizations();
  const double dt = 1.0 / (per_period * f);
  ReuseRun r;
  for (int k = 0; k < steps; ++k) {
    r.iterations.push_back(hht.solve_step(dt).iterations);
    r.newton += r.iterations.back();
    if (k == steps - 1) {  // a redo of the step is exact: it starts afresh
      const VecX first = hht.trial().q;
      hht.undo();
      hht.solve_step(dt);
      r.redo_exact = (hht.trial().q - first).lpNorm<Eigen::Infinity>() == 0.0;
    }
    hht.commit();
    r.q.push_back(hht.committed().q);
  }
  r.factorizations = shell.tangent_solver().num_factorizations() - f0;
  r.products = shell.tangent_solver().num_krylov_iterations();
  return r;
}

// max |Δq| / max |q| (translations) over the steps.
double relative_difference(const ReuseRun& a, const ReuseRun& b, int nodes) {
  double worst = 0, scale = 0;
  for (std::size_t k = 0; k < a.q.size(); ++k) {
    worst = std::max(worst, (a.q[k] - b.q[k]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, a.q[k].head(3 * nodes).lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(scale, 1e-4);
  return worst / scale;
}

}  // namespace

// reuse_factorization (one factorisation per step, GMRES with it for the later Newton
// iterations) against a factorisation at every Newton iteration: the same Newton
// iterations and steps, on a plate of the Heathcote kind (0.1 × 0.3 m, 1 mm, plunging
// 17.5 mm at 1.74 Hz = kG 1.82, 40 steps per period: the tangent moves little within a
// step, one factorisation per step) and on a violently driven one (0.3 × 0.1 m, 1 cm at
// 20 Hz, twice its first bending frequency, 20 steps per period: large rotations
// within a step, where GMRES often misses its tolerance and the step factorises again).
TEST(ShellDynamics, FactorReuseKeepsTheNewtonIterations) {
  struct Case {
    const char* name;
    double lx, ly;
    int nx, ny;
    const char* clamp;
    double z0, f;
    int per_period, steps;
    bool mild;
  };
  for (const Case& c : {Case{"Heathcote-like plate", 0.1, 0.3, 4, 12, "ymin", 0.0175, 1.74, 40, 30, true},
                        Case{"violently driven plate", 0.3, 0.1, 12, 4, "xmin", 0.01, 20.0, 20, 25, false}}) {
    SCOPED_TRACE(c.name);
    const ReuseRun direct =
        plunging_plate(false, c.lx, c.ly, c.nx, c.ny, c.clamp, c.z0, c.f, c.per_period, c.steps);
    const ReuseRun reuse =
        plunging_plate(true, c.lx, c.ly, c.nx, c.ny, c.clamp, c.z0, c.f, c.per_period, c.steps);
    EXPECT_EQ(direct.iterations, reuse.iterations);
    EXPECT_GT(direct.newton, 2 * c.steps);  // there are later iterations to reuse the factors in
    EXPECT_EQ(direct.factorizations, direct.newton + direct.iterations.back());  // one per iteration
    EXPECT_EQ(direct.products, 0);
    EXPECT_GT(reuse.products, 0);
    EXPECT_TRUE(reuse.redo_exact);
    if (c.mild)
      EXPECT_EQ(reuse.factorizations, c.steps + 1);  // one per step (and the redo)
    else  // falling back costs GMRES products, never more factorisations than direct
      EXPECT_TRUE(fsi::testing::report_at_most(
          std::string("factor reuse: ") + c.name, "factorisations with reuse / without",
          double(reuse.factorizations) / double(direct.factorizations), 1.0 - 1e-9));
    const int nodes = (c.nx + 1) * (c.ny + 1);
    // Corrections equal to GMRES's 1e-12 (relative): after Newton's tolerance the steps
    // agree to ~1e-12 of the motion, as the two tangent assemblies above.
    EXPECT_TRUE(fsi::testing::report_at_most(
        std::string("HHT with factor reuse vs a factorisation per Newton iteration: ") + c.name,
        "max |Δq| / max |q|", relative_difference(direct, reuse, nodes), 1e-9));
  }
}
