#pragma once
// The finite-volume fluid as the fluid side of the coupled step (coupled_step.hpp;
// seed §2.2 and Algorithm 1): plate displacements → wing surface → volume grid →
// one converged dual-time step → wall loads → plate nodal loads.
//
// Frames. The grid's reference (undeformed, t_0) position is the body frame. The
// interface input is the plate's elastic displacement and rotation vector per plate
// node in the body frame; the grid at t_{n+1} is
//   x = rigid(t_{n+1}) ∘ (X + s(X)),
// s the RBF interpolant of the surface displacements (mesh_deformation.hpp) and rigid
// the prescribed body motion (e.g. the plunge). The output is the plate nodal force
// and moment (interface_map.hpp, f_s = Hᵀ f_f), in the body frame.
//
// Loads. The force of a wall face is the momentum flux through it (SurfaceLoads::
// from_residual on the converged trial grid), a quarter of it going to each of the
// face's four corner nodes; the body-frame force is Rᵀ F for the rigid rotation R.
// So the sum of the plate forces equals the fluid's total wall force (conservative),
// and the plate moments carry the thickness offsets (interface_map.hpp).
//
// solve() redoes the step from the committed state each time it is called (the
// trial iterate starts from the previous sub-iteration's converged state, a warm
// start that changes only the inner-iteration path); commit() accepts it.

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/mesh_deformation.hpp"
#include "fluid/dual_time.hpp"
#include "fluid/surface_loads.hpp"

namespace fsi::coupling {

/// Wall seconds of the parts of solve() (accumulated until reset).
struct FluidTimings {
  double mapping = 0.0;      ///< plate → surface displacements, surface loads → plate loads
  double deformation = 0.0;  ///< RBF volume deformation and the new grid's metrics
  double flow = 0.0;         ///< the dual-time step (inner iterations)
  double loads = 0.0;        ///< wall fluxes of the converged trial and the totals
  /// Parts of `flow` (fluid::DualTimeTimings): R* evaluations (the inner iterates' and
  /// the Jacobian products'), and the AF-ADI preconditioner (local time steps,
  /// factorisation, application); the rest of `flow` is GMRES's own work and the inner
  /// loop's norms and tests.
  double flow_residual = 0.0;
  double flow_preconditioner = 0.0;
};

struct FluidParticipantOptions {
  std::vector<std::string> wall_patches;  ///< the wing's wall patches (empty: every wall)
  MeshDeformationOptions deformation;
  InterfaceMapOptions map;
  /// Prescribed body motion at time t (identity at the grid's reference time).
  std::function<RigidMotion(double t)> rigid;
  /// Point the total moment of last_totals() is taken about (absolute axes, grid units).
  Vec3 moment_point = Vec3::Zero();
  /// Pressure of no load (fluid::SurfaceLoads::set_reference_pressure, grid units): the
  /// free stream's p∞ for a wing whose wall surface is open at the root (fsi_plunge),
  /// 0 for absolute-pressure loads (a closed surface does not notice either way).
  double reference_pressure = 0.0;
};

class FluidParticipant final : public CouplingParticipant {
 public:
  /// The solver (with its grid at the reference position) must outlive the participant.
  /// Plate nodes and triangles in the body frame. InputError for bad geometry.
  FluidParticipant(fluid::DualTimeSolver& solver, const fluid::Residual& residual,
                   std::span<const Vec3> plate_nodes, std::span<const std::array<int, 3>> plate_triangles,
                   FluidParticipantOptions options);
  ~FluidParticipant() override;

  /// (u, θ) per plate node → (F, M) per plate node. NumericalError from the fluid
  /// step (with fail_on_unconverged) or a failed deformation.
  VecX solve(const VecX& displacement) override;
  void commit() override;

  int plate_node_count() const { return map_->plate_node_count(); }
  /// Wall nodes moved by the interface (the surface of the mesh deformation).
  const std::vector<Vec3>& surface_reference() const { return surface_; }
  /// Total wall force and the last step report of the fluid.
  const Vec3& last_total_force() const { return total_force_; }
  /// Force, moment (about options.moment_point) and power −∫ t·v_wall dA of the wall
  /// patches on the last trial grid (absolute axes; power from the faces' BDF velocities).
  const fluid::LoadTotals& last_totals() const { return totals_; }
  const fluid::SurfaceLoads& surface_loads() const { return loads_; }
  MeshDeformation& deformation() { return *deformation_; }
  const fluid::StepReport& last_report() const { return report_; }
  const DeformationReport& last_deformation() const { return deformation_->last_report(); }
  const FluidTimings& timings() const { return timings_; }
  void reset_timings() { timings_ = FluidTimings{}; }

 private:
  struct NodeRef {
    int block;
    std::ptrdiff_t node;  // index into the block's real nodes
    int point;            // its surface point (coincident grid nodes share one)
  };
  fluid::DualTimeSolver& solver_;
  const fluid::Residual& residual_;
  FluidParticipantOptions options_;
  fluid::SurfaceLoads loads_;
  std::vector<NodeRef> surface_nodes_;
  std::vector<Vec3> surface_;                     // reference positions of the surface points
  std::vector<std::array<int, 4>> face_corners_;  // per wall face: indices into surface_
  std::vector<std::size_t> block_offset_;         // first volume point of each block
  std::unique_ptr<MeshDeformation> deformation_;
  std::unique_ptr<InterfaceMap> map_;
  fluid::FlowField work_, r_;
  Vec3 total_force_ = Vec3::Zero();
  fluid::LoadTotals totals_;
  FluidTimings timings_;
  fluid::StepReport report_;
};

}  // namespace fsi::coupling
