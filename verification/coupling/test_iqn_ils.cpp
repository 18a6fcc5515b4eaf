// Verification of coupling/iqn_ils on fixed points with known answers:
// - a linear N-unknown fixed point is solved after N + 1 updates (the secant
//   columns then span R^N; Degroote et al. 2009 §3);
// - a nonlinear fixed point with a known root converges within a bounded window;
// - the QR update, filter, reuse and block scaling against direct computations;
// - partitioned = monolithic on a spring-mass chain in an incompressible fluid
//   (added mass), whose monolithic solution converges at order 2 to the exact
//   modal solution; constant relaxation diverges there at the rate predicted by
//   the eigenvalues of the fixed-point map, IQN-ILS converges, and the energy
//   exchanged across the interface balances.
#include "coupling/iqn_ils.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <random>

#include "core/error.hpp"
#include "core/log.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::coupling;
constexpr double kEps = std::numeric_limits<double>::epsilon();

MatX random_matrix(int n, double scale, std::mt19937& g) {
  std::normal_distribution<double> nd(0.0, 1.0);
  MatX a(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a(i, j) = scale * nd(g);
  return a;
}

double condition(const MatX& a) {
  const Eigen::JacobiSVD<MatX> svd(a);
  return svd.singularValues()(0) / svd.singularValues()(a.cols() - 1);
}

// Runs one step from x0 of the fixed point x̃ = s(x); returns the evaluations used.
template <typename S>
int solve_step(Accelerator& acc, VecX& x, S&& s, int max_iterations) {
  acc.begin_step();
  int evaluations = 0;
  for (; evaluations < max_iterations;) {
    const VecX xt = s(x);
    ++evaluations;
    const VecX next = acc.accelerate(x, xt);
    if (acc.converged()) {
      x = xt;
      break;
    }
    x = next;
  }
  acc.end_step();
  return evaluations;
}

TEST(IqnIls, LinearFixedPointInNPlusOneUpdates) {
  std::mt19937 g(21);
  for (int n : {4, 10, 25}) {
    // Spectral radius ≈ 1.2: plain fixed-point iteration diverges.
    const MatX a = random_matrix(n, 1.2 / std::sqrt(double(n)), g);
    const VecX b = random_matrix(n, 1.0, g).col(0);
    const VecX root = (MatX::Identity(n, n) - a).partialPivLu().solve(b);
    // The secant model is exact after N columns; the least-squares solve and
    // the root above then agree to κ(I − A)·ε relative; 100 κ ε as the bound.
    const double tol = 100.0 * condition(MatX::Identity(n, n) - a) * kEps;
    IqnIlsOptions o;
    o.initial_omega = 0.5;
    IqnIls acc(o, {0.0, tol});
    VecX x = VecX::Zero(n);
    const int evaluations = solve_step(
        acc, x, [&](const VecX& v) { return VecX(a * v + b); }, 4 * n);
    const int updates = evaluations - 1;  // the last evaluation only confirms convergence
    EXPECT_TRUE(fsi::testing::report_at_most("iqn-ils: linear " + std::to_string(n) + "-unknown fixed point",
                                             "updates to converge", updates, n + 1));
    EXPECT_LE((x - root).norm(), 10.0 * tol * root.norm());
  }
}

TEST(IqnIls, NonlinearFixedPointWithKnownRootWithinAWindow) {
  // x̃ = x* + A (x − x*) + 0.3 (x − x*)∘(x − x*): root x*, Jacobian A there
  // (spectral radius ≈ 1.3, plain iteration diverges). Start 0.2 away.
  std::mt19937 g(22);
  const int n = 6;
  const MatX a = random_matrix(n, 1.3 / std::sqrt(double(n)), g);
  const VecX root = random_matrix(n, 1.0, g).col(0);
  const VecX start = root + 0.2 * random_matrix(n, 1.0, g).col(0).normalized();
  const auto s = [&](const VecX& x) {
    const VecX e = x - root;
    return VecX(root + a * e + 0.3 * e.cwiseProduct(e));
  };
  IqnIlsOptions o;
  o.initial_omega = 0.5;
  IqnIls acc(o, {0.0, 1e-12});
  VecX x = start;
  const int evaluations = solve_step(acc, x, s, 60);
  // Window: at least N + 1 evaluations (the secant model needs N columns for
  // the linear part); at most 3(N + 1): the columns of the first iterates
  // sample the Jacobian A + 0.6 diag(e) at |e| ≈ 0.2, a model error of ~10 %
  // that the newer columns correct over roughly two more cycles of N updates.
  // (Observed: 16 evaluations. A broken update, e.g. plain relaxation, diverges.)
  fsi::log::info("iqn-ils nonlinear: {} evaluations, error {:.3e}", evaluations, (x - root).norm());
  EXPECT_GE(evaluations, n + 1);
  EXPECT_TRUE(fsi::testing::report_at_most("iqn-ils: nonlinear 6-unknown fixed point (root known)",
                                           "evaluations to rtol 1e-12", evaluations, 3 * (n + 1)));
  EXPECT_LE((x - root).norm(), 1e-10 * root.norm());  // residual 1e-12 |x̃|, |(I − A)^-1| ≲ 10
}

TEST(IqnIls, ZeroStartAndDependentColumnsAreFiltered) {
  // A map that returns the same output twice (x̃ = 0 for the first inputs, as a
  // solver started from a zero state) must not add a zero column, and a
  // repeated column direction is filtered instead of making R singular.
  IqnIlsOptions o;
  o.initial_omega = 0.5;
  IqnIls acc(o, {1e-14, 0.0});
  acc.begin_step();
  VecX x = VecX::Ones(3);
  x = acc.accelerate(x, VecX::Zero(3));
  x = acc.accelerate(x, VecX::Zero(3));  // Δr = r1 − r0 ≠ 0 but Δx̃ = 0: a valid column
  EXPECT_EQ(acc.columns(), 1);
  const VecX y = acc.accelerate(x, VecX::Zero(3));
  EXPECT_TRUE(y.allFinite());
  acc.end_step();
  // Linear map on R^2 fed with collinear increments: the third column is dependent.
  IqnIls acc2(o, {1e-14, 0.0});
  acc2.begin_step();
  const Eigen::Matrix2d a = (Eigen::Matrix2d() << 0.5, 0.2, 0.1, 0.3).finished();
  for (double t : {0.0, 1.0, 2.0, 4.0}) {
    const VecX xi = (VecX(2) << t, 2.0 * t).finished();  // inputs on one line
    acc2.accelerate(xi, a * xi);
  }
  EXPECT_EQ(acc2.columns(), 1);  // Δr all parallel: one column survives
  EXPECT_GE(acc2.filtered_columns(), 1);
  acc2.end_step();
}

TEST(IqnIls, ReusedColumnsSolveTheNextStepOfALinearProblemAtOnce) {
  // The same linear map in every step (only b changes): with the columns of
  // the previous step the model is already exact, so the second step needs one
  // update; without reuse it needs N + 1 again.
  std::mt19937 g(23);
  const int n = 8;
  const MatX a = random_matrix(n, 1.1 / std::sqrt(double(n)), g);
  const VecX b1 = random_matrix(n, 1.0, g).col(0), b2 = random_matrix(n, 1.0, g).col(0);
  for (int q : {0, 1}) {
    IqnIlsOptions o;
    o.initial_omega = 0.5;
    o.reused_steps = q;
    IqnIls acc(o, {0.0, 1e-10});
    VecX x = VecX::Zero(n);
    solve_step(
        acc, x, [&](const VecX& v) { return VecX(a * v + b1); }, 40);
    const int second = solve_step(
        acc, x, [&](const VecX& v) { return VecX(a * v + b2); }, 40);
    if (q == 0)
      EXPECT_EQ(second - 1, n + 1);
    else
      EXPECT_TRUE(fsi::testing::report_at_most("iqn-ils: reuse of the last step's columns, linear map",
                                               "updates in the second step", second - 1, 1));
  }
}

// Restart: the state saved between steps (columns, their steps, the step counter and
// the weights; Aitken's factor) restored into a fresh accelerator continues exactly as
// the original (bit for bit), on a nonlinear problem whose steps reuse columns.
TEST(IqnIls, SavedStateContinuesBitForBit) {
  std::mt19937 g(5);
  const int n = 6;
  const MatX a = random_matrix(n, 0.9 / std::sqrt(double(n)), g);
  const auto map = [&](int step) {
    return [&a, step](const VecX& v) {
      VecX y = a * v + VecX::Constant(v.size(), 0.1 * step);
      for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += 0.2 * std::sin(v[i]);
      return y;
    };
  };
  IqnIlsOptions o;
  o.initial_omega = 0.3;
  o.reused_steps = 2;
  o.block_sizes = {4, 2};
  const auto check = [&](Accelerator& first, Accelerator& second) {
    VecX x = VecX::Zero(n);
    for (int s = 0; s < 3; ++s) solve_step(first, x, map(s), 60);
    second.restore(first.save());
    VecX x1 = x, x2 = x, x3 = x;
    {
      // The state matters: a fresh accelerator takes another path through step 3.
      std::unique_ptr<Accelerator> fresh =
          dynamic_cast<IqnIls*>(&first)
              ? std::unique_ptr<Accelerator>(new IqnIls(o, {0.0, 1e-12}))
              : std::unique_ptr<Accelerator>(new AitkenRelaxation(0.5, {0.0, 1e-12}));
      IqnIls* probe = dynamic_cast<IqnIls*>(&first);
      AcceleratorState before = first.save();
      const int k_fresh = solve_step(*fresh, x3, map(3), 60);
      VecX x4 = x;
      std::unique_ptr<Accelerator> copy =
          probe ? std::unique_ptr<Accelerator>(new IqnIls(o, {0.0, 1e-12}))
                : std::unique_ptr<Accelerator>(new AitkenRelaxation(0.5, {0.0, 1e-12}));
      copy->restore(before);
      const int k_copy = solve_step(*copy, x4, map(3), 60);
      EXPECT_TRUE(k_fresh != k_copy || (x3 - x4).norm() > 0.0);
    }
    for (int s = 3; s < 6; ++s) {
      const int k1 = solve_step(first, x1, map(s), 60), k2 = solve_step(second, x2, map(s), 60);
      EXPECT_EQ(k1, k2) << "step " << s;
      EXPECT_EQ((x1 - x2).norm(), 0.0) << "step " << s;
    }
  };
  IqnIls q1(o, {0.0, 1e-12}), q2(o, {0.0, 1e-12});
  check(q1, q2);
  AitkenRelaxation a1(0.5, {0.0, 1e-12}), a2(0.5, {0.0, 1e-12});
  check(a1, a2);
  // A state of the other method is refused, naming what is missing.
  IqnIls q3(o, {0.0, 1e-12});
  EXPECT_THROW(q3.restore(a1.save()), fsi::InputError);
}

TEST(IqnIls, BlockScalingMakesTheIterationsIndependentOfTheFieldUnits) {
  // x = (displacement, force) with the force block in units 1e6 larger:
  // IQN-ILS with block scaling follows the same iterates (up to the unit change).
  std::mt19937 g(24);
  const int n = 6;
  const MatX a = random_matrix(n, 0.9 / std::sqrt(double(n)), g);
  const VecX b = random_matrix(n, 1.0, g).col(0);
  VecX units = VecX::Ones(n);
  units.tail(3).setConstant(1e6);
  const auto run = [&](const VecX& u, int k_stop) {
    IqnIlsOptions o;
    o.initial_omega = 0.5;
    o.block_sizes = {3, 3};
    IqnIls acc(o, {0.0, 1e-300});
    acc.begin_step();
    VecX x = VecX::Zero(n);  // physical x = x_scaled / u
    for (int k = 0; k < k_stop; ++k) {
      const VecX phys = x.cwiseQuotient(u);
      x = acc.accelerate(x, VecX((a * phys + b).cwiseProduct(u)));
    }
    acc.end_step();
    return VecX(x.cwiseQuotient(u));
  };
  const VecX plain = run(VecX::Ones(n), 4), scaled = run(units, 4);
  // The scaling weights differ by the unit factor exactly, so the iterates agree
  // to round-off of the 4 least-squares solves (κ ≲ 1e2 here).
  EXPECT_LE((plain - scaled).norm(), 1e3 * kEps * plain.norm());
  IqnIlsOptions bad;
  bad.block_sizes = {2, 2};
  IqnIls acc(bad, {1e-6, 0.0});
  acc.begin_step();
  EXPECT_THROW(acc.accelerate(VecX::Zero(n), VecX::Ones(n)), InputError);
}

TEST(IqnIls, OptionsAreValidated) {
  IqnIlsOptions o;
  o.initial_omega = 1.5;
  EXPECT_THROW(IqnIls(o, {1e-6, 0.0}), InputError);
  o = IqnIlsOptions{};
  o.reused_steps = -1;
  EXPECT_THROW(IqnIls(o, {1e-6, 0.0}), InputError);
  o = IqnIlsOptions{};
  o.filter = -0.1;
  EXPECT_THROW(IqnIls(o, {1e-6, 0.0}), InputError);
}

// ---- Partitioned = monolithic: a spring-mass chain in an incompressible fluid ----
//
// Structure: masses M_s = m I, fixed-fixed spring chain K_s = k·tridiag(−1, 2, −1).
// "Fluid": the added mass of an incompressible fluid, M_a = μ·tridiag(−1, 2, −1)⁻¹
// (dense SPD: every mass feels every other's acceleration), and a weak
// compressibility spring K_f = κ I. Both advance by the average-acceleration
// Newmark rule (trapezoidal, second order, energy conserving for linear
// systems), each with its own state; the interface unknown is the displacement
// u^{n+1}. Monolithic: (M_s + M_a) ü + (K_s + K_f) u = 0, whose exact solution
// is the modal sum u(t) = Σ φ_i cos(ω_i t) φ_iᵀ M u_0.
struct NewmarkState {
  VecX u, v, a;
  VecX acceleration_of(const VecX& u_new, double dt) const {
    return 4.0 / (dt * dt) * (u_new - u - dt * v) - a;
  }
  void commit(const VecX& u_new, double dt) {
    const VecX a_new = acceleration_of(u_new, dt);
    v += 0.5 * dt * (a + a_new);
    a = a_new;
    u = u_new;
  }
};

struct AddedMassChain {
  int n = 6;
  double m = 1.0, k = 400.0, mu = 10.0, kappa = 5.0;
  MatX ms, ks, ma, kf;
  VecX u0;
  AddedMassChain() {
    MatX lap = MatX::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      lap(i, i) = 2.0;
      if (i > 0) lap(i, i - 1) = lap(i - 1, i) = -1.0;
    }
    ms = m * MatX::Identity(n, n);
    ks = k * lap;
    ma = mu * lap.inverse();
    kf = kappa * MatX::Identity(n, n);
    u0 = VecX::LinSpaced(n, 1.0, 0.2);
    u0(2) = -0.5;
  }
  MatX mass() const { return ms + ma; }
  MatX stiffness() const { return ks + kf; }
  VecX exact(double t) const {
    const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(stiffness(), mass());
    const MatX& phi = es.eigenvectors();  // φᵀ M φ = I
    const VecX modal = phi.transpose() * mass() * u0;
    return phi * (es.eigenvalues().cwiseSqrt().array() * t).cos().matrix().cwiseProduct(modal);
  }
  NewmarkState initial() const { return {u0, VecX::Zero(n), VecX(mass().ldlt().solve(-stiffness() * u0))}; }
};

