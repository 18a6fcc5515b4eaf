#include "fluid/grid_quality.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace fsi::fluid {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Equiangle skewness of the quadrilateral a → b → c → d.
double quad_skewness(const std::array<Vec3, 4>& p) {
  double tmin = kInf, tmax = -kInf;
  for (std::size_t q = 0; q < 4; ++q) {
    const Vec3 u = p[(q + 1) % 4] - p[q];
    const Vec3 v = p[(q + 3) % 4] - p[q];
    const double nu = u.norm(), nv = v.norm();
    // A zero-length edge (a collapsed line) makes the face a triangle or a line: degenerate corner.
    const double theta =
        (nu > 0 && nv > 0) ? std::acos(std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0)) : std::numbers::pi;
    tmin = std::min(tmin, theta);
    tmax = std::max(tmax, theta);
  }
  const double right = 0.5 * std::numbers::pi;
  return std::max((tmax - right) / right, (right - tmin) / right);
}

std::array<int, 3> plus(std::array<int, 3> p, int d, int s = 1) {
  p[static_cast<std::size_t>(d)] += s;
  return p;
}
}  // namespace

GridQuality grid_quality(const MultiblockGrid& grid) {
  GridQuality q;
  q.min_volume = q.min_scaled_jacobian = kInf;
  q.max_volume = q.max_skewness = q.max_stretching = -kInf;
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    const auto node = [&](const std::array<int, 3>& p) -> const Vec3& { return blk.node(p[0], p[1], p[2]); };
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const std::array<int, 3> c{i, j, k};
          const GridLocation at{b, c};
          ++q.cells;
          const double v = blk.volume(i, j, k);
          if (v < q.min_volume) {
            q.min_volume = v;
            q.min_volume_at = at;
          }
          q.max_volume = std::max(q.max_volume, v);
          // Corners: node c + (a, b, g), edges towards the opposite node in each direction.
          for (int corner = 0; corner < 8; ++corner) {
            std::array<int, 3> p = c;
            std::array<int, 3> sg{};
            for (int d = 0; d < 3; ++d) {
              const int o = (corner >> d) & 1;
              p[static_cast<std::size_t>(d)] += o;
              sg[static_cast<std::size_t>(d)] = o ? -1 : 1;
            }
            std::array<Vec3, 3> e;
            double len = 1.0;
            for (int d = 0; d < 3; ++d) {
              e[static_cast<std::size_t>(d)] = node(plus(p, d, sg[static_cast<std::size_t>(d)])) - node(p);
              len *= e[static_cast<std::size_t>(d)].norm();
            }
            // Reversing an odd number of edges flips the sign of the triple product.
            const double sign = sg[0] * sg[1] * sg[2];
            const double jac = len > 0 ? sign * e[0].dot(e[1].cross(e[2])) / len : 0.0;
            if (jac < q.min_scaled_jacobian) {
              q.min_scaled_jacobian = jac;
              q.min_jacobian_at = at;
            }
          }
          // Skewness of the three low faces (the high ones are the neighbours' low faces;
          // block-boundary high faces are included by the d = n checks below).
          for (int d = 0; d < 3; ++d)
            for (int side = 0; side < 2; ++side) {
              if (side == 1 && c[static_cast<std::size_t>(d)] != blk.layout().n(d) - 1) continue;
              const std::array<int, 3> f = plus(c, d, side);
              const int a = (d + 1) % 3, bb = (d + 2) % 3;
              const std::array<Vec3, 4> fn = {node(f), node(plus(f, a)), node(plus(plus(f, a), bb)),
                                              node(plus(f, bb))};
              const double s = quad_skewness(fn);
              if (s > q.max_skewness) {
                q.max_skewness = s;
                q.max_skewness_at = at;
              }
            }
          // Stretching against the next cell in each direction.
          for (int d = 0; d < 3; ++d) {
            if (c[static_cast<std::size_t>(d)] + 1 >= blk.layout().n(d)) continue;
            const auto width = [&](const std::array<int, 3>& cc) {
              const auto hi = plus(cc, d);
              return (blk.face_centre(d, hi[0], hi[1], hi[2]) - blk.face_centre(d, cc[0], cc[1], cc[2]))
                  .norm();
            };
            const double w0 = width(c), w1 = width(plus(c, d));
            if (!(w0 > 0 && w1 > 0)) continue;  // collapsed direction: no width
            const double r = std::max(w0 / w1, w1 / w0);
            if (r > q.max_stretching) {
              q.max_stretching = r;
              q.max_stretching_at = at;
            }
          }
        }
  }
  return q;
}

