#pragma once
// Volume-grid deformation by radial basis functions (seed §2.1: "a radial
// basis function is employed" for the deforming fluid grid), after de Boer,
// van der Schoot & Bijl (2007, Comput. Struct. 85:784) with the greedy data
// reduction of Rendall & Allen (2008, Int. J. Numer. Meth. Eng. 74:1519;
// 2009, J. Comput. Phys. 228:6231):
//
//   x_new = c + Q (X + s(X) − c) + t,    s(X) = Σ_j α_j φ(|X − x_j| / R),
//
// the rigid part (rotation Q about c, translation t: e.g. the plunge) applied
// exactly to every node and only the elastic surface displacement d (in the
// body frame) interpolated. The centres x_j are surface points chosen
// greedily: start from the largest displacement, then repeatedly add the
// surface point of largest interpolation error until
//     max_i |s(x_i) − d_i| ≤ atol  or  ≤ rtol · max_i |d_i|.
// The kernel must be positive definite (Wendland C2 or Gaussian), so the
// centre system is factored by a Cholesky factor extended by one row per
// added centre (O(n²) each). The centres are kept for the next deformation
// and extended only when its error exceeds the tolerance. Cost of one volume
// update: O(N_volume · N_centres) (OpenMP over the volume nodes).
//
// Grid quality (minimum cell volume or Jacobian) is the caller's check on the
// returned positions: this unit knows no cells.

#include <span>
#include <vector>

#include "core/types.hpp"
#include "coupling/rbf_interpolation.hpp"

namespace fsi::coupling {

/// x ↦ centre + rotation (x − centre) + translation.
struct RigidMotion {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 centre = Vec3::Zero();
  Vec3 apply(const Vec3& x) const { return centre + rotation * (x - centre) + translation; }
};

struct MeshDeformationOptions {
  RbfKernel kernel = RbfKernel::wendland_c2;  // wendland_c2 or gaussian
  double radius = 1.0;                        // support radius / width, > 0
  double absolute_tolerance = 0.0;            // atol on the surface error (length)
  double relative_tolerance = 1e-3;           // rtol against max |d|
  int max_centres = 2000;                     // cap on the greedy selection
  /// InputError naming the option when out of range.
  void validate() const;
};

struct DeformationReport {
  int centres = 0;        // after this deformation
  int added_centres = 0;  // selected during this deformation
  double max_surface_error = 0.0, max_surface_displacement = 0.0;
  bool tolerance_met = true;  // false only when max_centres stopped the selection
};

class MeshDeformation {
 public:
  /// Undeformed surface points (the candidates for centres) and volume nodes.
  MeshDeformation(std::span<const Vec3> surface_points, std::span<const Vec3> volume_points,
                  const MeshDeformationOptions& options);

  /// New volume positions for the elastic surface displacement (body frame,
  /// one per surface point) followed by the rigid motion.
  std::vector<Vec3> deform(std::span<const Vec3> surface_displacement, const RigidMotion& rigid = {});

  const DeformationReport& last_report() const { return report_; }
  const std::vector<int>& centres() const { return centres_; }
  /// Selects these centres (surface indices, in this order) instead of the current
  /// ones: the factorisation is then that of a run that chose them (restart).
  /// InputError for an index out of range or repeated; NumericalError as add_centre.
  void restore_centres(std::span<const int> centres);
  /// The elastic interpolant s at a point (after deform()).
  Vec3 elastic_displacement(const Vec3& x) const;

 private:
  double kernel(const Vec3& a, const Vec3& b) const;
  void add_centre(int surface_index);
  void solve_coefficients(std::span<const Vec3> d);
  double surface_errors(std::span<const Vec3> d, int& worst) const;

  MeshDeformationOptions options_;
  std::vector<Vec3> surface_, volume_;
  std::vector<int> centres_;
  std::vector<char> is_centre_;
  MatX l_;  // Cholesky factor of Φ(centres), leading n × n block used
  std::vector<Vec3> centre_points_, centre_alpha_;  // x_j and α_j, contiguous
  DeformationReport report_;
};

}  // namespace fsi::coupling