struct CoupledRun {
  VecX u;
  double mean_iterations = 0.0, energy_drift = 0.0, work_mismatch = 0.0;
  int max_iterations = 0;
};

VecX monolithic(const AddedMassChain& c, double dt, int steps) {
  NewmarkState s = c.initial();
  const MatX lhs = 4.0 / (dt * dt) * c.mass() + c.stiffness();
  const Eigen::LDLT<MatX> f(lhs);
  for (int i = 0; i < steps; ++i)
    s.commit(f.solve(c.mass() * (4.0 / (dt * dt) * (s.u + dt * s.v) + s.a)), dt);
  return s.u;
}

// The partitioned run: fluid F(x) = −M_a ü(x) − K_f x on the fluid's state,
// structure S(f) solves the structure's Newmark step under f; x̃ = S(F(x)).
CoupledRun partitioned(const AddedMassChain& c, double dt, int steps, Accelerator& acc, int max_sub) {
  NewmarkState fluid = c.initial(), solid = c.initial();
  const Eigen::LDLT<MatX> solid_lhs(4.0 / (dt * dt) * c.ms + c.ks);
  const auto energy = [](const NewmarkState& s, const MatX& m, const MatX& k) {
    return 0.5 * s.v.dot(m * s.v) + 0.5 * s.u.dot(k * s.u);
  };
  const double e0 = energy(solid, c.ms, c.ks) + energy(fluid, c.ma, c.kf);
  const double es0 = energy(solid, c.ms, c.ks);
  VecX f_old = -c.ma * fluid.a - c.kf * fluid.u;  // fluid force on the structure at t = 0
  double work = 0.0;
  CoupledRun out;
  for (int n = 0; n < steps; ++n) {
    VecX x = solid.u + dt * solid.v;  // predictor
    VecX f;                           // the fluid force of the last (converged) evaluation
    solve_step(
        acc, x,
        [&](const VecX& xin) {
          f = -c.ma * fluid.acceleration_of(xin, dt) - c.kf * xin;
          return VecX(solid_lhs.solve(f + c.ms * (4.0 / (dt * dt) * (solid.u + dt * solid.v) + solid.a)));
        },
        max_sub);
    if (!acc.converged()) throw NumericalError("coupled step did not converge");
    out.mean_iterations += acc.iterations();
    out.max_iterations = std::max(out.max_iterations, acc.iterations());
    // Interface work of the step (trapezoidal, the Newmark energy identity).
    work += 0.5 * (f_old + f).dot(x - solid.u);
    f_old = f;
    solid.commit(x, dt);
    fluid.commit(x, dt);
  }
  out.u = solid.u;
  out.mean_iterations /= steps;
  out.energy_drift = std::abs(energy(solid, c.ms, c.ks) + energy(fluid, c.ma, c.kf) - e0) / e0;
  out.work_mismatch = std::abs(energy(solid, c.ms, c.ks) - es0 - work) / e0;
  return out;
}

