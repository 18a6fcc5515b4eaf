// Surface meshers: areas of the curved surfaces converge to the exact areas at
// the rate of chordal (linear) interpolation, 2; every group holds exactly the
// nodes on its curve; triangles are consistently oriented (each interior edge
// is traversed once in each direction) and every normal points to the stated side.

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "io/surface_mesher.hpp"
#include "support/report.hpp"

namespace {

using fsi::Vec3;
using fsi::io::TriMesh;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Vec3 normal(const TriMesh& m, int e) {  // |n| = 2 * area
  const auto& t = m.triangles[e];
  return (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]);
}
Vec3 centroid(const TriMesh& m, int e) {
  const auto& t = m.triangles[e];
  return (m.nodes[t[0]] + m.nodes[t[1]] + m.nodes[t[2]]) / 3.0;
}
double area(const TriMesh& m) {
  double a = 0.0;
  for (int e = 0; e < static_cast<int>(m.triangles.size()); ++e) a += 0.5 * normal(m, e).norm();
  return a;
}

/// Topological check: every directed edge occurs at most once and, if its
/// reverse occurs too, the two triangles agree on orientation. Returns the
/// number of boundary edges (edges with one triangle).
int check_orientation(const TriMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int boundary = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " traversed " << n << " times the same way";
    if (!directed.count({e.second, e.first})) ++boundary;
  }
  return boundary;
}

/// Every triangle's normal has a positive component along `side(centroid)`;
/// returns the smallest cosine between the two.
double min_cos_to_side(const TriMesh& m, const std::function<Vec3(const Vec3&)>& side) {
  double c = 1.0;
  for (int e = 0; e < static_cast<int>(m.triangles.size()); ++e)
    c = std::min(c, normal(m, e).normalized().dot(side(centroid(m, e)).normalized()));
  return c;
}

/// Nodes for which `on(x)` holds.
std::vector<int> nodes_where(const TriMesh& m, const std::function<bool(const Vec3&)>& on) {
  std::vector<int> r;
  for (int i = 0; i < static_cast<int>(m.nodes.size()); ++i)
    if (on(m.nodes[i])) r.push_back(i);
  return r;
}

/// The edge group `name` is a connected chain whose nodes are the node group of that name.
void check_edge_group(const TriMesh& m, const std::string& name, std::size_t n_edges) {
  const auto& edges = m.edge_groups.at(name);
  ASSERT_EQ(edges.size(), n_edges) << name;
  std::set<int> nodes;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (k > 0) {
      EXPECT_EQ(edges[k][0], edges[k - 1][1]) << name << ": chain broken at edge " << k;
    }
    nodes.insert(edges[k].begin(), edges[k].end());
  }
  EXPECT_EQ(std::vector<int>(nodes.begin(), nodes.end()), m.node_groups.at(name)) << name;
}

/// Observed order of convergence from errors on meshes refined by 2.
double rate(double e_coarse, double e_fine) {
  return std::log2(e_coarse / e_fine);
}

// Tolerance for coordinates computed by sin/cos of a few radians times R: a few ulp of R.
constexpr double kGeomTol = 1e-13;

TEST(PlateMesher, CountsAreaGroupsAndOrientation) {
  for (const auto diag : {fsi::io::Diagonal::right, fsi::io::Diagonal::left, fsi::io::Diagonal::cross}) {
    fsi::io::PlateParams p;
    p.lx = 2.0;
    p.ly = 0.5;
    p.nx = 4;
    p.ny = 3;
    p.diagonal = diag;
    const TriMesh m = fsi::io::make_plate(p);
    EXPECT_EQ(m.nodes.size(), 20u);
    EXPECT_EQ(m.triangles.size(), 24u);
    EXPECT_NEAR(area(m), 1.0, 1e-14);  // flat: exact up to round-off of a sum of 24 terms
    EXPECT_EQ(check_orientation(m), 2 * (4 + 3));
    // Flat in z = 0: every normal is +z, so the cosine is 1 up to the round-off of a normalisation.
    EXPECT_GT(min_cos_to_side(m, [](const Vec3&) { return Vec3(0, 0, 1); }),
              1.0 - 1e-15);  // flat: see the plate
    const double L = 2.0, H = 0.5;
    EXPECT_EQ(m.node_groups.at("xmin"), nodes_where(m, [](const Vec3& x) { return x.x() == 0.0; }));
    EXPECT_EQ(m.node_groups.at("xmax"), nodes_where(m, [&](const Vec3& x) { return x.x() == L; }));
    EXPECT_EQ(m.node_groups.at("ymin"), nodes_where(m, [](const Vec3& x) { return x.y() == 0.0; }));
    EXPECT_EQ(m.node_groups.at("ymax"), nodes_where(m, [&](const Vec3& x) { return x.y() == H; }));
    for (const char* g : {"xmin", "xmax"}) check_edge_group(m, g, 3);
    for (const char* g : {"ymin", "ymax"}) check_edge_group(m, g, 4);
    EXPECT_EQ(m.nodes[m.node_groups.at("corner_00").at(0)], Vec3(0, 0, 0));
    EXPECT_EQ(m.nodes[m.node_groups.at("corner_10").at(0)], Vec3(L, 0, 0));
    EXPECT_EQ(m.nodes[m.node_groups.at("corner_01").at(0)], Vec3(0, H, 0));
    EXPECT_EQ(m.nodes[m.node_groups.at("corner_11").at(0)], Vec3(L, H, 0));
    EXPECT_EQ(m.node_groups.at("all").size(), m.nodes.size());
    EXPECT_EQ(m.element_groups.at("surface").size(), m.triangles.size());
  }
}

