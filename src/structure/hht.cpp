#include "structure/hht.hpp"

#include <fmt/format.h>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::structure {
namespace {

SparseMatrix identity(int n) {
  SparseMatrix eye(n, n);
  eye.setIdentity();
  return eye;
}

bool present(const SparseMatrix& m) {
  return m.rows() > 0 && m.cols() > 0;
}

void check_size(const VecX& x, int n, const char* what) {
  if (x.size() != n)
    throw InputError(fmt::format("HHT: {} has size {}, the problem has {} unknowns", what, x.size(), n));
}

void check_matrix(const SparseMatrix& m, int n, const char* what) {
  if (m.rows() != n || m.cols() != n)
    throw NumericalError(fmt::format("HHT: the problem returned {} of size {}x{}, expected {}x{}", what,
                                     m.rows(), m.cols(), n, n));
}

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.isCompressed() && b.isCompressed() &&
         a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

// Whether (A D) has the pattern P of A for every A with pattern P: each column c
// that D maps into column j (D(c, j) stored) has the row set of column j in P. True
// for a shell, whose D couples the rotation DOFs of one node (same rows).
bool product_keeps_pattern(const SparseMatrix& p, const SparseMatrix& d) {
  if (d.rows() != p.cols() || d.cols() != p.cols() || !d.isCompressed()) return false;
  const int* outer = p.outerIndexPtr();
  const int* inner = p.innerIndexPtr();
  for (int j = 0; j < d.cols(); ++j)
    for (int k = d.outerIndexPtr()[j]; k < d.outerIndexPtr()[j + 1]; ++k) {
      const int c = d.innerIndexPtr()[k];
      if (c == j) continue;
      if (outer[c + 1] - outer[c] != outer[j + 1] - outer[j] ||
          !std::equal(inner + outer[c], inner + outer[c + 1], inner + outer[j]))
        return false;
    }
  return true;
}

}  // namespace

VecX DynamicProblem::retract(const VecX& q, const VecX& delta) const {
  return q + delta;
}

VecX DynamicProblem::difference(const VecX& q_new, const VecX& q_old, SparseMatrix* jacobian) const {
  if (jacobian) *jacobian = identity(static_cast<int>(q_new.size()));
  return q_new - q_old;
}

VecX DynamicProblem::solve(const SparseMatrix& a, const VecX& b) {
  Eigen::SparseLU<SparseMatrix> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success)
    throw NumericalError(fmt::format("HHT: the dynamic tangent ({}x{}) is singular: {}", a.rows(), a.cols(),
                                     lu.lastErrorMessage()));
  VecX x = lu.solve(b);
  if (lu.info() != Eigen::Success || !x.allFinite())
    throw NumericalError("HHT: the linear solve of the dynamic tangent failed (non-finite solution)");
  return x;
}

namespace {
void check_rayleigh(double mass, double stiffness) {
  if (!(mass >= 0.0 && std::isfinite(mass)) || !(stiffness >= 0.0 && std::isfinite(stiffness)))
    throw InputError(fmt::format(
        "HHT: Rayleigh coefficients must be finite and >= 0 (got mass {}, stiffness {})", mass, stiffness));
}
}  // namespace

void HhtIntegrator::set_rayleigh_damping(double mass, double stiffness) {
  check_rayleigh(mass, stiffness);
  options_.rayleigh_mass = mass;
  options_.rayleigh_stiffness = stiffness;
}

HhtIntegrator::HhtIntegrator(DynamicProblem& problem, const HhtOptions& options)
    : problem_(problem), options_(options) {
  const double al = options.alpha;
  if (!(al >= -1.0 / 3.0 && al <= 0.0))
    throw InputError(fmt::format("HHT: alpha = {} is not allowed; alpha must lie in [-1/3, 0]", al));
  check_rayleigh(options.rayleigh_mass, options.rayleigh_stiffness);
  if (!(options.relative_tolerance > 0.0) || !(options.absolute_tolerance > 0.0) ||
      !(options.increment_tolerance > 0.0))
    throw InputError(fmt::format("HHT: tolerances must be > 0 (got relative {}, absolute {}, increment {})",
                                 options.relative_tolerance, options.absolute_tolerance,
                                 options.increment_tolerance));
  if (options.max_iterations < 1)
    throw InputError(fmt::format("HHT: max_iterations = {} must be >= 1", options.max_iterations));
  if (options.max_step_cuts < 0 || options.max_step_cuts > 30)
    throw InputError(fmt::format("HHT: max_step_cuts = {} must lie in [0, 30]", options.max_step_cuts));
  // seed eq. 22-23; Hilber, Hughes & Taylor (1977) eq. 12: γ = (1 − 2α)/2, β = (1 − α)²/4.
  gamma_ = 0.5 * (1.0 - 2.0 * al);
  beta_ = 0.25 * (1.0 - al) * (1.0 - al);
}

