#include "io/surface_mesher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace fsi::io {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_count(const char* gen, const char* name, int n, int min = 1) {
  if (n < min) throw InputError(fmt::format("{}: {} = {}: must be an integer >= {}", gen, name, n, min));
}
void check_positive(const char* gen, const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(fmt::format("{}: {} = {}: must be a finite number > 0", gen, name, v));
}
void check_finite(const char* gen, const char* name, double v) {
  if (!std::isfinite(v)) throw InputError(fmt::format("{}: {} = {}: must be a finite number", gen, name, v));
}

const char* diagonal_name(Diagonal d) {
  switch (d) {
    case Diagonal::right:
      return "right";
    case Diagonal::left:
      return "left";
    case Diagonal::cross:
      return "cross";
  }
  return "?";
}

/// Names of the groups of a parameter grid: edges u = u_min, u = u_max,
/// v = v_min, v = v_max; corners (u_min, v_min), (u_max, v_min), (u_min, v_max), (u_max, v_max).
struct GridNames {
  std::string u_min, u_max, v_min, v_max;
  std::string c00, c10, c01, c11;
};

/// Structured grid of nu x nv cells mapped by `x(i, j)`; node (i, j) has index i + j (nu + 1).
TriMesh grid(int nu, int nv, Diagonal diag, const std::function<Vec3(int, int)>& x, const GridNames& g,
             std::string source) {
  // Node and triangle indices are int: refuse counts they cannot hold before
  // allocating (64-bit products cannot overflow for int factors).
  const auto nodes = static_cast<std::int64_t>(nu + 1) * (nv + 1);
  const auto triangles = 2 * static_cast<std::int64_t>(nu) * nv;
  if (std::max(nodes, triangles) > std::numeric_limits<int>::max())
    throw InputError(fmt::format("{}: {} x {} cells give {} nodes and {} triangles; at most {} are supported",
                                 source, nu, nv, nodes, triangles, std::numeric_limits<int>::max()));
  TriMesh m;
  m.source = std::move(source);
  const auto id = [nu](int i, int j) { return i + j * (nu + 1); };
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      m.nodes.push_back(x(i, j));
      m.node_tags.push_back(id(i, j) + 1);
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const bool right = diag == Diagonal::right || (diag == Diagonal::cross && (i + j) % 2 == 0);
      if (right) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  auto edge = [&](const std::string& name, bool along_u, int fixed) {
    auto& e = m.edge_groups[name];
    auto& n = m.node_groups[name];
    const int count = along_u ? nu : nv;
    for (int k = 0; k < count; ++k) {
      if (along_u)
        e.push_back({id(k, fixed), id(k + 1, fixed)});
      else
        e.push_back({id(fixed, k), id(fixed, k + 1)});
    }
    for (int k = 0; k <= count; ++k) n.push_back(along_u ? id(k, fixed) : id(fixed, k));
    std::sort(n.begin(), n.end());
  };
  edge(g.u_min, false, 0);
  edge(g.u_max, false, nu);
  edge(g.v_min, true, 0);
  edge(g.v_max, true, nv);
  m.node_groups[g.c00] = {id(0, 0)};
  m.node_groups[g.c10] = {id(nu, 0)};
  m.node_groups[g.c01] = {id(0, nv)};
  m.node_groups[g.c11] = {id(nu, nv)};
  auto& all = m.node_groups["all"];
  for (int k = 0; k < static_cast<int>(m.nodes.size()); ++k) all.push_back(k);
  auto& surf = m.element_groups["surface"];
  for (int k = 0; k < static_cast<int>(m.triangles.size()); ++k) surf.push_back(k);
  m.node_groups["surface"] = all;  // every element group has the node group of its nodes (as read_gmsh gives)
  return m;
}

}  // namespace

Diagonal parse_diagonal(const std::string& name) {
  if (name == "right") return Diagonal::right;
  if (name == "left") return Diagonal::left;
  if (name == "cross") return Diagonal::cross;
  throw InputError(fmt::format("diagonal = '{}': unknown pattern; allowed: right, left, cross", name));
}

TriMesh make_plate(const PlateParams& p) {
  const char* gen = "plate mesh";
  check_positive(gen, "lx", p.lx);
  check_positive(gen, "ly", p.ly);
  check_count(gen, "nx", p.nx);
  check_count(gen, "ny", p.ny);
  const auto x = [&](int i, int j) { return Vec3(p.lx * i / p.nx, p.ly * j / p.ny, 0.0); };
  return grid(p.nx, p.ny, p.diagonal, x,
              {"xmin", "xmax", "ymin", "ymax", "corner_00", "corner_10", "corner_01", "corner_11"},
              fmt::format("plate lx={} ly={} nx={} ny={} diagonal={}", p.lx, p.ly, p.nx, p.ny,
                          diagonal_name(p.diagonal)));
}

