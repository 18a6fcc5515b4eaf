#include "coupling/rbf_interpolation.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "core/error.hpp"
#include "core/parallel_errors.hpp"

namespace fsi::coupling {
namespace {

std::string point_text(const Vec3& x) {
  return fmt::format("({:.17g}, {:.17g}, {:.17g})", x.x(), x.y(), x.z());
}

// Uniform hash grid of cell size h: all points within distance h of y lie in
// the 27 cells around y's cell.
class HashGrid {
 public:
  HashGrid(std::span<const Vec3> points, double h) : points_(points), h_(h) {
    for (std::size_t i = 0; i < points.size(); ++i)
      cells_[key(cell(points[i]))].push_back(static_cast<int>(i));
  }
  // Calls f(j) for every point j with |x_j − y| < radius (radius ≤ h).
  template <typename F>
  void for_each_near(const Vec3& y, double radius, F&& f) const {
    const std::array<std::int64_t, 3> c = cell(y);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (int j : it->second)
            if ((points_[static_cast<std::size_t>(j)] - y).norm() < radius) f(j);
        }
  }

 private:
  std::array<std::int64_t, 3> cell(const Vec3& x) const {
    return {static_cast<std::int64_t>(std::floor(x.x() / h_)),
            static_cast<std::int64_t>(std::floor(x.y() / h_)),
            static_cast<std::int64_t>(std::floor(x.z() / h_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    // 21 bits per axis after offsetting; collisions only cost extra distance tests.
    const auto part = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1FFFFFu; };
    return part(c[0]) | (part(c[1]) << 21) | (part(c[2]) << 42);
  }
  std::span<const Vec3> points_;
  double h_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

double diameter(std::span<const Vec3> points) {
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& x : points) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).norm();
}

}  // namespace

RbfKernel parse_rbf_kernel(std::string_view name) {
  if (name == "wendland_c2") return RbfKernel::wendland_c2;
  if (name == "thin_plate_spline") return RbfKernel::thin_plate_spline;
  if (name == "gaussian") return RbfKernel::gaussian;
  throw InputError(
      fmt::format("RBF kernel '{}' is unknown; allowed: wendland_c2, thin_plate_spline, gaussian", name));
}

const char* rbf_kernel_name(RbfKernel kernel) {
  switch (kernel) {
    case RbfKernel::wendland_c2:
      return "wendland_c2";
    case RbfKernel::thin_plate_spline:
      return "thin_plate_spline";
    case RbfKernel::gaussian:
      return "gaussian";
  }
  return "?";
}

double rbf_value(RbfKernel kernel, double xi) {
  switch (kernel) {
    case RbfKernel::wendland_c2: {
      if (xi >= 1.0) return 0.0;
      const double a = 1.0 - xi;
      return a * a * a * a * (4.0 * xi + 1.0);
    }
    case RbfKernel::thin_plate_spline:
      return xi > 0.0 ? xi * xi * std::log(xi) : 0.0;
    case RbfKernel::gaussian:
      return std::exp(-xi * xi);
  }
  return 0.0;
}

void check_point_set(std::span<const Vec3> points, std::string_view what, double relative_tolerance) {
  if (points.empty()) throw InputError(fmt::format("{}: the point set is empty", what));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw InputError(
          fmt::format("{}: point {} has a non-finite coordinate {}", what, i, point_text(points[i])));
  if (relative_tolerance <= 0.0 || points.size() < 2) return;
  const double tol = relative_tolerance * diameter(points);
  if (!(tol > 0.0))
    throw InputError(
        fmt::format("{}: all {} points coincide at {}", what, points.size(), point_text(points[0])));
  const HashGrid grid(points, tol);
  for (std::size_t i = 0; i < points.size(); ++i) {
    grid.for_each_near(points[i], tol, [&](int j) {
      if (static_cast<std::size_t>(j) != i)
        throw InputError(
            fmt::format("{}: points {} {} and {} {} coincide (distance {:.3g} < {:.3g} = {:g} x the "
                        "set's diameter); remove duplicates",
                        what, std::min<std::size_t>(i, j), point_text(points[std::min<std::size_t>(i, j)]),
                        std::max<std::size_t>(i, j), point_text(points[std::max<std::size_t>(i, j)]),
                        (points[i] - points[static_cast<std::size_t>(j)]).norm(), tol, relative_tolerance));
    });
  }
}

std::vector<Vec3> active_axes(std::span<const Vec3> points, double relative_tolerance) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : points) mean += x;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixX3d centred(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    centred.row(static_cast<Eigen::Index>(i)) = (points[i] - mean).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(centred, Eigen::ComputeFullV);  // V is 3 × 3
  const Vec3 s = svd.singularValues();
  std::vector<Vec3> axes;
  for (int k = 0; k < 3; ++k)
    if (s(0) > 0.0 && s(k) > relative_tolerance * s(0)) axes.push_back(svd.matrixV().col(k));
  return axes;
}

