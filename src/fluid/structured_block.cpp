#include "fluid/structured_block.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::fluid {

namespace {
constexpr std::array<std::string_view, 6> kFaceNames = {"i_min", "i_max", "j_min", "j_max", "k_min", "k_max"};

std::array<int, 3> unit(int d) {
  std::array<int, 3> e{0, 0, 0};
  e[static_cast<std::size_t>(d)] = 1;
  return e;
}
std::array<int, 3> add(std::array<int, 3> a, const std::array<int, 3>& b) {
  for (std::size_t q = 0; q < 3; ++q) a[q] += b[q];
  return a;
}
}  // namespace

std::string_view face_name(Face f) {
  return kFaceNames[static_cast<std::size_t>(f)];
}

Face parse_face(std::string_view name) {
  for (std::size_t q = 0; q < kFaceNames.size(); ++q)
    if (kFaceNames[q] == name) return static_cast<Face>(q);
  throw InputError(
      fmt::format("block face '{}' is unknown; allowed: i_min, i_max, j_min, j_max, k_min, k_max", name));
}

// ---------------------------------------------------------------- layout ----

BlockLayout::BlockLayout(int ni, int nj, int nk) : n_{ni, nj, nk} {
  if (ni < 1 || nj < 1 || nk < 1)
    throw InputError(fmt::format("block size {} x {} x {} cells: every count must be >= 1", ni, nj, nk));
  const std::ptrdiff_t sx = ni + 1 + 2 * kGhost;
  const std::ptrdiff_t sy = nj + 1 + 2 * kGhost;
  const std::ptrdiff_t sz = nk + 1 + 2 * kGhost;
  stride_ = {1, sx, sx * sy};
  size_ = static_cast<std::size_t>(sx * sy * sz);
}

std::array<int, 3> BlockLayout::ijk(std::ptrdiff_t index) const {
  const auto k = static_cast<int>(index / stride_[2]);
  const std::ptrdiff_t r = index - k * stride_[2];
  const auto j = static_cast<int>(r / stride_[1]);
  const auto i = static_cast<int>(r - j * stride_[1]);
  return {i - kGhost, j - kGhost, k - kGhost};
}

// ----------------------------------------------------------------- field ----

Field::Field(const BlockLayout& layout, int nvar, double init)
    : layout_(layout),
      nvar_(nvar),
      values_(layout.size() * static_cast<std::size_t>(std::max(nvar, 0)), init) {
  if (nvar < 1) throw InputError(fmt::format("field with {} variables per cell: must be >= 1", nvar));
}

void Field::fill(double value) {
  std::fill(values_.begin(), values_.end(), value);
}

// ------------------------------------------------------------ face maths ----

Vec3 quad_vector(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01) {
  // The vector area ½ Σ x_k × x_{k+1} of the closed loop equals ½ (p11 − p00) × (p01 − p10)
  // (e.g. Blazek, Computational Fluid Dynamics, 3rd ed., §5.2): it depends only on the
  // loop, so faces shared by two cells are identical and every closed cell sums to zero.
  return 0.5 * (p11 - p00).cross(p01 - p10);
}

Vec3 quad_centre(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01) {
  // Bilinear face x(u,v) = a + b u + c v + d uv, with N = x_u × x_v = b×c + u b×d + v d×c
  // and ∫N du dv = S. Weight w = N·S (bilinear); x_f = ∫ w x / ∫ w, ∫ w = |S|².
  const Vec3 b = p10 - p00;
  const Vec3 c = p01 - p00;
  const Vec3 d = p11 - p10 - p01 + p00;
  const Vec3 s = quad_vector(p00, p10, p11, p01);
  const double ss = s.squaredNorm();
  const double scale = (p11 - p00).squaredNorm() * (p01 - p10).squaredNorm();
  // Below this relative area the face is collapsed (a line or point to round-off): the
  // weights carry no information and the node average is used instead.
  if (!(ss > 1e-24 * scale)) return 0.25 * (p00 + p10 + p11 + p01);
  const double w0 = b.cross(c).dot(s);
  const double wb = b.cross(d).dot(s);
  const double wc = d.cross(c).dot(s);
  const Vec3 m = w0 * (0.5 * b + 0.5 * c + 0.25 * d) + wb * (b / 3.0 + 0.25 * c + d / 6.0) +
                 wc * (0.25 * b + c / 3.0 + d / 6.0);
  // ∫ w du dv = w0 + wb/2 + wc/2 = |S|² analytically; use the integral itself so that
  // a constant shift of the origin is reproduced exactly.
  const double wsum = w0 + 0.5 * wb + 0.5 * wc;
  return p00 + m / wsum;
}

// ----------------------------------------------------------------- block ----