WallSpacing wall_spacing(const MultiblockGrid& grid, const std::vector<std::string>& patch_names,
                         double reynolds, double reference_length, const Vec3& flow_direction, double x_min) {
  if (!(reynolds > 0) || !(reference_length > 0) || !(flow_direction.norm() > 0))
    throw InputError(fmt::format("wall spacing: Reynolds number {} and reference length {} must be > 0",
                                 reynolds, reference_length));
  const Vec3 e = flow_direction.normalized();
  const auto selected = [&](const BoundaryPatch& p) {
    if (patch_names.empty()) return p.type == "wall";
    return std::find(patch_names.begin(), patch_names.end(), p.name) != patch_names.end();
  };
  // Most upstream wall node.
  double x0 = kInf;
  bool any = false;
  for (const auto& p : grid.patches()) {
    if (!selected(p)) continue;
    any = true;
    const auto& blk = grid.block(p.block);
    const int nn = face_is_max(p.face) ? blk.layout().n(face_direction(p.face)) : 0;
    for (int t1 = p.range.lo[1]; t1 <= p.range.hi[1]; ++t1)
      for (int t0 = p.range.lo[0]; t0 <= p.range.hi[0]; ++t0) {
        const auto n = MultiblockGrid::face_ijk(p.face, nn, t0, t1);
        x0 = std::min(x0, e.dot(blk.node(n[0], n[1], n[2])));
      }
  }
  if (!any)
    throw InputError(
        fmt::format("wall spacing: no patch named {} (or no wall patch)", fmt::join(patch_names, ", ")));
  WallSpacing w;
  w.min_height = kInf;
  double area = 0.0, sum = 0.0, x_le = kInf;
  const double k = std::sqrt(0.332);  // √(c_f √Re_x / 2), Blasius
  for (const auto& p : grid.patches()) {
    if (!selected(p)) continue;
    const auto& blk = grid.block(p.block);
    const int d = face_direction(p.face);
    const int fn = face_is_max(p.face) ? blk.layout().n(d) : 0;
    const int cn = face_is_max(p.face) ? blk.layout().n(d) - 1 : 0;
    for (int t1 = p.range.lo[1]; t1 < p.range.hi[1]; ++t1)
      for (int t0 = p.range.lo[0]; t0 < p.range.hi[0]; ++t0) {
        const auto f = MultiblockGrid::face_ijk(p.face, fn, t0, t1);
        const auto c = MultiblockGrid::face_ijk(p.face, cn, t0, t1);
        const double s = blk.face_vector(d, f[0], f[1], f[2]).norm();
        if (!(s > 0)) continue;  // collapsed face
        ++w.faces;
        const double h = blk.volume(c[0], c[1], c[2]) / s;
        w.min_height = std::min(w.min_height, h);
        w.max_height = std::max(w.max_height, h);
        const double x = e.dot(blk.face_centre(d, f[0], f[1], f[2])) - x0;
        const double rex = reynolds * x / reference_length;
        if (!(rex > 0)) continue;
        const double yplus = h / reference_length * reynolds * k * std::pow(rex, -0.25);
        if (x < x_le) {
          x_le = x;
          w.leading_edge_yplus = yplus;
        }
        if (x < x_min * reference_length) continue;
        w.max_yplus = std::max(w.max_yplus, yplus);
        sum += yplus * s;
        area += s;
      }
  }
  w.mean_yplus = area > 0 ? sum / area : 0.0;
  return w;
}

std::string quality_report(const GridQuality& q) {
  const auto loc = [](const GridLocation& l) {
    return fmt::format("block {} cell ({}, {}, {})", l.block, l.cell[0], l.cell[1], l.cell[2]);
  };
  return fmt::format(
      "grid quality: {} cells\n"
      "  volume min {:.4g} ({}), max {:.4g}\n"
      "  min scaled corner Jacobian {:.4g} ({})\n"
      "  max face equiangle skewness {:.4g} ({})\n"
      "  max stretching ratio {:.4g} ({})",
      q.cells, q.min_volume, loc(q.min_volume_at), q.max_volume, q.min_scaled_jacobian,
      loc(q.min_jacobian_at), q.max_skewness, loc(q.max_skewness_at), q.max_stretching,
      loc(q.max_stretching_at));
}

std::string wall_spacing_report(const WallSpacing& w, double reynolds) {
  return fmt::format(
      "wall spacing: {} wall faces, first-cell height {:.4g} .. {:.4g}\n"
      "  flat-plate y+ estimate at Re = {:.4g}: max {:.3g}, mean {:.3g} (x >= 0.01 L), "
      "{:.3g} at the most upstream face",
      w.faces, w.min_height, w.max_height, reynolds, w.max_yplus, w.mean_yplus, w.leading_edge_yplus);
}

}  // namespace fsi::fluid