void HhtIntegrator::initialize(double t0, const VecX& q0, const VecX& v0, const std::optional<VecX>& a0) {
  const int n = problem_.num_unknowns();
  if (!std::isfinite(t0)) throw InputError("HHT: the initial time must be finite");
  check_size(v0, n, "the initial velocity");
  if (!q0.allFinite() || !v0.allFinite()) throw InputError("HHT: the initial state contains NaN or Inf");
  DynamicState s;
  s.time = t0;
  s.q = q0;
  s.v = v0;
  if (a0) check_size(*a0, n, "the initial acceleration");
  problem_.evaluate(q0, v0, a0 ? *a0 : VecX::Zero(n), t0, true, eval_);
  check_matrix(eval_.mass, n, "the mass matrix");
  check_size(eval_.static_residual, n, "the static residual");
  s.static_residual = eval_.static_residual;
  s.damping_force = VecX::Zero(n);
  if (options_.rayleigh_mass > 0.0 || options_.rayleigh_stiffness > 0.0) {
    check_matrix(eval_.mass, n, "the mass matrix");
    check_matrix(eval_.stiffness, n, "the stiffness matrix");
    s.damping_force =
        (options_.rayleigh_mass * eval_.mass + options_.rayleigh_stiffness * eval_.stiffness) * v0;
  }
  if (a0) {
    check_size(*a0, n, "the initial acceleration");
    s.a = *a0;
  } else {
    // f_Km is affine in a: f_Km(a) = f_Km(0) + M a, so M a0 = −(f_Km(0) + r + C_R v0).
    check_matrix(eval_.mass, n, "the mass matrix");
    VecX rhs = eval_.inertia_force + eval_.static_residual + s.damping_force;
    if (!rhs.allFinite()) throw NumericalError("HHT: the initial residual or inertia force is not finite");
    s.a = -problem_.solve(eval_.mass, rhs);
  }
  s.inertia_remainder = a0 ? VecX(eval_.inertia_force - eval_.mass * s.a) : VecX(eval_.inertia_force);
  if (!s.a.allFinite() || !s.static_residual.allFinite() || !s.inertia_remainder.allFinite())
    throw NumericalError("HHT: the initial acceleration or residual is not finite");
  committed_ = std::move(s);
  initialized_ = true;
  has_trial_ = false;
}

