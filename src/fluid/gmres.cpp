#include "fluid/gmres.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace fsi::fluid {
namespace {

// The passes over the basis work on fixed chunks of rows, whatever the thread count, and a
// reduction adds the chunks' partial sums in chunk order: the arithmetic, and so every
// iterate, is the same bit for bit on 1 or N threads. 8192 rows: 64 kB per basis vector
// chunk; the coarse wing's 246,400 unknowns make 31 chunks.
constexpr Eigen::Index kChunk = 8192;
// Below this many rows a pass (a few hundred kB) costs less than opening a parallel region.
constexpr Eigen::Index kParallelRows = 32768;
// Daniel et al. (1976): a second pass when the projection removed more than 1 − 1/√2 of w.
constexpr double kSecondPass = 0.70710678118654752;

struct Rows {
  Eigen::Index begin, size;
};

Eigen::Index chunks_of(Eigen::Index n) {
  return (n + kChunk - 1) / kChunk;
}

// f(rows, chunk) on every chunk, chunks shared out statically over the threads; nothing in
// f may throw (Eigen block arithmetic only).
template <typename F>
void for_chunks(Eigen::Index n, F&& f) {
  const Eigen::Index nc = chunks_of(n);
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (Eigen::Index c = 0; c < nc; ++c) {
    const Eigen::Index b = c * kChunk;
    f(Rows{b, std::min(kChunk, n - b)}, c);
  }
}

}  // namespace

void validate(const KrylovOptions& o) {
  auto bad = [](const std::string& what) { throw InputError("krylov: " + what); };
  if (o.restart < 1) bad(fmt::format("restart = {}: must be >= 1", o.restart));
  if (o.max_iterations < 1) bad(fmt::format("max_iterations = {}: must be >= 1", o.max_iterations));
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0))
    bad(fmt::format("tolerance = {}: must be in (0, 1)", o.tolerance));
}

double parallel_norm(const KrylovVector& w) {
  Eigen::VectorXd partial(chunks_of(w.size()));
  for_chunks(w.size(),
             [&](Rows r, Eigen::Index c) { partial[c] = w.segment(r.begin, r.size).squaredNorm(); });
  double s = 0.0;
  for (Eigen::Index c = 0; c < partial.size(); ++c) s += partial[c];  // chunk order
  return std::sqrt(s);
}

KrylovBasis::KrylovBasis(Eigen::Index n, int capacity) : v_(n, capacity) {
  if (n < 1 || capacity < 1)
    throw InputError(fmt::format("KrylovBasis: {} rows and {} vectors: both must be >= 1", n, capacity));
}

void KrylovBasis::set(int j, const KrylovVector& w, double norm) {
  const double s = 1.0 / norm;
  for_chunks(size(), [&](Rows r, Eigen::Index) {
    v_.col(j).segment(r.begin, r.size) = s * w.segment(r.begin, r.size);
  });
}

void KrylovBasis::project(int k, const KrylovVector& w, Eigen::VectorXd& h) const {
  Eigen::MatrixXd partial(k, chunks_of(size()));
  for_chunks(size(), [&](Rows r, Eigen::Index c) {
    partial.col(c).noalias() = v_.block(r.begin, 0, r.size, k).transpose() * w.segment(r.begin, r.size);
  });
  h.setZero(k);
  for (Eigen::Index c = 0; c < partial.cols(); ++c) h += partial.col(c);  // chunk order, as parallel_norm
}

void KrylovBasis::subtract(int k, const Eigen::VectorXd& h, KrylovVector& w) const {
  for_chunks(size(), [&](Rows r, Eigen::Index) {
    w.segment(r.begin, r.size).noalias() -= v_.block(r.begin, 0, r.size, k) * h.head(k);
  });
}

double KrylovBasis::orthogonalize(int k, KrylovVector& w, Eigen::VectorXd& h, int& passes) const {
  passes = 1;
  if (k == 0) {
    h.resize(0);
    return parallel_norm(w);
  }
  const double before = parallel_norm(w);
  project(k, w, h);
  subtract(k, h, w);
  double after = parallel_norm(w);
  if (after < kSecondPass * before) {  // cancellation: w's remainder carries V's rounding; once more
    Eigen::VectorXd h2;
    project(k, w, h2);
    subtract(k, h2, w);
    h += h2;
    after = parallel_norm(w);
    passes = 2;
  }
  return after;
}

void KrylovBasis::combine(int k, const Eigen::VectorXd& y, KrylovVector& out) const {
  out.resize(size());
  for_chunks(size(), [&](Rows r, Eigen::Index) {
    out.segment(r.begin, r.size).noalias() = v_.block(r.begin, 0, r.size, k) * y.head(k);
  });
}