TEST(PlateMesher, DiagonalPatterns) {
  // Count the cell diagonals by direction: "/" joins nodes whose x and y both differ with the same sign.
  auto count = [](fsi::io::Diagonal d) {
    fsi::io::PlateParams p;
    p.nx = 4;
    p.ny = 4;
    p.diagonal = d;
    const TriMesh m = fsi::io::make_plate(p);
    std::set<std::pair<int, int>> right, left;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec3 d2 = m.nodes[t[(k + 1) % 3]] - m.nodes[t[k]];
        if (d2.x() != 0.0 && d2.y() != 0.0)
          (d2.x() * d2.y() > 0 ? right : left).insert(std::minmax(t[k], t[(k + 1) % 3]));
      }
    return std::pair<int, int>(right.size(), left.size());
  };
  EXPECT_EQ(count(fsi::io::Diagonal::right), std::make_pair(16, 0));
  EXPECT_EQ(count(fsi::io::Diagonal::left), std::make_pair(0, 16));
  EXPECT_EQ(count(fsi::io::Diagonal::cross), std::make_pair(8, 8));
}

TEST(CylinderMesher, AreaConvergesAtOrderTwo) {
  fsi::io::CylinderParams p;
  p.radius = 25.0;
  p.length = 50.0;
  p.theta_min_deg = -40.0;
  p.theta_max_deg = 40.0;
  p.axis = 'y';
  const double exact = p.radius * 80.0 * kDeg * p.length;
  std::vector<double> err;
  for (const int n : {4, 8, 16, 32}) {
    p.n_axial = n;
    p.n_circ = n;
    err.push_back(std::abs(area(fsi::io::make_cylinder_panel(p)) - exact) / exact);
  }
  const double r = rate(err[2], err[3]);
  // Chords of a circle: relative error dtheta^2 / 24 -> order 2; 0.05 allows the next term.
  EXPECT_TRUE(fsi::testing::report_at_least("mesher: cylinder panel area", "observed order", r, 1.95));
  // 32 cells over 80 deg: dtheta^2 / 24 = 8.1e-5; 1e-3 only guards against a wrong exact area.
  EXPECT_LT(err[3], 1e-3);
}

TEST(CylinderMesher, GroupsOrientationForEachAxis) {
  for (const char axis : {'x', 'y', 'z'}) {
    fsi::io::CylinderParams p;
    p.radius = 300.0;
    p.length = 300.0;
    p.axial_start = -100.0;
    p.theta_min_deg = 0.0;
    p.theta_max_deg = 90.0;
    p.n_axial = 5;
    p.n_circ = 7;
    p.axis = axis;
    const TriMesh m = fsi::io::make_cylinder_panel(p);
    const int a = axis - 'x', b = (a + 1) % 3, c = (a + 2) % 3;
    const double R = p.radius, tol = kGeomTol * R;
    auto radial = [&](const Vec3& x) {
      Vec3 r = x;
      r[a] = 0.0;
      return r;
    };
    for (const Vec3& x : m.nodes) EXPECT_NEAR(radial(x).norm(), R, tol);
    EXPECT_EQ(check_orientation(m), 2 * (5 + 7));
    EXPECT_GT(min_cos_to_side(m, radial), 0.99);  // outward; cos(half a cell angle) ~ 0.997
    EXPECT_EQ(m.node_groups.at("axial_min"), nodes_where(m, [&](const Vec3& x) { return x[a] == -100.0; }));
    EXPECT_EQ(m.node_groups.at("axial_max"), nodes_where(m, [&](const Vec3& x) { return x[a] == 200.0; }));
    EXPECT_EQ(m.node_groups.at("theta_min"), nodes_where(m, [&](const Vec3& x) {
                return std::abs(x[c]) <= tol;
              }));  // theta = 0: on the b axis
    EXPECT_EQ(m.node_groups.at("theta_max"), nodes_where(m, [&](const Vec3& x) {
                return std::abs(x[b]) <= tol;
              }));  // theta = 90: on the c axis
    check_edge_group(m, "axial_min", 7);
    check_edge_group(m, "theta_min", 5);
    const Vec3 c10 = m.nodes[m.node_groups.at("corner_10").at(0)];  // (theta_max, axial_start)
    EXPECT_NEAR(c10[a], -100.0, tol);
    EXPECT_NEAR(c10[c], R, tol);
  }
}

