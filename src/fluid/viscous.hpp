#pragma once
// Viscous flux and face gradients by the gradient theorem on an auxiliary cell
// (seed §2.1, eq. 2: F_v = (0, τ_xi, τ_yi, τ_zi, τ_ij v_j + q); "By applying
// the gradient theorem over an auxiliary cell, the spatial derivatives ... are
// obtained at the cell interfaces ... equivalent to the second-order central
// difference method on a regular grid").
//
// Newtonian stress with Stokes' hypothesis, τ = μ(∇u + ∇uᵀ − ⅔(∇·u)I);
// Fourier heat flux q = k∇T (the energy gained by conduction), k = μc_p/Pr.
//
// Auxiliary cell of the face between cells L and R (neighbours across the
// face in grid direction d; t1, t2 the two other grid directions). Its
// vertices: for each of the face's 4 corner nodes, the midpoint of the
// d-direction grid edge of L (d−) and of R (d+) through that node, so the
// aux cell spans centre(L) to centre(R) across the face and one cell width
// along t1, t2. Its face values (order d−, d+, t1−, t1+, t2−, t2+):
//   d−: Q_L, d+: Q_R,
//   t1±: ¼(Q_L + Q_R + Q_{L,t1±} + Q_{R,t1±})  (the 4 cells around that edge),
//   t2±: likewise with the t2 neighbours.
// On a uniform Cartesian grid (spacing h) this gives ∂φ/∂x_d = (φ_R − φ_L)/h
// and ∂φ/∂x_t = ½[(φ_{L,t+} − φ_{L,t−}) + (φ_{R,t+} − φ_{R,t−})]/(2h):
// second-order central differences.

#include <array>

#include "core/types.hpp"
#include "fluid/gas.hpp"

