#include "structure/sparse_solver.hpp"

#include <fmt/format.h>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/IterativeSolvers>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::structure {

namespace {

/// Eigen's UmfPackLU keeps UMFPACK's Info array protected; this exposes the
/// reciprocal condition estimate computed by the numeric factorisation.
class UmfPackWithInfo : public Eigen::UmfPackLU<SparseSolver::Matrix> {
 public:
  double rcond() const { return m_umfpackInfo(UMFPACK_RCOND); }
};

/// The same for CHOLMOD: cholmod_rcond, (min L_ii / max L_ii)² for LLᵀ, the measure
/// UMFPACK's rcond gives for the same SPD matrix (u_ii = L_ii²).
class CholmodWithRcond : public Eigen::CholmodSupernodalLLT<SparseSolver::Matrix, Eigen::Lower> {
 public:
  double rcond() { return m_cholmodFactor ? cholmod_rcond(m_cholmodFactor, &cholmod()) : 0.0; }
};

/// The kept UMFPACK factors as a preconditioner for Eigen's GMRES (which calls
/// compute() on the matrix it solves; the factors are of an earlier one, so nothing
/// is done there).
class KeptFactors {
 public:
  KeptFactors() = default;
  explicit KeptFactors(const UmfPackWithInfo* lu) : lu_(lu) {}
  template <typename M>
  KeptFactors& analyzePattern(const M&) {
    return *this;
  }
  template <typename M>
  KeptFactors& factorize(const M&) {
    return *this;
  }
  template <typename M>
  KeptFactors& compute(const M&) {
    return *this;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return lu_->solve(b); }
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  const UmfPackWithInfo* lu_ = nullptr;
};

std::string hint(const std::string& context) {
  return fmt::format(
      "{}: the matrix is singular; the model is probably not constrained enough (a rigid-body "
      "motion or a mechanism is free: check the boundary conditions and that every node belongs to an "
      "element), or the structure has reached a bifurcation/limit point (try the arc-length solver or "
      "smaller load steps)",
      context);
}

}  // namespace

void validate(const FactorReuse& reuse, const std::string& where) {
  if (reuse.max_iterations < 1 || reuse.max_iterations > 1000)
    throw InputError(
        fmt::format("{}: max_iterations = {} must lie in [1, 1000]", where, reuse.max_iterations));
  if (!(reuse.tolerance > 0.0 && reuse.tolerance < 1.0))
    throw InputError(fmt::format("{}: tolerance = {} must lie in (0, 1)", where, reuse.tolerance));
}

struct SparseSolver::Impl {
  UmfPackWithInfo lu;
  CholmodWithRcond chol;
  // pattern signature of the last analysis
  Eigen::Index rows = -1;
  Eigen::Index nnz = -1;
  std::vector<int> outer, inner;
};

SparseSolver::SparseSolver(Kind kind, std::string context)
    : impl_(std::make_unique<Impl>()), kind_(kind), context_(std::move(context)) {}
SparseSolver::~SparseSolver() = default;
SparseSolver::SparseSolver(SparseSolver&&) noexcept = default;
SparseSolver& SparseSolver::operator=(SparseSolver&&) noexcept = default;