TEST(SphereMesher, AreaConvergesAtOrderTwo) {
  fsi::io::SphereParams p;  // Sze hemisphere quadrant: R = 10, 18 deg hole
  const double R = p.radius;
  const double exact = R * R * (kPi / 2.0) * (std::cos(18.0 * kDeg) - std::cos(90.0 * kDeg));
  std::vector<double> err;
  for (const int n : {4, 8, 16, 32}) {
    p.n_polar = n;
    p.n_azimuth = n;
    err.push_back(std::abs(area(fsi::io::make_spherical_cap(p)) - exact) / exact);
  }
  const double r = rate(err[2], err[3]);
  // Linear interpolation of a smooth surface: area error O(h^2); 0.05 allows the next term.
  EXPECT_TRUE(
      fsi::testing::report_at_least("mesher: hemisphere (18 deg hole) area", "observed order", r, 1.95));
}

TEST(SphereMesher, GroupsAndOrientation) {
  fsi::io::SphereParams p;
  p.n_polar = 6;
  p.n_azimuth = 5;
  const TriMesh m = fsi::io::make_spherical_cap(p);
  const double R = p.radius, tol = kGeomTol * R;
  for (const Vec3& x : m.nodes) EXPECT_NEAR(x.norm(), R, tol);
  EXPECT_EQ(check_orientation(m), 2 * (6 + 5));
  EXPECT_GT(min_cos_to_side(m, [](const Vec3& x) { return x; }), 0.99);  // outward
  EXPECT_EQ(m.node_groups.at("hole"),
            nodes_where(m, [&](const Vec3& x) { return std::abs(x.z() - R * std::cos(18 * kDeg)) <= tol; }));
  EXPECT_EQ(m.node_groups.at("equator"),
            nodes_where(m, [&](const Vec3& x) { return std::abs(x.z()) <= tol; }));
  EXPECT_EQ(m.node_groups.at("meridian_0"),
            nodes_where(m, [&](const Vec3& x) { return std::abs(x.y()) <= tol; }));
  EXPECT_EQ(m.node_groups.at("meridian_1"),
            nodes_where(m, [&](const Vec3& x) { return std::abs(x.x()) <= tol; }));
  check_edge_group(m, "hole", 5);
  check_edge_group(m, "meridian_0", 6);
  EXPECT_LT((m.nodes[m.node_groups.at("equator_0").at(0)] - Vec3(R, 0, 0)).norm(), tol);
  EXPECT_LT((m.nodes[m.node_groups.at("equator_1").at(0)] - Vec3(0, R, 0)).norm(), tol);
}

TEST(AnnulusMesher, AreaConvergesAtOrderTwo) {
  fsi::io::AnnulusParams p;  // Sze slit annular plate: 6 .. 10
  const double exact = kPi * (10.0 * 10.0 - 6.0 * 6.0);
  std::vector<double> err;
  for (const int n : {8, 16, 32, 64}) {
    p.n_radial = n / 4;
    p.n_circ = n;
    err.push_back(std::abs(area(fsi::io::make_slit_annulus(p)) - exact) / exact);
  }
  const double r = rate(err[2], err[3]);
  // Inscribed polygon: relative error (2 pi / n)^2 / 6 -> order 2; 0.05 allows the next term.
  EXPECT_TRUE(fsi::testing::report_at_least("mesher: slit annulus area", "observed order", r, 1.95));
}