TEST(AddedMassChain, MonolithicConvergesAtOrderTwoToTheModalSolution) {
  const AddedMassChain c;
  const double t_end = 0.5;
  std::vector<double> errors;
  for (int steps : {200, 400, 800})
    errors.push_back((monolithic(c, t_end / steps, steps) - c.exact(t_end)).norm());
  const double rate = std::log2(errors[1] / errors[2]);
  fsi::log::info("monolithic chain: errors {:.3e} {:.3e} {:.3e}", errors[0], errors[1], errors[2]);
  // Average-acceleration Newmark is second order (phase error ω³Δt²t/12).
  EXPECT_TRUE(fsi::testing::report_at_least("added-mass chain: monolithic Newmark vs exact modal solution",
                                            "observed order", rate, 1.9));
}

TEST(AddedMassChain, PartitionedEqualsMonolithicAndConstantRelaxationDiverges) {
  const AddedMassChain c;
  const int steps = 400;
  const double dt = 0.5 / steps;
  // The fixed-point map x ↦ x̃ is affine with Jacobian
  // J = −(4/Δt² M_s + K_s)⁻¹ (4/Δt² M_a + K_f); constant relaxation iterates with
  // (1 − ω) I + ω J, whose spectral radius predicts divergence for ω = 0.5.
  const MatX jac = -(4.0 / (dt * dt) * c.ms + c.ks).partialPivLu().solve(4.0 / (dt * dt) * c.ma + c.kf);
  const double omega = 0.5;
  const MatX g = (1.0 - omega) * MatX::Identity(c.n, c.n) + omega * jac;
  const double rho = g.eigenvalues().cwiseAbs().maxCoeff();
  ASSERT_GT(rho, 1.0);  // added-mass ratio ≈ μ/m·λ_max(L⁻¹) ≈ 50: strongly unstable
  {
    ConstantRelaxation acc(omega, {0.0, 1e-10});
    NewmarkState fluid = c.initial(), solid = c.initial();
    const Eigen::LDLT<MatX> lhs(4.0 / (dt * dt) * c.ms + c.ks);
    VecX x = solid.u + dt * solid.v;
    acc.begin_step();
    std::vector<double> r;
    for (int k = 0; k < 30; ++k) {
      const VecX f = -c.ma * fluid.acceleration_of(x, dt) - c.kf * x;
      const VecX xt = lhs.solve(f + c.ms * (4.0 / (dt * dt) * (solid.u + dt * solid.v) + solid.a));
      x = acc.accelerate(x, xt);
      r.push_back(acc.residual_norm());
    }
    acc.end_step();
    const double growth = std::pow(r[29] / r[19], 0.1);
    // Power iteration: the residual ratio tends to ρ((1 − ω) I + ω J); J has
    // well separated real eigenvalues, so after 20 iterations the ratio is
    // within (λ₂/λ₁)^20 ≪ 1 % of ρ.
    EXPECT_TRUE(
        fsi::testing::report_at_most("added-mass chain: constant relaxation (omega 0.5) diverges at rate rho",
                                     "|growth/rho - 1|", std::abs(growth / rho - 1.0), 0.01));
    EXPECT_GT(growth, 1.0);
  }
  const VecX reference = monolithic(c, dt, steps);
  const double rtol = 1e-12;
  IqnIlsOptions o;
  o.initial_omega = 0.01;  // a stable first relaxation needs ω < 2/(1 + ρ(−J)) ≈ 0.04
  o.reused_steps = 0;
  IqnIls iqn(o, {0.0, rtol});
  const CoupledRun run = partitioned(c, dt, steps, iqn, 50);
  o.reused_steps = 4;
  IqnIls iqn_reuse(o, {0.0, rtol});
  const CoupledRun run_reuse = partitioned(c, dt, steps, iqn_reuse, 50);
  AitkenRelaxation aitken(0.01, {0.0, rtol});
  const CoupledRun run_aitken = partitioned(c, dt, steps, aitken, 500);
  fsi::log::info(
      "added-mass chain sub-iterations per step: IQN-ILS {:.2f} (max {}), with reuse of 4 steps {:.2f} "
      "(max {}), Aitken {:.2f} (max {})",
      run.mean_iterations, run.max_iterations, run_reuse.mean_iterations, run_reuse.max_iterations,
      run_aitken.mean_iterations, run_aitken.max_iterations);
  // Each step leaves an error ≲ rtol |u| in u^{n+1} (|J (J − I)⁻¹| ≈ 1: J's
  // eigenvalues are large and negative), which the Newmark relations turn into
  // a velocity error 2/Δt times larger; the non-dissipative scheme carries it
  // on as a displacement error δv/ω, so per step ≲ rtol |u| (1 + 2/(ω_min Δt)),
  // accumulated over the steps. The energy, quadratic in v, moves by twice the
  // relative velocity error per step.
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> modes(c.stiffness(), c.mass());
  const double omega_min = std::sqrt(modes.eigenvalues()(0));
  const double amplification = 1.0 + 2.0 / (omega_min * dt);
  const double bound = steps * rtol * c.u0.norm() * amplification;
  const double energy_bound = 2.0 * steps * rtol * amplification;
  fsi::log::info("added-mass chain: omega_min {:.3g} rad/s, velocity amplification {:.3g}", omega_min,
                 amplification);
  for (const auto& [name, r] : {std::pair{"IQN-ILS", &run}, std::pair{"IQN-ILS with reuse", &run_reuse},
                                std::pair{"Aitken", &run_aitken}}) {
    EXPECT_TRUE(
        fsi::testing::report_at_most(std::string("added-mass chain: partitioned (") + name + ") = monolithic",
                                     "|u_part - u_mono| at t = 0.5", (r->u - reference).norm(), bound));
    // Energy: the discrete identity E^{n+1} − E^n = ½(f^n + f^{n+1})·Δu holds per
    // solver exactly, so structure + fluid energy is conserved and the
    // structure's energy change equals the interface work, up to the coupling
    // residual (bound above).
    EXPECT_TRUE(fsi::testing::report_at_most(std::string("added-mass chain (") + name +
                                                 "): energy the fluid gives = energy the structure receives",
                                             "|dE_s + dE_f|/E0", r->energy_drift, energy_bound));
    EXPECT_TRUE(fsi::testing::report_at_most(
        std::string("added-mass chain (") + name + "): structure energy change = interface work received",
        "|dE_s - W|/E0", r->work_mismatch, energy_bound));
  }
  // IQN-ILS on a linear N-unknown step: ≤ N + 1 updates, one more evaluation
  // to confirm convergence.
  EXPECT_LE(run.max_iterations, c.n + 2);
  EXPECT_LT(run_reuse.mean_iterations, run.mean_iterations);
  EXPECT_LT(run.mean_iterations, run_aitken.mean_iterations);
}

}  // namespace
