#pragma once
// The wing surface attached to the shell mid-plate (seed §2.2 and §4.1: "the
// 3D configuration is reduced to a 2D plate for the shell analysis"; loads
// "redefined to the force vector with respect to the intermediate plate").
//
// Attachment (once, on the undeformed geometry): every fluid-surface node x_f
// gets its foot point p on the mid-plate triangle mesh (the closest point;
// triangle and barycentric coordinates) and its offset d = x_f − p (along the
// plate normal where the foot lies inside the plate; towards the plate edge
// for surface nodes beyond it, e.g. the leading and trailing edges).
//
// Displacements (the choice, tested): the offset is a rigid fibre that turns
// with the plate,
//     u_f = u_p + (R(θ_p) − I) d,   u_p = Σ_a W_pa u_a,  θ_p = Σ_a W_pa θ_a,
// so the section stays a NACA0012 about the deformed plate instead of being
// sheared (u_f = u_p would translate the upper and lower surfaces alike and
// distort the section when the plate twists). W are the barycentric
// coordinates of the foot point (the shell's linear interpolation), or an RBF
// map from the plate nodes to the foot points (seed §2.2: "a radial basis
// function is used for interpolation between the unmatched meshes").
//
// Loads: the linearisation δu_f = W δu + δφ_p × (R d) (δφ spatial rotation
// increments, interpolated with W like θ) gives by transposition
//     F_a = Σ_p W_pa f_p,   M_a = Σ_p W_pa (R(θ_p) d_p) × f_p,
// i.e. forces and the moments of the (deformed) thickness offset as nodal
// moments on the shell's rotation DOFs: f_s = Hᵀ f_f for u_f = H u_s. At θ = 0
// this is exactly the transpose of the linear map u_f = W u − d × (W θ);
// for any θ the total force and the total moment about any point (deformed
// positions) equal the fluid's, because W reproduces linear fields.
//
// Plain arrays only (positions, triangles, per-node vectors): this unit knows
// neither structure/ nor fluid/.

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "coupling/rbf_interpolation.hpp"

namespace fsi::coupling {

enum class FootInterpolation { barycentric, rbf };

struct InterfaceMapOptions {
  FootInterpolation foot = FootInterpolation::barycentric;
  RbfOptions rbf;  // used when foot == rbf
};

struct Attachment {
  int triangle = -1;
  Vec3 barycentric = Vec3::Zero();  // of the foot point in its triangle
  Vec3 foot = Vec3::Zero();         // p, undeformed
  Vec3 offset = Vec3::Zero();       // d = x_f − p, undeformed
};

struct PlateLoads {
  std::vector<Vec3> force, moment;  // per plate node
};

/// Closest point of the triangle (a, b, c) to x, returned as barycentric
/// coordinates (Ericson 2005, Real-Time Collision Detection, §5.1.5).
Vec3 closest_point_barycentric(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);

class InterfaceMap {
 public:
  /// Throws InputError for an empty or non-finite set, a triangle index out of
  /// range or a degenerate triangle (naming it).
  InterfaceMap(std::span<const Vec3> plate_nodes, std::span<const std::array<int, 3>> triangles,
               std::span<const Vec3> surface_nodes, const InterfaceMapOptions& options = {});
  ~InterfaceMap();
  InterfaceMap(InterfaceMap&&) noexcept;

  int plate_node_count() const { return static_cast<int>(plate_.size()); }
  int surface_node_count() const { return static_cast<int>(attachments_.size()); }
  const std::vector<Attachment>& attachments() const { return attachments_; }

  /// u_f = u_p + (R(θ_p) − I) d for the plate displacements u and rotation vectors θ.
  std::vector<Vec3> surface_displacements(std::span<const Vec3> u, std::span<const Vec3> theta) const;
  /// The linearised map u_f = u_p + θ_p × d (small rotations).
  std::vector<Vec3> surface_displacements_linear(std::span<const Vec3> u, std::span<const Vec3> theta) const;
  /// Surface nodal forces → plate nodal forces and moments (the transpose of
  /// the displacement map linearised at θ; θ empty means θ = 0).
  PlateLoads plate_loads(std::span<const Vec3> surface_forces, std::span<const Vec3> theta = {}) const;

 private:
  MatX to_feet(std::span<const Vec3> nodal) const;  // n_surface × 3
  MatX from_feet(const MatX& foot_values) const;    // n_plate × 3 (Wᵀ)
  void check_size(std::size_t n, const char* what) const;
  std::vector<Vec3> displacements(std::span<const Vec3> u, std::span<const Vec3> theta, bool linear) const;

  std::vector<Vec3> plate_;
  std::vector<Attachment> attachments_;
  Eigen::SparseMatrix<double> w_;  // barycentric weights, n_surface × n_plate
  std::unique_ptr<RbfInterpolation> rbf_;
};

}  // namespace fsi::coupling