TEST(AnnulusMesher, GroupsAndOrientation) {
  fsi::io::AnnulusParams p;
  p.n_radial = 3;
  p.n_circ = 12;
  const TriMesh m = fsi::io::make_slit_annulus(p);
  const double tol = kGeomTol * 10.0;
  EXPECT_EQ(m.nodes.size(), 4u * 13u);  // the slit faces have separate nodes
  // Boundary: inner and outer rims (12 each) and the two slit faces (3 each).
  EXPECT_EQ(check_orientation(m), 12 + 12 + 3 + 3);
  EXPECT_GT(min_cos_to_side(m, [](const Vec3&) { return Vec3(0, 0, 1); }),
            1.0 - 1e-15);  // flat: see the plate
  EXPECT_EQ(m.node_groups.at("inner"),
            nodes_where(m, [&](const Vec3& x) { return std::abs(x.norm() - 6.0) <= tol; }));
  EXPECT_EQ(m.node_groups.at("outer"),
            nodes_where(m, [&](const Vec3& x) { return std::abs(x.norm() - 10.0) <= tol; }));
  const auto on_slit = nodes_where(m, [](const Vec3& x) { return x.y() == 0.0 && x.x() > 0.0; });
  std::vector<int> both = m.node_groups.at("slit_0");
  both.insert(both.end(), m.node_groups.at("slit_1").begin(), m.node_groups.at("slit_1").end());
  std::sort(both.begin(), both.end());
  EXPECT_EQ(both, on_slit);  // the two faces together are the nodes on the slit, each once
  EXPECT_EQ(m.node_groups.at("slit_0").size(), 4u);
  EXPECT_EQ(m.node_groups.at("slit_1").size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)  // same positions, different nodes
    EXPECT_EQ(m.nodes[m.node_groups.at("slit_0")[k]], m.nodes[m.node_groups.at("slit_1")[k]]);
  // The triangles next to slit_0 lie at y > 0, those next to slit_1 at y < 0.
  for (int e = 0; e < static_cast<int>(m.triangles.size()); ++e) {
    const auto& t = m.triangles[e];
    const auto& s0 = m.node_groups.at("slit_0");
    const auto& s1 = m.node_groups.at("slit_1");
    for (const int k : t) {
      if (std::find(s0.begin(), s0.end(), k) != s0.end()) {
        EXPECT_GT(centroid(m, e).y(), 0.0);
      }
      if (std::find(s1.begin(), s1.end(), k) != s1.end()) {
        EXPECT_LT(centroid(m, e).y(), 0.0);
      }
    }
  }
  EXPECT_EQ(m.nodes[m.node_groups.at("slit_0_outer").at(0)], Vec3(10, 0, 0));
}

/// InputError whose message contains `what`.
void expect_input_error(const std::function<void()>& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no error for " << what;
  } catch (const fsi::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Mesher, RejectsBadParameters) {
  expect_input_error([] { fsi::io::make_plate({.lx = 1, .ly = 1, .nx = 0, .ny = 2}); }, "nx = 0");
  expect_input_error([] { fsi::io::make_plate({.lx = -1, .ly = 1, .nx = 2, .ny = 2}); }, "lx = -1");
  expect_input_error([] { fsi::io::make_plate({.lx = 1, .ly = 0, .nx = 2, .ny = 2}); }, "ly = 0");
  expect_input_error(
      [] {
        fsi::io::CylinderParams p;
        p.axis = 'w';
        fsi::io::make_cylinder_panel(p);
      },
      "axis = 'w'");
  expect_input_error(
      [] {
        fsi::io::CylinderParams p;
        p.radius = 0.0;
        fsi::io::make_cylinder_panel(p);
      },
      "radius = 0");
  expect_input_error(
      [] {
        fsi::io::CylinderParams p;
        p.n_circ = -3;
        fsi::io::make_cylinder_panel(p);
      },
      "n_circ = -3");
  expect_input_error(
      [] {
        fsi::io::CylinderParams p;
        p.theta_max_deg = p.theta_min_deg;
        fsi::io::make_cylinder_panel(p);
      },
      "theta_min < theta_max");
  expect_input_error(
      [] {
        fsi::io::SphereParams p;
        p.hole_deg = 0.0;
        fsi::io::make_spherical_cap(p);
      },
      "hole = 0");
  expect_input_error(
      [] {
        fsi::io::AnnulusParams p;
        p.inner_radius = 10.0;
        fsi::io::make_slit_annulus(p);
      },
      "inner_radius < outer_radius");
  expect_input_error(
      [] {
        fsi::io::AnnulusParams p;
        p.n_radial = 0;
        fsi::io::make_slit_annulus(p);
      },
      "n_radial = 0");
  expect_input_error([] { fsi::io::parse_diagonal("diagonal"); }, "allowed: right, left, cross");
}

}  // namespace

// Node and triangle indices are int: 100000 x 100000 cells (each count in range)
// give 1e10 nodes. Refused before any allocation (it ran into the index
// overflow and std::bad_alloc after taking gigabytes).
TEST(Mesher, RefusesMoreNodesThanIndicesHold) {
  expect_input_error([] { fsi::io::make_plate({.lx = 1, .ly = 1, .nx = 100000, .ny = 100000}); },
                     "10000200001 nodes");
  expect_input_error(
      [] {
        fsi::io::SphereParams p;
        p.n_polar = p.n_azimuth = 50000;
        fsi::io::make_spherical_cap(p);
      },
      "at most 2147483647");
}