void SparseSolver::factorize(const Matrix& a) {
  if (a.rows() != a.cols())
    throw NumericalError(fmt::format("{}: matrix is {}x{}, not square", context_, a.rows(), a.cols()));
  if (!a.isCompressed()) throw NumericalError(context_ + ": matrix must be compressed");
  const double* v = a.valuePtr();
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k)
    if (!std::isfinite(v[k]))
      throw NumericalError(
          fmt::format("{}: non-finite matrix entry (NaN or Inf) before factorisation", context_));
  factorized_ = false;
  if (a.rows() == 0) {
    factorized_ = true;
    return;
  }

  Impl& m = *impl_;
  const bool same = m.rows == a.rows() && m.nnz == a.nonZeros() &&
                    std::equal(m.outer.begin(), m.outer.end(), a.outerIndexPtr()) &&
                    std::equal(m.inner.begin(), m.inner.end(), a.innerIndexPtr());
  if (!same) {
    if (kind_ == Kind::lu)
      m.lu.analyzePattern(a);
    else
      m.chol.analyzePattern(a);
    m.rows = a.rows();
    m.nnz = a.nonZeros();
    m.outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
    m.inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
    ++analyses_;
  }

  ++factorizations_;
  if (kind_ == Kind::lu) {
    m.lu.factorize(a);
    rcond_ = m.lu.rcond();
    if (m.lu.info() != Eigen::Success || !(rcond_ >= min_rcond_))
      throw NumericalError(fmt::format("{} (UMFPACK status {}, rcond = {:.3g}, limit {:.1g})", hint(context_),
                                       m.lu.umfpackFactorizeReturncode(), rcond_, min_rcond_));
    log::debug("{}: UMFPACK factorisation n = {}, nnz = {}, rcond = {:.3g}", context_, a.rows(), a.nonZeros(),
               rcond_);
  } else {
    m.chol.factorize(a);
    if (m.chol.info() != Eigen::Success)
      throw NumericalError(fmt::format("{} (CHOLMOD: not positive definite)", hint(context_)));
    // A singular positive semidefinite matrix (free rigid-body modes) may factorise
    // with round-off-sized positive pivots; reject it like UMFPACK does.
    rcond_ = m.chol.rcond();
    if (!(rcond_ >= min_rcond_))
      throw NumericalError(
          fmt::format("{} (CHOLMOD: rcond = {:.3g}, limit {:.1g})", hint(context_), rcond_, min_rcond_));
  }
  factorized_ = true;
}

Eigen::VectorXd SparseSolver::solve(const Eigen::VectorXd& b) const {
  if (!factorized_) throw NumericalError(context_ + ": solve() without a successful factorize()");
  if (b.size() != impl_->rows && !(b.size() == 0))
    throw NumericalError(
        fmt::format("{}: right-hand side has {} entries, matrix {}", context_, b.size(), impl_->rows));
  if (b.size() == 0) return b;
  Eigen::VectorXd x =
      kind_ == Kind::lu ? Eigen::VectorXd(impl_->lu.solve(b)) : Eigen::VectorXd(impl_->chol.solve(b));
  if (!x.allFinite())
    throw NumericalError(fmt::format(
        "{}: solution is not finite (NaN or Inf); {}", context_,
        b.allFinite() ? "the matrix is numerically singular" : "the right-hand side is not finite"));
  return x;
}

Eigen::VectorXd SparseSolver::solve_reusing(const Matrix& a, const Eigen::VectorXd& b,
                                            const FactorReuse& reuse) {
  if (kind_ != Kind::lu) throw NumericalError(context_ + ": solve_reusing needs the LU (UMFPACK) solver");
  validate(reuse, context_ + ": factor reuse");
  Impl& m = *impl_;
  // No iterative refinement: it would read the matrix of the factorisation, which the
  // caller may have refilled since (GMRES does the refinement against the right one).
  m.lu.umfpackControl()(UMFPACK_IRSTEP) = 0;
  const bool same = factorized_ && m.rows == a.rows() && m.nnz == a.nonZeros() && a.isCompressed() &&
                    std::equal(m.outer.begin(), m.outer.end(), a.outerIndexPtr()) &&
                    std::equal(m.inner.begin(), m.inner.end(), a.innerIndexPtr());
  if (same && b.size() == a.rows() && b.size() > 0) {
    Eigen::GMRES<Matrix, KeptFactors> gmres;
    gmres.preconditioner() = KeptFactors(&m.lu);
    gmres.set_restart(reuse.max_iterations);
    gmres.setMaxIterations(reuse.max_iterations);
    gmres.setTolerance(reuse.tolerance);
    gmres.compute(a);
    Eigen::VectorXd x = gmres.solve(b);
    krylov_iterations_ += gmres.iterations();
    if (gmres.info() == Eigen::Success && x.allFinite()) return x;
    log::debug("{}: GMRES with the kept factors reached {:.2e} in {} products; factorising", context_,
               gmres.error(), gmres.iterations());
  }
  factorize(a);
  return solve(b);
}

}  // namespace fsi::structure
