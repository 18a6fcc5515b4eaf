#include "fluid/viscous.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {

// seed eq. 2: F_v·S = (0, τ·S, (τ u + k∇T)·S).
void throw_non_finite_viscous_flux() {
  throw NumericalError("viscous_flux: non-finite flux");
}

Vec5 viscous_flux(const Vec5& q, const Grad5& g, const Vec3& s, const IdealGas& gas) {
  return viscous_flux(velocity(q), g.block<3, 3>(kU, 0), g.row(kT).transpose(), s, gas);
}

HexahedronGeometry hexahedron_geometry(const std::array<Vec3, 8>& v) {
  auto id = [](int a, int b, int c) { return a + 2 * b + 4 * c; };
  // Each face as a loop whose right-hand normal points outward.
  const int faces[6][4] = {{id(0, 0, 0), id(0, 0, 1), id(0, 1, 1), id(0, 1, 0)},
                           {id(1, 0, 0), id(1, 1, 0), id(1, 1, 1), id(1, 0, 1)},
                           {id(0, 0, 0), id(1, 0, 0), id(1, 0, 1), id(0, 0, 1)},
                           {id(0, 1, 0), id(0, 1, 1), id(1, 1, 1), id(1, 1, 0)},
                           {id(0, 0, 0), id(0, 1, 0), id(1, 1, 0), id(1, 0, 0)},
                           {id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)}};
  HexahedronGeometry h;
  h.volume = 0.0;
  for (int f = 0; f < 6; ++f) {
    const Vec3& a = v[faces[f][0]];
    const Vec3& b = v[faces[f][1]];
    const Vec3& c = v[faces[f][2]];
    const Vec3& d = v[faces[f][3]];
    h.face_areas[f] = 0.5 * (c - a).cross(d - b);
    h.face_centres[f] = 0.25 * (a + b + c + d);
    h.volume += h.face_centres[f].dot(h.face_areas[f]) / 3.0;
  }
  if (!std::isfinite(h.volume) || !(h.volume > 0.0))
    throw NumericalError(
        fmt::format("hexahedron_geometry: volume {} is not positive (inverted or degenerate cell "
                    "near ({}, {}, {}))",
                    h.volume, v[0][0], v[0][1], v[0][2]));
  return h;
}

std::array<Vec3, 8> auxiliary_cell_vertices(const std::array<Vec3, 4>& face, const std::array<Vec3, 4>& left,
                                            const std::array<Vec3, 4>& right) {
  std::array<Vec3, 8> x;
  for (int k = 0; k < 4; ++k) {
    x[2 * k] = 0.5 * (face[k] + left[k]);       // (a = 0, b, c) with k = b + 2c
    x[2 * k + 1] = 0.5 * (face[k] + right[k]);  // (a = 1, b, c)
  }
  return x;
}

std::array<Vec5, 6> auxiliary_cell_face_values(const AuxiliaryStencil& st) {
  const Vec5 lr = st.left + st.right;
  return {st.left,
          st.right,
          0.25 * (lr + st.left_t1[0] + st.right_t1[0]),
          0.25 * (lr + st.left_t1[1] + st.right_t1[1]),
          0.25 * (lr + st.left_t2[0] + st.right_t2[0]),
          0.25 * (lr + st.left_t2[1] + st.right_t2[1])};
}

// Gradient (Green-Gauss) theorem ∫_V ∇φ dV = ∮ φ dS on the auxiliary cell
// (seed §2.1).
Grad5 green_gauss_gradient(const std::array<Vec3, 6>& s, const std::array<Vec5, 6>& phi, double volume) {
  if (!std::isfinite(volume) || !(volume > 0.0))
    throw NumericalError(fmt::format("green_gauss_gradient: volume {} must be finite and > 0", volume));
  Grad5 g = Grad5::Zero();
  for (int f = 0; f < 6; ++f) g += phi[f] * s[f].transpose();
  return g / volume;
}

Grad5 green_gauss_gradient_linear_exact(const HexahedronGeometry& h, const std::array<Vec5, 6>& phi) {
  Mat3 m = Mat3::Zero();
  Grad5 rhs = Grad5::Zero();
  for (int f = 0; f < 6; ++f) {
    m += h.face_areas[f] * h.face_centres[f].transpose();
    rhs += phi[f] * h.face_areas[f].transpose();
  }
  // Row k of rhs is (Σ_f φ_fk S_f)ᵀ = (M g_k)ᵀ, so Gᵀ = M⁻¹ rhsᵀ.
  const Eigen::FullPivLU<Mat3> lu(m);
  if (!lu.isInvertible())
    throw NumericalError("green_gauss_gradient_linear_exact: degenerate auxiliary cell");
  const Grad5 g = lu.solve(rhs.transpose()).transpose();
  return g;
}

}  // namespace fsi::fluid