RbfInterpolation::RbfInterpolation(std::span<const Vec3> sources, std::span<const Vec3> targets,
                                   const RbfOptions& options)
    : options_(options), sources_(sources.begin(), sources.end()), targets_(targets.begin(), targets.end()) {
  if (!(options.radius > 0.0) || !std::isfinite(options.radius))
    throw InputError(
        fmt::format("RBF radius = {} is not allowed; it must be a finite length > 0", options.radius));
  check_point_set(sources, "RBF source points");
  check_point_set(targets, "RBF target points", 0.0);  // targets may repeat: only emptiness and finiteness
  const auto ns = static_cast<Eigen::Index>(sources.size());
  const auto nt = static_cast<Eigen::Index>(targets.size());

  for (const Vec3& x : sources) centre_ += x;
  centre_ /= static_cast<double>(ns);
  if (options.polynomial) {
    const std::vector<Vec3> axes = active_axes(sources);
    basis_.resize(3, static_cast<Eigen::Index>(axes.size()) + 1);
    basis_.col(0).setZero();  // column 0 marks the constant term
    for (std::size_t k = 0; k < axes.size(); ++k) basis_.col(static_cast<Eigen::Index>(k) + 1) = axes[k];
  } else {
    basis_.resize(3, 0);
  }
  const MatX p_sources = polynomial_at(sources_);
  p_targets_ = polynomial_at(targets_);
  const double radius = options.radius;
  const RbfKernel kernel = options.kernel;

  if (kernel == RbfKernel::wendland_c2) {
    // Sparse Φ and evaluation matrix from the pairs within the support radius.
    const HashGrid grid(sources_, radius);
    std::vector<Eigen::Triplet<double>> phi, eval;
    for (Eigen::Index i = 0; i < ns; ++i)
      grid.for_each_near(sources_[static_cast<std::size_t>(i)], radius, [&](int j) {
        phi.emplace_back(
            i, j, rbf_value(kernel, (sources_[static_cast<std::size_t>(i)] - sources_[j]).norm() / radius));
      });
    for (Eigen::Index i = 0; i < nt; ++i)
      grid.for_each_near(targets_[static_cast<std::size_t>(i)], radius, [&](int j) {
        eval.emplace_back(
            i, j, rbf_value(kernel, (targets_[static_cast<std::size_t>(i)] - sources_[j]).norm() / radius));
      });
    Eigen::SparseMatrix<double> phi_matrix(ns, ns);
    phi_matrix.setFromTriplets(phi.begin(), phi.end());
    eval_sparse_.resize(nt, ns);
    eval_sparse_.setFromTriplets(eval.begin(), eval.end());
    phi_ldlt_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>(phi_matrix);
    if (phi_ldlt_->info() != Eigen::Success || (phi_ldlt_->vectorD().array() <= 0.0).any())
      throw NumericalError(
          fmt::format("RBF (wendland_c2, R = {}): the kernel matrix of {} points is not positive "
                      "definite (points nearly coincide at the scale of R)",
                      radius, ns));
    if (basis_.cols() > 0) {
      phi_inv_p_ = phi_ldlt_->solve(p_sources);
      schur_.compute(p_sources.transpose() * phi_inv_p_);
      if (schur_.info() != Eigen::Success || (schur_.vectorD().array() <= 0.0).any())
        throw NumericalError(
            fmt::format("RBF (wendland_c2, R = {}): the polynomial part is singular", radius));
    }
  } else {
    const Eigen::Index m = basis_.cols();
    MatX saddle = MatX::Zero(ns + m, ns + m);
    for (Eigen::Index j = 0; j < ns; ++j)
      for (Eigen::Index i = 0; i < ns; ++i)
        saddle(i, j) = rbf_value(
            kernel,
            (sources_[static_cast<std::size_t>(i)] - sources_[static_cast<std::size_t>(j)]).norm() / radius);
    saddle.block(0, ns, ns, m) = p_sources;
    saddle.block(ns, 0, m, ns) = p_sources.transpose();
    eval_dense_.resize(nt, ns);
    ParallelErrors errors;
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < nt; ++i)
      errors.run([&] {
        for (Eigen::Index j = 0; j < ns; ++j)
          eval_dense_(i, j) = rbf_value(
              kernel, (targets_[static_cast<std::size_t>(i)] - sources_[static_cast<std::size_t>(j)]).norm() /
                          radius);
      });
    errors.rethrow();
    saddle_lu_ = std::make_unique<Eigen::PartialPivLU<MatX>>(saddle);
    // rcond below ~ε means the solve has no correct digits.
    const double rcond = saddle_lu_->rcond();
    if (!(rcond > 100.0 * std::numeric_limits<double>::epsilon()))
      throw NumericalError(
          fmt::format("RBF ({}, R = {}): the interpolation system of {} points is singular to "
                      "working precision (reciprocal condition {:.3g}); for the gaussian kernel "
                      "reduce R",
                      rbf_kernel_name(kernel), radius, ns, rcond));
  }
}