StructuredBlock::StructuredBlock(std::string name, int ni, int nj, int nk, const std::vector<Vec3>& nodes)
    : name_(std::move(name)) {
  try {
    layout_ = BlockLayout(ni, nj, nk);
  } catch (const InputError& e) {
    throw InputError(fmt::format("block '{}': {}", name_, e.what()));
  }
  nodes_.assign(layout_.size(), Vec3::Zero());
  set_real_nodes(nodes);
}

void StructuredBlock::set_real_nodes(const std::vector<Vec3>& nodes) {
  const std::size_t expected = static_cast<std::size_t>(ni() + 1) * static_cast<std::size_t>(nj() + 1) *
                               static_cast<std::size_t>(nk() + 1);
  if (nodes.size() != expected)
    throw InputError(fmt::format("block '{}' ({} x {} x {} cells): {} node coordinates given, {} expected",
                                 name_, ni(), nj(), nk(), nodes.size(), expected));
  std::size_t q = 0;
  for (int k = 0; k <= nk(); ++k)
    for (int j = 0; j <= nj(); ++j)
      for (int i = 0; i <= ni(); ++i, ++q) {
        if (!nodes[q].allFinite())
          throw InputError(
              fmt::format("block '{}': node ({}, {}, {}) has a non-finite coordinate ({}, {}, {})", name_, i,
                          j, k, nodes[q].x(), nodes[q].y(), nodes[q].z()));
        node(i, j, k) = nodes[q];
      }
}

std::vector<Vec3> StructuredBlock::real_nodes() const {
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(ni() + 1) * static_cast<std::size_t>(nj() + 1) *
              static_cast<std::size_t>(nk() + 1));
  for (int k = 0; k <= nk(); ++k)
    for (int j = 0; j <= nj(); ++j)
      for (int i = 0; i <= ni(); ++i) out.push_back(node(i, j, k));
  return out;
}

std::array<Vec3, 4> StructuredBlock::face_nodes(int d, int i, int j, int k) const {
  // Cyclic tangential order (d+1, d+2) so that S points towards +d.
  const std::array<int, 3> p{i, j, k};
  const auto ea = unit((d + 1) % 3);
  const auto eb = unit((d + 2) % 3);
  const auto at = [&](const std::array<int, 3>& q) -> const Vec3& {
    return nodes_[static_cast<std::size_t>(layout_.index(q))];
  };
  return {at(p), at(add(p, ea)), at(add(add(p, ea), eb)), at(add(p, eb))};
}

void StructuredBlock::fill_face_ghost_nodes(const std::array<bool, 6>& skip) {
  const auto at = [&](const std::array<int, 3>& q) -> Vec3& {
    return nodes_[static_cast<std::size_t>(layout_.index(q))];
  };
  for (Face f : kAllFaces) {
    if (skip[static_cast<std::size_t>(f)]) continue;
    const int d = face_direction(f);
    const auto t = tangential_directions(f);
    const int n = layout_.n(d);
    const int b = face_is_max(f) ? n : 0;
    const int s = face_is_max(f) ? 1 : -1;
    const int n0 = layout_.n(t[0]);
    const int n1 = layout_.n(t[1]);
    for (int q1 = 0; q1 <= n1; ++q1)
      for (int q0 = 0; q0 <= n0; ++q0) {
        std::array<int, 3> p{};
        p[static_cast<std::size_t>(d)] = b;
        p[static_cast<std::size_t>(t[0])] = q0;
        p[static_cast<std::size_t>(t[1])] = q1;
        const Vec3 x0 = at(p);
        // Normal of the boundary at this node: sum of the adjacent boundary face vectors.
        Vec3 normal = Vec3::Zero();
        double ref = 0.0;
        for (int c1 = q1 - 1; c1 <= q1; ++c1)
          for (int c0 = q0 - 1; c0 <= q0; ++c0) {
            if (c0 < 0 || c1 < 0 || c0 >= n0 || c1 >= n1) continue;
            std::array<int, 3> fc = p;
            fc[static_cast<std::size_t>(t[0])] = c0;
            fc[static_cast<std::size_t>(t[1])] = c1;
            const auto fn = face_nodes(d, fc[0], fc[1], fc[2]);
            normal += quad_vector(fn[0], fn[1], fn[2], fn[3]);
            ref += 0.5 * (fn[2] - fn[0]).norm() * (fn[3] - fn[1]).norm();
          }
        // A normal shorter than 1e-10 of the faces' size is round-off of a collapsed face.
        const bool mirror = normal.norm() > 1e-10 * ref;
        const Vec3 nhat = mirror ? Vec3(normal.normalized()) : Vec3::Zero();
        for (int m = 1; m <= kGhost; ++m) {
          std::array<int, 3> g = p;
          g[static_cast<std::size_t>(d)] = b + s * m;
          if (m <= n) {
            std::array<int, 3> in = p;
            in[static_cast<std::size_t>(d)] = b - s * m;
            const Vec3 xi = at(in);
            at(g) = mirror ? Vec3(xi - 2.0 * (xi - x0).dot(nhat) * nhat) : Vec3(2.0 * x0 - xi);
          } else {
            std::array<int, 3> g1 = p, g2 = p;
            g1[static_cast<std::size_t>(d)] = b + s * (m - 1);
            g2[static_cast<std::size_t>(d)] = b + s * (m - 2);
            at(g) = 2.0 * at(g1) - at(g2);
          }
        }
      }
  }
}

