#include "coupling/mesh_deformation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/parallel_errors.hpp"

namespace fsi::coupling {

void MeshDeformationOptions::validate() const {
  if (kernel == RbfKernel::thin_plate_spline)
    throw InputError(
        "mesh deformation: kernel thin_plate_spline is not allowed (not positive definite); allowed: "
        "wendland_c2, gaussian");
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(
        fmt::format("mesh deformation: radius = {} is not allowed; it must be a finite length > 0", radius));
  if (!(absolute_tolerance >= 0.0) || !(relative_tolerance >= 0.0) || !std::isfinite(absolute_tolerance) ||
      !std::isfinite(relative_tolerance) || (absolute_tolerance == 0.0 && relative_tolerance == 0.0))
    throw InputError(
        fmt::format("mesh deformation: absolute_tolerance = {}, relative_tolerance = {} are not "
                    "allowed; both finite and >= 0, at least one > 0",
                    absolute_tolerance, relative_tolerance));
  if (max_centres < 1)
    throw InputError(
        fmt::format("mesh deformation: max_centres = {} is not allowed; it must be >= 1", max_centres));
}

MeshDeformation::MeshDeformation(std::span<const Vec3> surface_points, std::span<const Vec3> volume_points,
                                 const MeshDeformationOptions& options)
    : options_(options),
      surface_(surface_points.begin(), surface_points.end()),
      volume_(volume_points.begin(), volume_points.end()) {
  options_.validate();
  check_point_set(surface_points, "mesh deformation: surface points");
  check_point_set(volume_points, "mesh deformation: volume nodes", 0.0);
  is_centre_.assign(surface_.size(), 0);
}

double MeshDeformation::kernel(const Vec3& a, const Vec3& b) const {
  return rbf_value(options_.kernel, (a - b).norm() / options_.radius);
}

void MeshDeformation::add_centre(int s) {
  const auto n = static_cast<Eigen::Index>(centres_.size());
  if (l_.rows() < n + 1) {
    // Grow by doubling (bounded by the number of surface points and max_centres).
    const Eigen::Index cap = std::min<Eigen::Index>(
        std::max<Eigen::Index>(16, 2 * l_.rows()),
        std::min<Eigen::Index>(options_.max_centres, static_cast<Eigen::Index>(surface_.size())));
    MatX grown = MatX::Zero(cap, cap);
    grown.topLeftCorner(n, n) = l_.topLeftCorner(n, n);
    l_ = std::move(grown);
  }
  // New row of the Cholesky factor: L l = b, l_nn = sqrt(φ(0) − |l|²).
  VecX b(n);
  for (Eigen::Index j = 0; j < n; ++j)
    b(j) = kernel(surface_[static_cast<std::size_t>(s)], surface_[centres_[j]]);
  const VecX row = n > 0 ? VecX(l_.topLeftCorner(n, n).triangularView<Eigen::Lower>().solve(b)) : VecX();
  const double diag2 = rbf_value(options_.kernel, 0.0) - row.squaredNorm();
  // The new centre is numerically dependent on the others when its pivot has
  // lost all but ~√ε of φ(0): the selection cannot reduce the error further.
  if (!(diag2 > 1e-12 * rbf_value(options_.kernel, 0.0)))
    throw NumericalError(
        fmt::format("mesh deformation: surface point {} cannot be added as centre {} (its kernel "
                    "row is dependent on the others, pivot {:.3g}); reduce radius = {} or raise the "
                    "tolerance",
                    s, n + 1, diag2, options_.radius));
  l_.block(n, 0, 1, n) = row.transpose();
  l_(n, n) = std::sqrt(diag2);
  centres_.push_back(s);
  is_centre_[static_cast<std::size_t>(s)] = 1;
}

void MeshDeformation::restore_centres(std::span<const int> centres) {
  std::vector<char> seen(surface_.size(), 0);
  for (int s : centres) {
    if (s < 0 || static_cast<std::size_t>(s) >= surface_.size() || seen[static_cast<std::size_t>(s)])
      throw InputError(fmt::format("mesh deformation: stored centre {} is out of range [0, {}) or repeated",
                                   s, surface_.size()));
    seen[static_cast<std::size_t>(s)] = 1;
  }
  if (static_cast<int>(centres.size()) > options_.max_centres)
    throw InputError(fmt::format("mesh deformation: {} stored centres exceed max_centres = {}",
                                 centres.size(), options_.max_centres));
  centres_.clear();
  std::fill(is_centre_.begin(), is_centre_.end(), 0);
  for (int s : centres) add_centre(s);
}

void MeshDeformation::solve_coefficients(std::span<const Vec3> d) {
  const auto n = static_cast<Eigen::Index>(centres_.size());
  MatX rhs(n, 3);
  for (Eigen::Index j = 0; j < n; ++j) rhs.row(j) = d[static_cast<std::size_t>(centres_[j])].transpose();
  const auto l = l_.topLeftCorner(n, n).triangularView<Eigen::Lower>();
  const MatX alpha = l.transpose().solve(l.solve(rhs));
  centre_points_.resize(static_cast<std::size_t>(n));
  centre_alpha_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    centre_points_[static_cast<std::size_t>(j)] = surface_[static_cast<std::size_t>(centres_[j])];
    centre_alpha_[static_cast<std::size_t>(j)] = alpha.row(j).transpose();
  }
}