bool HhtIntegrator::advance(const DynamicState& from, double h, const VecX* q_guess, DynamicState& to,
                            int& iterations, double& residual) {
  const int n = problem_.num_unknowns();
  const double al = options_.alpha, be = beta_, ga = gamma_;
  const double t1 = from.time + h;
  const bool rayleigh = options_.rayleigh_mass > 0.0 || options_.rayleigh_stiffness > 0.0;

  // Predictor.
  to.time = t1;
  if (q_guess) {
    to.q = *q_guess;
  } else {
    const VecX d = h * from.v + 0.5 * h * h * from.a;  // gives a_{n+1} = a_n, v_{n+1} = v_n + h a_n
    to.q = problem_.retract(from.q, d);
  }
  SparseMatrix dmap;
  const bool split = options_.weight_inertia_remainder;
  VecX rn_weighted = al * (from.static_residual + from.damping_force);
  if (split) rn_weighted += al * from.inertia_remainder;
  SparseMatrix c_r;
  VecX f_d;

  const double motion_scale =
      std::max({h * from.v.lpNorm<Eigen::Infinity>(), h * h * from.a.lpNorm<Eigen::Infinity>(), 1e-300});
  bool small_increment = false;
  problem_.start_newton_solve();
  for (iterations = 0;; ++iterations) {
    // Newmark updates from the step increment d (Newmark 1959; seed §3.3):
    // a = (d − h v_n − h²(½ − β) a_n)/(βh²), v = v_n + h[(1 − γ) a_n + γ a].
    const VecX d = problem_.difference(to.q, from.q, &dmap);
    to.a = (d - h * from.v - h * h * (0.5 - be) * from.a) / (be * h * h);
    to.v = from.v + h * ((1.0 - ga) * from.a + ga * to.a);
    try {
      problem_.evaluate(to.q, to.v, to.a, t1, true, eval_);
    } catch (const NumericalError& e) {  // e.g. an element inverted by a too large step
      log::debug("HHT: evaluation failed at t = {} (iteration {}): {}", t1, iterations, e.what());
      return false;
    }
    check_size(eval_.static_residual, n, "the static residual");
    check_size(eval_.inertia_force, n, "the inertia force");
    // seed eq. 23 (HHT 1977 eq. 10), with r = f_int − f_ext:
    // R = f_Km,n+1 + (1 + α) r_{n+1} − α r_n + (1 + α) C_R v_{n+1} − α C_R v_n.
    if (rayleigh) {
      check_matrix(eval_.mass, n, "the mass matrix");
      check_matrix(eval_.stiffness, n, "the stiffness matrix");
      c_r = options_.rayleigh_mass * eval_.mass + options_.rayleigh_stiffness * eval_.stiffness;
      f_d = c_r * to.v;
    } else {
      f_d = VecX::Zero(n);
    }
    check_matrix(eval_.mass, n, "the mass matrix");
    VecX ma = eval_.mass * to.a;
    VecX g = eval_.inertia_force - ma;
    // seed eq. 23 (split = false) or its second-order form (split = true, header).
    VecX res = split ? VecX(ma + (1.0 + al) * (g + eval_.static_residual + f_d) - rn_weighted)
                     : VecX(eval_.inertia_force + (1.0 + al) * (eval_.static_residual + f_d) - rn_weighted);
    residual = res.norm();
    if (!std::isfinite(residual)) {
      log::debug("HHT: non-finite residual at t = {} (iteration {})", t1, iterations);
      return false;
    }
    const double scale =
        std::max({eval_.inertia_force.norm(), eval_.static_residual.norm(), from.static_residual.norm()});
    if (residual <= std::max(options_.absolute_tolerance, options_.relative_tolerance * scale) ||
        small_increment)
      break;
    if (iterations >= options_.max_iterations) {
      log::debug("HHT: Newton did not converge at t = {} in {} iterations (|R| = {:.3e}, scale {:.3e})", t1,
                 iterations, residual, scale);
      return false;
    }
    // Dynamic tangent, seed eq. 22: [M/(βh²) + γ/(βh)(C_k + (1 + α) C_R)] D + (1 + α) K (+ ∂f_Km/∂Δ).
    // Deviation: seed eq. 22 writes K without the (1 + α) factor; (1 + α) K is the
    // exact derivative of the residual of eq. 23 (quadratic Newton convergence).
    check_matrix(eval_.mass, n, "the mass matrix");
    check_matrix(eval_.stiffness, n, "the stiffness matrix");
    const double c_m = 1.0 / (be * h * h), c_g = (split ? 1.0 + al : 1.0) * ga / (be * h),
                 c_r_w = ga * (1.0 + al) / (be * h), c_k = 1.0 + al;
    const bool gyro = present(eval_.gyroscopic);
    if (gyro) check_matrix(eval_.gyroscopic, n, "the gyroscopic matrix");
    // Fixed pattern (a shell: K, M, C_k assembled into one pattern, D node-block
    // diagonal): T is filled value by value into a kept matrix of that pattern: no
    // sparse sums, products or allocations per iteration, and the solver sees the
    // same pattern every time (its symbolic analysis is reused).
    const bool fixed = !present(eval_.inertia_stiffness) && !rayleigh &&
                       same_pattern(eval_.mass, eval_.stiffness) &&
                       (!gyro || same_pattern(eval_.gyroscopic, eval_.stiffness)) &&
                       product_keeps_pattern(eval_.stiffness, dmap);
    if (fixed) {
      if (!same_pattern(tangent_, eval_.stiffness)) tangent_ = eval_.stiffness;
      const int* outer = eval_.stiffness.outerIndexPtr();
      const double* mv = eval_.mass.valuePtr();
      const double* gv = gyro ? eval_.gyroscopic.valuePtr() : nullptr;
      const double* kv = eval_.stiffness.valuePtr();
      double* tv = tangent_.valuePtr();
      // T(:, j) = Σ_c [c_m M + c_g C_k](:, c) D(c, j) + (1 + α) K(:, j): the columns c
      // share the row set of column j (product_keeps_pattern), so entry by entry.
      for (int j = 0; j < n; ++j) {
        const int b = outer[j], len = outer[j + 1] - b;
        for (int r = 0; r < len; ++r) tv[b + r] = 0.0;
        for (int k = dmap.outerIndexPtr()[j]; k < dmap.outerIndexPtr()[j + 1]; ++k) {
          const int c = dmap.innerIndexPtr()[k];
          const double dcj = dmap.valuePtr()[k];
          const int bc = outer[c];
          if (gyro)
            for (int r = 0; r < len; ++r) tv[b + r] += (c_m * mv[bc + r] + c_g * gv[bc + r]) * dcj;
          else
            for (int r = 0; r < len; ++r) tv[b + r] += c_m * mv[bc + r] * dcj;
        }
        for (int r = 0; r < len; ++r) tv[b + r] += c_k * kv[b + r];
      }
    } else {
      SparseMatrix inertial = c_m * eval_.mass;
      if (gyro) inertial += c_g * eval_.gyroscopic;
      if (rayleigh) inertial += c_r_w * c_r;
      tangent_ = SparseMatrix(inertial * dmap) + c_k * eval_.stiffness;
      if (present(eval_.inertia_stiffness)) {
        // Unweighted even when split: ∂(M a)/∂Δ and ∂g/∂Δ are not available
        // separately; the O(α) mismatch only slows Newton slightly.
        check_matrix(eval_.inertia_stiffness, n, "the inertia stiffness");
        tangent_ += eval_.inertia_stiffness;
      }
    }
    VecX delta;
    try {
      delta = problem_.solve(tangent_, -res);
    } catch (const NumericalError& e) {
      log::debug("HHT: {} (t = {})", e.what(), t1);
      return false;
    }
    if (!delta.allFinite()) return false;
    small_increment = delta.lpNorm<Eigen::Infinity>() <=
                      options_.increment_tolerance * std::max(d.lpNorm<Eigen::Infinity>(), motion_scale);
    to.q = problem_.retract(to.q, delta);
  }
  to.static_residual = eval_.static_residual;
  to.damping_force = f_d;
  to.inertia_remainder = eval_.inertia_force - eval_.mass * to.a;
  return true;
}