void StructuredBlock::fill_edge_ghost_nodes() {
  const auto n = layout_.counts();
  const auto at = [&](const std::array<int, 3>& q) -> Vec3& {
    return nodes_[static_cast<std::size_t>(layout_.index(q))];
  };
  for (int pass = 2; pass <= 3; ++pass) {
    for (int k = -kGhost; k <= n[2] + kGhost; ++k)
      for (int j = -kGhost; j <= n[1] + kGhost; ++j)
        for (int i = -kGhost; i <= n[0] + kGhost; ++i) {
          const std::array<int, 3> p{i, j, k};
          int count = 0, last = -1;
          for (int d = 0; d < 3; ++d)
            if (p[static_cast<std::size_t>(d)] < 0 ||
                p[static_cast<std::size_t>(d)] > n[static_cast<std::size_t>(d)]) {
              ++count;
              last = d;
            }
          if (count != pass) continue;
          // Extrapolate along the last outside direction from nodes outside one face fewer.
          const auto ud = static_cast<std::size_t>(last);
          const int b = p[ud] < 0 ? 0 : n[ud];
          const int s = p[ud] < 0 ? -1 : 1;
          const int m = std::abs(p[ud] - b);
          std::array<int, 3> pb = p, pi = p;
          pb[ud] = b;
          if (m <= n[ud]) {
            pi[ud] = b - s * m;
            at(p) = 2.0 * at(pb) - at(pi);
          } else {
            pi[ud] = b - s;
            at(p) = at(pb) + static_cast<double>(m) * (at(pb) - at(pi));
          }
        }
  }
}

Vec3 StructuredBlock::face_centre(int d, int i, int j, int k) const {
  const auto q = face_nodes(d, i, j, k);
  return quad_centre(q[0], q[1], q[2], q[3]);
}