Vec3 MeshDeformation::elastic_displacement(const Vec3& x) const {
  // Contiguous centre coordinates and coefficients; pairs beyond the compact
  // support are skipped before the square root.
  const double r2 = options_.radius * options_.radius;
  const bool compact = options_.kernel == RbfKernel::wendland_c2;
  Vec3 s = Vec3::Zero();
  for (std::size_t j = 0; j < centre_points_.size(); ++j) {
    const double q = (x - centre_points_[j]).squaredNorm();
    if (compact && q >= r2) continue;
    s += rbf_value(options_.kernel, std::sqrt(q) / options_.radius) * centre_alpha_[j];
  }
  return s;
}

double MeshDeformation::surface_errors(std::span<const Vec3> d, int& worst) const {
  const auto ns = static_cast<std::ptrdiff_t>(surface_.size());
  std::vector<double> err(surface_.size());
  ParallelErrors errors;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < ns; ++i)
    errors.run([&] { err[i] = (elastic_displacement(surface_[i]) - d[i]).norm(); });
  errors.rethrow();
  worst = 0;
  for (std::size_t i = 1; i < err.size(); ++i)
    if (err[i] > err[worst]) worst = static_cast<int>(i);
  return err[static_cast<std::size_t>(worst)];
}

std::vector<Vec3> MeshDeformation::deform(std::span<const Vec3> d, const RigidMotion& rigid) {
  if (d.size() != surface_.size())
    throw InputError(fmt::format("mesh deformation: {} surface displacements given for {} surface points",
                                 d.size(), surface_.size()));
  report_ = DeformationReport{};
  int largest = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!d[i].allFinite())
      throw NumericalError(
          fmt::format("mesh deformation: the displacement of surface point {} is not finite", i));
    if (d[i].norm() > d[largest].norm()) largest = static_cast<int>(i);
  }
  report_.max_surface_displacement = d[largest].norm();
  const double tol =
      std::max(options_.absolute_tolerance, options_.relative_tolerance * report_.max_surface_displacement);
  if (report_.max_surface_displacement > 0.0) {
    if (centres_.empty()) {
      add_centre(largest);
      ++report_.added_centres;
    }
    for (;;) {
      solve_coefficients(d);
      int worst = 0;
      report_.max_surface_error = surface_errors(d, worst);
      if (report_.max_surface_error <= tol) break;
      if (static_cast<int>(centres_.size()) >= options_.max_centres || is_centre_[worst]) {
        report_.tolerance_met = false;
        log::warn(
            "mesh deformation: greedy selection stopped at {} centres (max_centres = {}) with surface error "
            "{:.3g} > tolerance {:.3g}",
            centres_.size(), options_.max_centres, report_.max_surface_error, tol);
        break;
      }
      add_centre(worst);
      ++report_.added_centres;
    }
  } else {
    std::fill(centre_alpha_.begin(), centre_alpha_.end(), Vec3::Zero());
  }
  report_.centres = static_cast<int>(centres_.size());

  std::vector<Vec3> out(volume_.size());
  const auto nv = static_cast<std::ptrdiff_t>(volume_.size());
  const bool elastic = report_.max_surface_displacement > 0.0;
  ParallelErrors errors;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < nv; ++i)
    errors.run([&] {
      const Vec3& x = volume_[static_cast<std::size_t>(i)];
      out[static_cast<std::size_t>(i)] = rigid.apply(elastic ? Vec3(x + elastic_displacement(x)) : x);
    });
  errors.rethrow();
  return out;
}

}  // namespace fsi::coupling