KrylovReport solve_gmres(Eigen::Index n, const LinearAction& apply, const LinearAction& precondition,
                         const KrylovVector& b, KrylovVector& x, const KrylovOptions& options,
                         GmresWorkspace* workspace) {
  validate(options);
  if (b.size() != n || x.size() != n)
    throw InputError(
        fmt::format("krylov: vector sizes {} and {} differ from the operator's {}", b.size(), x.size(), n));
  const bool right = options.right_preconditioned;
  KrylovReport rep;
  GmresWorkspace local;
  GmresWorkspace& ws = workspace ? *workspace : local;
  ws.r.resize(n);
  ws.t.resize(n);
  ws.w.resize(n);
  KrylovVector &r = ws.r, &t = ws.t, &w = ws.w;
  // r = the solve's residual of the current x: b − A x (right) or P⁻¹(b − A x) (left);
  // no product for x = 0.
  const auto residual = [&] {
    if (x.squaredNorm() > 0.0) {
      apply(x, t);
      t = b - t;
    } else {
      t = b;
    }
    if (right)
      r = t;
    else
      precondition(t, r);
  };
  residual();
  double reference = parallel_norm(r);  // right: ‖b − A x₀‖
  if (!right && x.squaredNorm() > 0.0) {
    precondition(b, t);  // left: ‖P⁻¹ b‖
    reference = parallel_norm(t);
  }
  if (!std::isfinite(reference)) {
    rep.relative_error = std::numeric_limits<double>::quiet_NaN();
    return rep;
  }
  if (!(reference > 0.0)) {  // right: x₀ solves it already; left: P⁻¹b = 0, so x = 0
    if (!right) x.setZero();
    rep.converged = true;
    return rep;
  }
  const int m = std::min(options.restart, options.max_iterations);
  if (!ws.basis || ws.basis->size() != n || ws.basis->capacity() != m + 1) {
    ws.basis.reset();  // free the old one before the new one is allocated
    ws.basis.emplace(n, m + 1);
  }
  KrylovBasis& basis = *ws.basis;
  Eigen::MatrixXd hess(m + 1, m);
  Eigen::VectorXd g(m + 1), cs(m), sn(m), h;
  double beta = parallel_norm(r);
  double error = beta / reference;
  bool finite = std::isfinite(beta);
  while (finite && error > options.tolerance && rep.iterations < options.max_iterations && beta > 0.0) {
    basis.set(0, r, beta);
    g.setZero();
    g[0] = beta;
    hess.setZero();
    int k = 0;  // Arnoldi steps of this cycle
    while (k < m && rep.iterations < options.max_iterations) {
      if (right) {
        precondition(basis.vector(k), t);
        apply(t, w);
      } else {
        apply(basis.vector(k), t);
        precondition(t, w);
      }
      ++rep.iterations;
      if (!w.allFinite()) {
        finite = false;
        break;
      }
      int passes = 1;
      const double hn = basis.orthogonalize(k + 1, w, h, passes);
      rep.second_passes += passes - 1;
      hess.col(k).head(k + 1) = h;
      hess(k + 1, k) = hn;
      for (int i = 0; i < k; ++i) {  // the cycle's earlier rotations on the new column
        const double a = hess(i, k), c = hess(i + 1, k);
        hess(i, k) = cs[i] * a + sn[i] * c;
        hess(i + 1, k) = -sn[i] * a + cs[i] * c;
      }
      const double rr = std::hypot(hess(k, k), hn);  // the rotation that zeroes hess(k + 1, k)
      cs[k] = rr > 0.0 ? hess(k, k) / rr : 1.0;
      sn[k] = rr > 0.0 ? hn / rr : 0.0;
      hess(k, k) = rr;
      hess(k + 1, k) = 0.0;
      g[k + 1] = -sn[k] * g[k];
      g[k] *= cs[k];
      ++k;
      error = std::abs(g[k]) / reference;
      // converged, or the Krylov space is invariant under the operator (the solution lies in it)
      if (error <= options.tolerance || !(hn > 0.0)) break;
      basis.set(k, w, hn);
    }
    if (!finite || k == 0) break;
    const Eigen::VectorXd y = hess.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    basis.combine(k, y, t);
    if (right) {
      precondition(t, w);
      t = w;
    }
    if (!t.allFinite()) {
      finite = false;
      break;
    }
    x += t;
    if (error <= options.tolerance || rep.iterations >= options.max_iterations) break;
    residual();  // restart from the directly computed residual
    beta = parallel_norm(r);
    error = beta / reference;
    finite = std::isfinite(beta);
  }
  rep.relative_error = finite ? error : std::numeric_limits<double>::quiet_NaN();
  rep.converged = finite && error <= options.tolerance && x.allFinite();
  return rep;
}

}  // namespace fsi::fluid