namespace fsi::fluid {

using Grad5 = Eigen::Matrix<double, 5, 3>;  ///< G(k, j) = ∂Q_k/∂x_j

/// The NumericalError of viscous_flux for a non-finite flux (out of line).
[[noreturn]] void throw_non_finite_viscous_flux();

/// F_v·S = (0, τS, u·τS + k∇T·S), seed eq. 2, with τ = μ(∇u + ∇uᵀ − ⅔(∇·u)I) (Stokes),
/// grad_u(i, j) = ∂u_i/∂x_j. `u` the face velocity. Inline, with τS
/// formed directly as μ(GS + GᵀS − ⅔ tr(G) S) (the residual calls it once per face and
/// product; test_viscous checks it against τ written out component by component).
inline Vec5 viscous_flux(const Vec3& u, const Mat3& grad_u, const Vec3& grad_t, const Vec3& s,
                         const IdealGas& gas) {
  const Vec3 ts = gas.viscosity * (grad_u * s + grad_u.transpose() * s - ((2.0 / 3.0) * grad_u.trace()) * s);
  Vec5 f;
  f[0] = 0.0;
  f.segment<3>(1) = ts;
  f[4] = u.dot(ts) + gas.conductivity() * grad_t.dot(s);
  if (!f.allFinite()) [[unlikely]]
    throw_non_finite_viscous_flux();
  return f;
}
/// Same, from a gradient of Q (rows u, v, w, T used) and a face state q.
Vec5 viscous_flux(const Vec5& q_face, const Grad5& grad_q, const Vec3& s, const IdealGas& gas);

/// Hexahedron with vertices v[a + 2b + 4c], (a, b, c) ∈ {0, 1}³ along
/// (d, t1, t2), right-handed. Faces (d−, d+, t1−, t1+, t2−, t2+) with outward
/// area vectors S_f = ½ d₁ × d₂ (diagonals; exact for bilinear faces and
/// Σ S_f = 0), centres x̄_f the vertex averages, V = ⅓ Σ x̄_f·S_f.
struct HexahedronGeometry {
  std::array<Vec3, 6> face_areas;
  std::array<Vec3, 6> face_centres;
  double volume = 0.0;
};
/// Throws NumericalError if the volume is not positive (inverted cell).
HexahedronGeometry hexahedron_geometry(const std::array<Vec3, 8>& vertices);

/// Vertices of the auxiliary cell: face_nodes[a + 2b] the face's corners
/// along (t1, t2); left_nodes / right_nodes the nodes of L / R opposite to
/// them (the far ends of the d-direction edges through each corner).
std::array<Vec3, 8> auxiliary_cell_vertices(const std::array<Vec3, 4>& face_nodes,
                                            const std::array<Vec3, 4>& left_nodes,
                                            const std::array<Vec3, 4>& right_nodes);

/// Cell values needed by the auxiliary cell.
struct AuxiliaryStencil {
  Vec5 left;                     ///< Q_L
  Vec5 right;                    ///< Q_R
  std::array<Vec5, 2> left_t1;   ///< Q of L's (t1−, t1+) neighbours
  std::array<Vec5, 2> right_t1;  ///< Q of R's (t1−, t1+) neighbours
  std::array<Vec5, 2> left_t2;   ///< Q of L's (t2−, t2+) neighbours
  std::array<Vec5, 2> right_t2;  ///< Q of R's (t2−, t2+) neighbours
};
/// Face values of the auxiliary cell (see the header comment).
std::array<Vec5, 6> auxiliary_cell_face_values(const AuxiliaryStencil& stencil);

/// The same ten cells by pointer (each to the 5 values of a cell's Q), for the residual's
/// face loop, which reads them in place instead of copying them into an AuxiliaryStencil.
struct AuxiliaryStencilView {
  const double* left;
  const double* right;
  std::array<const double*, 2> left_t1, right_t1, left_t2, right_t2;
};

/// Rows u, v, w, T of Σ_f φ_f w_fᵀ, φ_f the auxiliary cell's face values
/// (auxiliary_cell_face_values) and w_f the weight vector of face f (order d−, d+, t1−,
/// t1+, t2−, t2+): the face gradient of the velocity and the temperature,
/// G(i, j) = ∂(u, v, w, T)_i/∂x_j, which is all the viscous flux needs. Summed as
/// Σ_f (φ_f − φ_L) w_fᵀ, equal to it since Σ_f w_f = M⁻¹ Σ_f S_f = 0 (closed cell): a
/// uniform field gives exactly zero whatever the weights' rounding (the residual stores
/// them in float, Residual::build_gradient_weights), and the d− face (φ_L − φ_L = 0) needs
/// no weight: `weights` holds the 15 values w_{d+}, w_{t1−}, w_{t1+}, w_{t2−}, w_{t2+}. Equal to those rows
/// of the Grad5 sum over auxiliary_cell_face_values up to rounding (test_viscous); it forms neither the face
/// values nor the pressure row, and it keeps the 4 × 3 sum in registers (the 5 × 3 Grad5 sum was spilled with
/// overlapping stores: a store-forwarding stall per term, a third of the residual's face loop in perf on the
/// wing).
template <typename Weight>
inline Eigen::Matrix<double, 4, 3> auxiliary_cell_velocity_temperature_gradient(
    const AuxiliaryStencilView& st, const Weight* weights) {
  using V4 = Eigen::Vector4d;
  const auto ut = [](const double* q) { return Eigen::Map<const V4>(q + kU); };  // (u, v, w, T): kU … kT
  const V4 l = ut(st.left);
  const V4 dr = ut(st.right) - l;
  // φ_f − φ_L for f = d+, t1−, t1+, t2−, t2+ (d−: zero)
  const std::array<V4, 5> d{dr, 0.25 * (dr + (ut(st.left_t1[0]) - l) + (ut(st.right_t1[0]) - l)),
                            0.25 * (dr + (ut(st.left_t1[1]) - l) + (ut(st.right_t1[1]) - l)),
                            0.25 * (dr + (ut(st.left_t2[0]) - l) + (ut(st.right_t2[0]) - l)),
                            0.25 * (dr + (ut(st.left_t2[1]) - l) + (ut(st.right_t2[1]) - l))};
  V4 gx = V4::Zero(), gy = V4::Zero(), gz = V4::Zero();
  for (std::size_t f = 0; f < 5; ++f) {
    const Weight* w = weights + 3 * f;
    gx += static_cast<double>(w[0]) * d[f];
    gy += static_cast<double>(w[1]) * d[f];
    gz += static_cast<double>(w[2]) * d[f];
  }
  Eigen::Matrix<double, 4, 3> g;
  g << gx, gy, gz;
  return g;
}

/// Gradient theorem: ∇φ ≈ (1/V) Σ_f φ_f S_f.
Grad5 green_gauss_gradient(const std::array<Vec3, 6>& face_areas, const std::array<Vec5, 6>& face_values,
                           double volume);
/// Linearity-preserving variant: solves (Σ_f S_f x̄_fᵀ) g = Σ_f φ_f S_f
/// per component, exact for linear φ sampled at x̄_f on any hexahedron; equal
/// to green_gauss_gradient when Σ_f S_f x̄_fᵀ = V I (parallelepipeds, so
/// uniform grids).
Grad5 green_gauss_gradient_linear_exact(const HexahedronGeometry& geometry,
                                        const std::array<Vec5, 6>& face_values);

}  // namespace fsi::fluid