StepReport HhtIntegrator::solve_step(double h, Predictor predictor) {
  if (!initialized_) throw InputError("HHT: solve_step called before initialize");
  if (!(h > 0.0) || !std::isfinite(h))
    throw InputError(fmt::format("HHT: time step dt = {} is not allowed; dt must be > 0", h));
  const VecX* guess = nullptr;
  VecX guess_q;
  if (predictor == Predictor::previous_trial && has_trial_ && trial_h_ == h) {
    guess_q = trial_.q;
    guess = &guess_q;
  }
  StepReport report;
  for (int cut = 0; cut <= options_.max_step_cuts; ++cut) {
    const int substeps = 1 << cut;
    const double hs = h / substeps;
    DynamicState from = committed_, to;
    bool ok = true;
    int iterations = 0;
    double residual = 0.0;
    for (int k = 0; k < substeps && ok; ++k) {
      // The last substep ends exactly at committed.time + h.
      const double hk = (k == substeps - 1) ? (committed_.time + h) - from.time : hs;
      ok = advance(from, hk, (cut == 0) ? guess : nullptr, to, iterations, residual);
      if (ok) from = to;
    }
    if (ok) {
      if (cut > 0)
        log::info("HHT: step at t = {} needed {} cut(s) ({} substeps)", committed_.time, cut, substeps);
      trial_ = std::move(from);
      trial_.time = committed_.time + h;
      has_trial_ = true;
      trial_h_ = h;
      report.substeps = substeps;
      report.cuts = cut;
      report.iterations = iterations;
      report.residual_norm = residual;
      return report;
    }
    log::debug("HHT: Newton failed with {} substep(s) at t = {}; cutting the step", substeps,
               committed_.time);
  }
  throw NumericalError(
      fmt::format("HHT: Newton failed to converge from t = {} with dt = {} even after {} step cuts (dt/{}); "
                  "reduce the time "
                  "step or check the loads",
                  committed_.time, h, options_.max_step_cuts, 1 << options_.max_step_cuts));
}

void HhtIntegrator::commit() {
  if (!has_trial_) throw std::logic_error("HHT: commit() without a trial step");
  committed_ = trial_;
  has_trial_ = false;
}

void HhtIntegrator::undo() {
  has_trial_ = false;
}

}  // namespace fsi::structure
