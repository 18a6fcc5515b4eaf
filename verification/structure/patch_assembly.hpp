#pragma once
// Dense assembly of small element patches for the local-element tests (a few
// elements, so dense storage and a dense solve are simplest and exact enough).

#include <Eigen/Dense>
#include <array>
#include <random>
#include <vector>

namespace fsi::testing {

struct PatchMesh {
  std::vector<Eigen::Vector2d> nodes;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise
  std::vector<int> boundary;                  // nodes on the patch boundary
  std::array<Eigen::Vector2d, 3> corners(int e) const {
    const auto& t = triangles[e];
    return {nodes[t[0]], nodes[t[1]], nodes[t[2]]};
  }
};

/// One scalene, non-right-angled triangle in general position (counter-clockwise):
/// the single-element tests of the local elements use it so that no symmetry of
/// the geometry hides an error.
inline std::array<Eigen::Vector2d, 3> generic_triangle() {
  return {Eigen::Vector2d(0.1, -0.2), Eigen::Vector2d(1.3, 0.15), Eigen::Vector2d(0.45, 0.9)};
}

/// MacNeal & Harder (1985) distorted patch: 0.24 × 0.12 rectangle, four interior
/// nodes, its five quadrilaterals split into ten triangles.
inline PatchMesh macneal_harder_patch() {
  PatchMesh m;
  m.nodes = {{0.0, 0.0},   {0.24, 0.0},  {0.24, 0.12}, {0.0, 0.12},
             {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  const std::array<std::array<int, 4>, 5> quads = {
      {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  m.boundary = {0, 1, 2, 3};
  return m;
}

/// n × n units of a rectangle lx × ly, two triangles per unit with alternating
/// diagonals, interior nodes displaced at random by up to `jitter` of a unit.
inline PatchMesh jittered_grid(int n, double lx, double ly, double jitter, unsigned seed) {
  PatchMesh m;
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool edge = i == 0 || j == 0 || i == n || j == n;
      double x = lx * i / n, y = ly * j / n;
      if (!edge) {
        x += u(g) * lx / n;
        y += u(g) * ly / n;
      } else {
        m.boundary.push_back(j * (n + 1) + i);
      }
      m.nodes.emplace_back(x, y);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  return m;
}

/// Adds an element matrix (node-major, `ndof` DOFs per node) into a dense global matrix.
template <typename M>
void scatter(Eigen::MatrixXd& k, const std::array<int, 3>& tri, int ndof, const M& ke) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      k.block(tri[a] * ndof, tri[b] * ndof, ndof, ndof) += ke.block(a * ndof, b * ndof, ndof, ndof);
}

/// Gathers the element vector of a global node-major vector.
inline Eigen::VectorXd gather(const Eigen::VectorXd& x, const std::array<int, 3>& tri, int ndof) {
  Eigen::VectorXd xe(3 * ndof);
  for (int a = 0; a < 3; ++a) xe.segment(a * ndof, ndof) = x.segment(tri[a] * ndof, ndof);
  return xe;
}

/// Solves K x = f for the free DOFs with x = given on the `fixed` DOFs.
inline Eigen::VectorXd solve_prescribed(const Eigen::MatrixXd& k, const Eigen::VectorXd& f,
                                        const std::vector<int>& fixed, const Eigen::VectorXd& given) {
  const int n = static_cast<int>(k.rows());
  std::vector<char> is_fixed(n, 0);
  for (int i : fixed) is_fixed[i] = 1;
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (!is_fixed[i]) free.push_back(i);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int i : fixed) x(i) = given(i);
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd kff(nf, nf);
  Eigen::VectorXd rhs(nf);
  for (int a = 0; a < nf; ++a) {
    rhs(a) = f(free[a]);
    for (int i : fixed) rhs(a) -= k(free[a], i) * x(i);
    for (int b = 0; b < nf; ++b) kff(a, b) = k(free[a], free[b]);
  }
  const Eigen::VectorXd xf = kff.ldlt().solve(rhs);
  for (int a = 0; a < nf; ++a) x(free[a]) = xf(a);
  return x;
}

}  // namespace fsi::testing
