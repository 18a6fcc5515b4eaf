#include "coupling/interface_map.hpp"

#include <fmt/format.h>

#include <limits>

#include "core/error.hpp"
#include "core/parallel_errors.hpp"
#include "core/rotation.hpp"

namespace fsi::coupling {

Vec3 closest_point_barycentric(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi regions of the vertices, edges and face (Ericson 2005, §5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vec3 bp = x - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Vec3 cp = x - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1.0 - v - w, v, w};
}

InterfaceMap::InterfaceMap(std::span<const Vec3> plate_nodes, std::span<const std::array<int, 3>> triangles,
                           std::span<const Vec3> surface_nodes, const InterfaceMapOptions& options)
    : plate_(plate_nodes.begin(), plate_nodes.end()) {
  check_point_set(plate_nodes, "interface map: mid-plate nodes");
  check_point_set(surface_nodes, "interface map: fluid surface nodes", 0.0);
  if (triangles.empty()) throw InputError("interface map: the mid-plate has no triangles");
  const int np = static_cast<int>(plate_nodes.size());
  for (std::size_t e = 0; e < triangles.size(); ++e) {
    for (int v : triangles[e])
      if (v < 0 || v >= np)
        throw InputError(fmt::format("interface map: triangle {} refers to node {}; nodes are numbered 0..{}",
                                     e, v, np - 1));
    const Vec3& a = plate_[triangles[e][0]];
    const double area2 = (plate_[triangles[e][1]] - a).cross(plate_[triangles[e][2]] - a).norm();
    const double scale =
        (plate_[triangles[e][1]] - a).squaredNorm() + (plate_[triangles[e][2]] - a).squaredNorm();
    if (!(area2 > 1e-12 * scale))
      throw InputError(fmt::format("interface map: triangle {} (nodes {}, {}, {}) is degenerate (zero area)",
                                   e, triangles[e][0], triangles[e][1], triangles[e][2]));
  }

  const std::size_t ns = surface_nodes.size();
  attachments_.resize(ns);
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < ns; ++i)
    errors.run([&] {
      const Vec3& x = surface_nodes[i];
      double best = std::numeric_limits<double>::infinity();
      Attachment at;
      for (std::size_t e = 0; e < triangles.size(); ++e) {
        const auto& t = triangles[e];
        const Vec3 bary = closest_point_barycentric(x, plate_[t[0]], plate_[t[1]], plate_[t[2]]);
        const Vec3 p = bary(0) * plate_[t[0]] + bary(1) * plate_[t[1]] + bary(2) * plate_[t[2]];
        const double dist = (x - p).squaredNorm();
        if (dist < best) {
          best = dist;
          at = {static_cast<int>(e), bary, p, x - p};
        }
      }
      attachments_[i] = at;
    });
  errors.rethrow();

  if (options.foot == FootInterpolation::barycentric) {
    std::vector<Eigen::Triplet<double>> w;
    for (std::size_t i = 0; i < ns; ++i)
      for (int k = 0; k < 3; ++k)
        w.emplace_back(static_cast<int>(i), triangles[attachments_[i].triangle][k],
                       attachments_[i].barycentric(k));
    w_.resize(static_cast<Eigen::Index>(ns), np);
    w_.setFromTriplets(w.begin(), w.end());
  } else {
    std::vector<Vec3> feet(ns);
    for (std::size_t i = 0; i < ns; ++i) feet[i] = attachments_[i].foot;
    rbf_ = std::make_unique<RbfInterpolation>(plate_, feet, options.rbf);
  }
}

InterfaceMap::~InterfaceMap() = default;
InterfaceMap::InterfaceMap(InterfaceMap&&) noexcept = default;

void InterfaceMap::check_size(std::size_t n, const char* what) const {
  if (n != plate_.size())
    throw InputError(
        fmt::format("interface map: {} has {} entries; the mid-plate has {} nodes", what, n, plate_.size()));
}

MatX InterfaceMap::to_feet(std::span<const Vec3> nodal) const {
  MatX v(static_cast<Eigen::Index>(nodal.size()), 3);
  for (std::size_t a = 0; a < nodal.size(); ++a) v.row(static_cast<Eigen::Index>(a)) = nodal[a].transpose();
  return rbf_ ? rbf_->apply(v) : MatX(w_ * v);
}

MatX InterfaceMap::from_feet(const MatX& foot_values) const {
  return rbf_ ? rbf_->apply_transpose(foot_values) : MatX(w_.transpose() * foot_values);
}

std::vector<Vec3> InterfaceMap::displacements(std::span<const Vec3> u, std::span<const Vec3> theta,
                                              bool linear) const {
  check_size(u.size(), "the displacement array");
  check_size(theta.size(), "the rotation array");
  const MatX up = to_feet(u), tp = to_feet(theta);
  std::vector<Vec3> out(attachments_.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const Vec3& d = attachments_[i].offset;
    const Vec3 t = tp.row(r).transpose();
    out[i] = up.row(r).transpose() + (linear ? Vec3(t.cross(d)) : Vec3(rotation::exp_map(t) * d - d));
  }
  return out;
}

std::vector<Vec3> InterfaceMap::surface_displacements(std::span<const Vec3> u,
                                                      std::span<const Vec3> theta) const {
  return displacements(u, theta, false);
}

std::vector<Vec3> InterfaceMap::surface_displacements_linear(std::span<const Vec3> u,
                                                             std::span<const Vec3> theta) const {
  return displacements(u, theta, true);
}

PlateLoads InterfaceMap::plate_loads(std::span<const Vec3> surface_forces,
                                     std::span<const Vec3> theta) const {
  if (surface_forces.size() != attachments_.size())
    throw InputError(fmt::format("interface map: {} surface forces given for {} surface nodes",
                                 surface_forces.size(), attachments_.size()));
  if (!theta.empty()) check_size(theta.size(), "the rotation array");
  const MatX tp = theta.empty() ? MatX() : to_feet(theta);
  MatX f(static_cast<Eigen::Index>(attachments_.size()), 3),
      m(static_cast<Eigen::Index>(attachments_.size()), 3);
  for (std::size_t i = 0; i < attachments_.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const Vec3 d = theta.empty() ? attachments_[i].offset
                                 : Vec3(rotation::exp_map(tp.row(r).transpose()) * attachments_[i].offset);
    f.row(r) = surface_forces[i].transpose();
    m.row(r) = d.cross(surface_forces[i]).transpose();
  }
  const MatX fa = from_feet(f), ma = from_feet(m);
  PlateLoads out;
  out.force.resize(plate_.size());
  out.moment.resize(plate_.size());
  for (std::size_t a = 0; a < plate_.size(); ++a) {
    out.force[a] = fa.row(static_cast<Eigen::Index>(a)).transpose();
    out.moment[a] = ma.row(static_cast<Eigen::Index>(a)).transpose();
  }
  return out;
}

}  // namespace fsi::coupling