RbfInterpolation::~RbfInterpolation() = default;
RbfInterpolation::RbfInterpolation(RbfInterpolation&&) noexcept = default;
RbfInterpolation& RbfInterpolation::operator=(RbfInterpolation&&) noexcept = default;

MatX RbfInterpolation::polynomial_at(std::span<const Vec3> points) const {
  MatX p(static_cast<Eigen::Index>(points.size()), basis_.cols());
  if (basis_.cols() == 0) return p;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    p(r, 0) = 1.0;
    for (Eigen::Index k = 1; k < basis_.cols(); ++k) p(r, k) = basis_.col(k).dot(points[i] - centre_);
  }
  return p;
}

void RbfInterpolation::solve(const MatX& g, const MatX& h, MatX& a, MatX& b) const {
  const Eigen::Index ns = source_count();
  const Eigen::Index m = basis_.cols();
  if (phi_ldlt_) {
    // Φ a + P b = g, Pᵀ a = h  ⇒  (Pᵀ Φ⁻¹ P) b = Pᵀ Φ⁻¹ g − h,  a = Φ⁻¹ (g − P b).
    const MatX phi_inv_g = phi_ldlt_->solve(g);
    if (m == 0) {
      a = phi_inv_g;
      b.resize(0, g.cols());
      return;
    }
    b = schur_.solve(phi_inv_p_.transpose() * g - h);
    a = phi_inv_g - phi_inv_p_ * b;
  } else {
    MatX rhs(ns + m, g.cols());
    rhs.topRows(ns) = g;
    rhs.bottomRows(m) = h;
    const MatX sol = saddle_lu_->solve(rhs);
    a = sol.topRows(ns);
    b = sol.bottomRows(m);
  }
}

MatX RbfInterpolation::apply(const MatX& source_values) const {
  if (source_values.rows() != source_count())
    throw InputError(fmt::format("RBF apply: {} source values given for {} source points",
                                 source_values.rows(), source_count()));
  MatX a, b;
  solve(source_values, MatX::Zero(basis_.cols(), source_values.cols()), a, b);
  MatX out = phi_ldlt_ ? MatX(eval_sparse_ * a) : MatX(eval_dense_ * a);
  if (basis_.cols() > 0) out += p_targets_ * b;
  return out;
}

MatX RbfInterpolation::apply_transpose(const MatX& target_values) const {
  if (target_values.rows() != target_count())
    throw InputError(fmt::format("RBF apply_transpose: {} target values given for {} target points",
                                 target_values.rows(), target_count()));
  // H = [E Q] M⁻¹ [I; 0] with M symmetric ⇒ Hᵀ f = first block of M⁻¹ [Eᵀ f; Qᵀ f].
  const MatX g = phi_ldlt_ ? MatX(eval_sparse_.transpose() * target_values)
                           : MatX(eval_dense_.transpose() * target_values);
  const MatX h = p_targets_.transpose() * target_values;
  MatX a, b;
  solve(g, h, a, b);
  return a;
}

MatX RbfInterpolation::matrix() const {
  return apply(MatX::Identity(source_count(), source_count()));
}

}  // namespace fsi::coupling