void StructuredBlock::compute_metrics() {
  const std::size_t size = layout_.size();
  const auto n = layout_.counts();
  for (std::size_t d = 0; d < 3; ++d) {
    face_vector_[d].assign(size, Vec3::Zero());
    if (!swept_volume_[d].empty() && swept_volume_[d].size() != size) swept_volume_[d].assign(size, 0.0);
  }
  volume_.assign(size, 0.0);
  centre_.assign(size, Vec3::Zero());

  // Small blocks run serially (the threshold of parallel_worthwhile, flow_field.hpp): a
  // moving grid recomputes the metrics every step, where fork/join would dominate.
  for (int d = 0; d < 3; ++d) {
    std::array<int, 3> hi{n[0] + kGhost - 1, n[1] + kGhost - 1, n[2] + kGhost - 1};
    hi[static_cast<std::size_t>(d)] += 1;
    auto& fv = face_vector_[static_cast<std::size_t>(d)];
    // geometry arithmetic only: nothing in this loop can throw (the checks follow, serially)
#pragma omp parallel for schedule(static) if (layout_.cell_count() >= 16384)
    for (int k = -kGhost; k <= hi[2]; ++k)
      for (int j = -kGhost; j <= hi[1]; ++j)
        for (int i = -kGhost; i <= hi[0]; ++i) {
          const auto q = face_nodes(d, i, j, k);
          fv[idx(i, j, k)] = quad_vector(q[0], q[1], q[2], q[3]);
        }
  }

  std::vector<double> h2cell(
      size, 0.0);  // squared longest edge, for the checks below
                   // geometry arithmetic only: nothing in this loop can throw (the checks follow, serially)
#pragma omp parallel for schedule(static) if (layout_.cell_count() >= 16384)
  for (int k = -kGhost; k < n[2] + kGhost; ++k)
    for (int j = -kGhost; j < n[1] + kGhost; ++j)
      for (int i = -kGhost; i < n[0] + kGhost; ++i) {
        const std::size_t c = idx(i, j, k);
        const Vec3 o = nodes_[c];
        // Divergence theorem V = ⅓ Σ_f x̄_f · S_f (outward), x̄_f the node average of the
        // face: exact for the trilinear hexahedron (the correction ∫ x·n dA − x̄·S of a
        // bilinear face is a sum of triple products with a repeated vector, i.e. zero).
        // Taken about the cell's first node to avoid cancellation far from the origin.
        double v = 0.0;
        for (int d = 0; d < 3; ++d) {
          const auto lo = face_nodes(d, i, j, k);
          std::array<int, 3> up{i, j, k};
          up[static_cast<std::size_t>(d)] += 1;
          const auto hi = face_nodes(d, up[0], up[1], up[2]);
          const Vec3 xlo = 0.25 * ((lo[0] - o) + (lo[1] - o) + (lo[2] - o) + (lo[3] - o));
          const Vec3 xhi = 0.25 * ((hi[0] - o) + (hi[1] - o) + (hi[2] - o) + (hi[3] - o));
          const auto& fv = face_vector_[static_cast<std::size_t>(d)];
          v += xhi.dot(fv[idx(up[0], up[1], up[2])]) - xlo.dot(fv[c]);
        }
        v /= 3.0;
        Vec3 centre = Vec3::Zero();
        double h2 = 0.0;
        for (int dk = 0; dk <= 1; ++dk)
          for (int dj = 0; dj <= 1; ++dj)
            for (int di = 0; di <= 1; ++di) {
              const Vec3& x = node(i + di, j + dj, k + dk);
              centre += x;
              if (di == 0) h2 = std::max(h2, (node(i + 1, j + dj, k + dk) - x).squaredNorm());
              if (dj == 0) h2 = std::max(h2, (node(i + di, j + 1, k + dk) - x).squaredNorm());
              if (dk == 0) h2 = std::max(h2, (node(i + di, j + dj, k + 1) - x).squaredNorm());
            }
        volume_[c] = v;
        centre_[c] = centre / 8.0;
        h2cell[c] = h2;
      }

  // Checks (serial: errors cannot leave a parallel region).
  ghost_inverted_ = 0;
  std::array<int, 3> first_ghost{0, 0, 0};
  for (int k = -kGhost; k < n[2] + kGhost; ++k)
    for (int j = -kGhost; j < n[1] + kGhost; ++j)
      for (int i = -kGhost; i < n[0] + kGhost; ++i) {
        const std::size_t c = idx(i, j, k);
        const double v = volume_[c];
        const double h2 = h2cell[c];
        const Vec3& o = nodes_[c];
        if (!std::isfinite(v))
          throw NumericalError(
              fmt::format("block '{}': cell ({}, {}, {}) has a non-finite volume", name_, i, j, k));
        // Relative threshold: a volume below 1e-12 h³ is zero to round-off (the terms of
        // the sum are O(h³) and carry ~1e-16 relative error each).
        const bool bad = !(v > 1e-12 * h2 * std::sqrt(h2));
        if (!bad) continue;
        if (is_real_cell(i, j, k))
          throw InputError(fmt::format(
              "block '{}': cell ({}, {}, {}) has volume {:.6g} <= 0 (inverted or collapsed cell; nodes from "
              "({:.6g}, {:.6g}, {:.6g}))",
              name_, i, j, k, v, o.x(), o.y(), o.z()));
        // Ghost cells: only those outside exactly one face, next to a boundary face of
        // non-zero area, are counted. Edge/corner ghosts are extrapolated twice and may
        // fold on strongly sheared grids; across a collapsed face (an axis) continuing
        // the grid lines mirrors the cells, so negative volumes there are expected.
        const std::array<int, 3> p{i, j, k};
        int outside = 0, dir = -1;
        for (int d = 0; d < 3; ++d)
          if (p[static_cast<std::size_t>(d)] < 0 ||
              p[static_cast<std::size_t>(d)] >= n[static_cast<std::size_t>(d)]) {
            ++outside;
            dir = d;
          }
        if (outside != 1) continue;
        std::array<int, 3> bf = p;
        const auto ud = static_cast<std::size_t>(dir);
        bf[ud] = p[ud] < 0 ? 0 : n[ud];
        if (!(face_vector_[ud][idx(bf[0], bf[1], bf[2])].norm() > 1e-12 * h2)) continue;
        if (ghost_inverted_++ == 0) first_ghost = {i, j, k};
      }
  if (ghost_inverted_ > 0)
    log::warn(
        "block '{}': {} ghost cell(s) next to a boundary face with volume <= 0 (first ({}, {}, {})); the "
        "boundary is too curved or kinked there for mirrored ghost cells",
        name_, ghost_inverted_, first_ghost[0], first_ghost[1], first_ghost[2]);
}

}  // namespace fsi::fluid