TriMesh make_cylinder_panel(const CylinderParams& p) {
  const char* gen = "cylinder mesh";
  check_positive(gen, "radius", p.radius);
  check_positive(gen, "length", p.length);
  check_finite(gen, "axial_start", p.axial_start);
  check_finite(gen, "theta_min", p.theta_min_deg);
  check_finite(gen, "theta_max", p.theta_max_deg);
  const double span = p.theta_max_deg - p.theta_min_deg;
  if (!(span > 0.0) || span > 360.0)
    throw InputError(
        fmt::format("{}: theta_min = {}, theta_max = {} (degrees): need theta_min < theta_max <= "
                    "theta_min + 360",
                    gen, p.theta_min_deg, p.theta_max_deg));
  check_count(gen, "n_axial", p.n_axial);
  check_count(gen, "n_circ", p.n_circ);
  int a = 0;
  if (p.axis == 'x')
    a = 0;
  else if (p.axis == 'y')
    a = 1;
  else if (p.axis == 'z')
    a = 2;
  else
    throw InputError(fmt::format("{}: axis = '{}': allowed: x, y, z", gen, p.axis));
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  // u = theta, v = s: x_theta x x_s points away from the axis.
  const auto x = [&](int i, int j) {
    const double th = (p.theta_min_deg + span * i / p.n_circ) * kDeg;
    Vec3 r = Vec3::Zero();
    r[a] = p.axial_start + p.length * j / p.n_axial;
    r[b] = p.radius * std::cos(th);
    r[c] = p.radius * std::sin(th);
    return r;
  };
  return grid(p.n_circ, p.n_axial, p.diagonal, x,
              {"theta_min", "theta_max", "axial_min", "axial_max", "corner_00", "corner_10", "corner_01",
               "corner_11"},
              fmt::format("cylinder radius={} length={} axial_start={} theta={}..{} deg n_axial={} n_circ={} "
                          "axis={} diagonal={}",
                          p.radius, p.length, p.axial_start, p.theta_min_deg, p.theta_max_deg, p.n_axial,
                          p.n_circ, p.axis, diagonal_name(p.diagonal)));
}

TriMesh make_spherical_cap(const SphereParams& p) {
  const char* gen = "spherical cap mesh";
  check_positive(gen, "radius", p.radius);
  check_finite(gen, "lambda_min", p.lambda_min_deg);
  check_finite(gen, "lambda_max", p.lambda_max_deg);
  if (!(p.hole_deg > 0.0) || !(p.hole_deg < p.polar_max_deg) || !(p.polar_max_deg < 180.0))
    throw InputError(
        fmt::format("{}: hole = {}, polar_max = {} (degrees): need 0 < hole < polar_max < 180 (a "
                    "pole, hole = 0, would give degenerate triangles)",
                    gen, p.hole_deg, p.polar_max_deg));
  const double span = p.lambda_max_deg - p.lambda_min_deg;
  if (!(span > 0.0) || span > 360.0)
    throw InputError(
        fmt::format("{}: lambda_min = {}, lambda_max = {} (degrees): need lambda_min < lambda_max <= "
                    "lambda_min + 360",
                    gen, p.lambda_min_deg, p.lambda_max_deg));
  check_count(gen, "n_polar", p.n_polar);
  check_count(gen, "n_azimuth", p.n_azimuth);
  // u = phi, v = lambda: x_phi x x_lambda points outward.
  const auto x = [&](int i, int j) {
    const double ph = (p.hole_deg + (p.polar_max_deg - p.hole_deg) * i / p.n_polar) * kDeg;
    const double la = (p.lambda_min_deg + span * j / p.n_azimuth) * kDeg;
    return Vec3(p.radius * std::sin(ph) * std::cos(la), p.radius * std::sin(ph) * std::sin(la),
                p.radius * std::cos(ph));
  };
  return grid(p.n_polar, p.n_azimuth, p.diagonal, x,
              {"hole", "equator", "meridian_0", "meridian_1", "hole_0", "equator_0", "hole_1", "equator_1"},
              fmt::format("spherical cap radius={} phi={}..{} deg lambda={}..{} deg n_polar={} n_azimuth={} "
                          "diagonal={}",
                          p.radius, p.hole_deg, p.polar_max_deg, p.lambda_min_deg, p.lambda_max_deg,
                          p.n_polar, p.n_azimuth, diagonal_name(p.diagonal)));
}

TriMesh make_slit_annulus(const AnnulusParams& p) {
  const char* gen = "slit annulus mesh";
  check_positive(gen, "inner_radius", p.inner_radius);
  check_positive(gen, "outer_radius", p.outer_radius);
  if (!(p.outer_radius > p.inner_radius))
    throw InputError(fmt::format("{}: inner_radius = {}, outer_radius = {}: need inner_radius < outer_radius",
                                 gen, p.inner_radius, p.outer_radius));
  check_count(gen, "n_radial", p.n_radial);
  check_count(gen, "n_circ", p.n_circ, 3);  // fewer cells than 3 around the circle cannot close it
  // u = r, v = theta: x_r x x_theta = r e_z.
  const auto x = [&](int i, int j) {
    const double r = p.inner_radius + (p.outer_radius - p.inner_radius) * i / p.n_radial;
    const double th = 2.0 * std::numbers::pi * j / p.n_circ;
    return Vec3(r * std::cos(th), r * std::sin(th), 0.0);
  };
  TriMesh m = grid(
      p.n_radial, p.n_circ, p.diagonal, x,
      {"inner", "outer", "slit_0", "slit_1", "slit_0_inner", "slit_0_outer", "slit_1_inner", "slit_1_outer"},
      fmt::format("slit annulus inner_radius={} outer_radius={} n_radial={} n_circ={} diagonal={}",
                  p.inner_radius, p.outer_radius, p.n_radial, p.n_circ, diagonal_name(p.diagonal)));
  // theta = 360 deg: put the slit face exactly on the x axis (sin(2 pi) is not 0 in floating point).
  for (int i = 0; i <= p.n_radial; ++i) m.nodes[i + p.n_circ * (p.n_radial + 1)].y() = 0.0;
  return m;
}

}  // namespace fsi::io
