#pragma once
// Boundary conditions of the finite-volume solver: they fill the two ghost-cell
// layers of every boundary patch (seed §2.1), then the grid's exchange fills the
// interface/periodic ghosts, then edge ghost cells (outside two block faces,
// needed by the viscous auxiliary cells) are filled by linear extrapolation, and
// finally those next to a connection are copied from the donor (exchange with edges).
//
// Kinds (patch type of the grid → default kind):
//   wall      no-slip, wall velocity u_w: u_g = 2u_w − u_i; adiabatic T_g = T_i or
//             isothermal T_g = 2T_w − T_i; p_g = p_i (zero normal pressure gradient).
//   symmetry  (also the inviscid slip wall) u_g = u_i − 2(u_i·n)n, p_g = p_i, T_g = T_i.
//   farfield  characteristic condition with the preconditioned eigen-system of
//             Γ⁻¹A_n at the interior state (Weiss & Smith 1995; preconditioner.hpp):
//             Q_g = Q_i + Σ_{λ_k < 0} r_k l_k (Q∞ − Q_i): waves entering the domain
//             carry the free stream, leaving ones the interior state.
//   inflow    subsonic; either total pressure p0, total temperature T0 and a flow
//             direction (p from the interior, T = T0 (p/p0)^((γ−1)/γ),
//             |u| = √(2c_p(T0 − T))), or a velocity and temperature (p from the interior).
//   outflow   subsonic; static pressure p_b imposed (p_g = 2p_b − p_i, so the face
//             value is p_b), u and T extrapolated.
//   dirichlet (verification) ghost = an exact state function at the ghost cell centre,
//             edge ghosts next to the patch included.
// Layer 2 of a ghost slab mirrors the second interior cell (first one if the block
// is one cell thick).

#include <functional>
#include <string>
#include <vector>

#include "fluid/flow_conditions.hpp"
#include "fluid/flow_field.hpp"
#include "fluid/multiblock_grid.hpp"
#include "fluid/preconditioner.hpp"

namespace fsi::fluid {

enum class BcKind { wall, symmetry, farfield, inflow, outflow, dirichlet, connection };

using StateFunction = std::function<Vec5(const Vec3&)>;

struct PatchCondition {
  BcKind kind = BcKind::farfield;
  // wall
  bool isothermal = false;
  double wall_temperature = 1.0;
  Vec3 wall_velocity = Vec3::Zero();
  // farfield
  Vec5 farfield_state = Vec5::Zero();
  // inflow
  bool inflow_total = false;  ///< true: total p, T and direction; false: velocity and T
  double total_pressure = 0.0;
  double total_temperature = 1.0;
  Vec3 inflow_direction = Vec3::UnitX();
  Vec3 inflow_velocity = Vec3::UnitX();
  double inflow_temperature = 1.0;
  // outflow
  double outflow_pressure = 0.0;
  // dirichlet
  StateFunction exact;
};

/// BcKind from a grid patch type ("wall", ...; "interface"/"periodic" → connection).
/// Throws InputError for an unknown name, listing the allowed ones.
BcKind bc_kind_from_patch_type(const std::string& type);

class BoundaryConditions {
 public:
  /// Default condition for every patch from its grid type, with free-stream data:
  /// adiabatic wall at rest (a slip wall, i.e. symmetry, when the gas is inviscid),
  /// far field Q∞, velocity inflow u∞, T∞, outflow p∞.
  BoundaryConditions(const MultiblockGrid& grid, const FreeStream& free_stream,
                     const PreconditionerOptions& preconditioner = {});

  /// Condition of patch p (index into grid.patches()).
  PatchCondition& patch(int p) {
    dirichlet_cache_.at(static_cast<std::size_t>(p)).clear();
    return conditions_.at(static_cast<std::size_t>(p));
  }
  const PatchCondition& patch(int p) const { return conditions_.at(static_cast<std::size_t>(p)); }
  /// Sets the condition of every patch whose name is `name`; returns how many (0: none).
  int set_by_name(const std::string& name, const PatchCondition& c);
  /// Sets every non-connection patch to a Dirichlet state function (MMS).
  void set_all_dirichlet(const StateFunction& exact);

  /// Moving grids: grid velocity v_f of every cell face of patch p (index
  /// (t0 − lo0) + n0 (t1 − lo1) over the patch range; GridMotion::patch_face_velocities).
  /// A wall then moves with its faces (u_w = v_f per face, replacing wall_velocity), a
  /// symmetry plane mirrors the velocity relative to the face, and the far field's
  /// characteristics use V = u·n − v_f·n. Empty: the patch is at rest. Throws
  /// InputError for a size that does not match the patch.
  void set_face_velocities(const MultiblockGrid& grid, int p, std::vector<Vec3> velocities);
  /// All patches at rest again.
  void clear_face_velocities();

  /// Fills all ghost cells of q (boundary patches, connections, edges).
  void apply(const MultiblockGrid& grid, FlowField& q) const;

  /// ∂Q_ghost/∂Q_interior (first layer) of patch p at a face with outward unit normal n
  /// and interior state q, for the implicit operator (zero: ghost frozen); `face_speed`
  /// the face's normal grid speed (far field on a moving grid).
  Mat5 ghost_jacobian(int p, const Vec5& q_interior, const Vec3& n, double face_speed = 0.0) const;

  const IdealGas& gas() const { return gas_; }

 private:
  void apply_patch(const MultiblockGrid& grid, int p, FlowField& q) const;
  Vec5 ghost_state(const PatchCondition& c, const Vec5& qi, const Vec3& n, const Vec3* face_velocity) const;

  std::vector<PatchCondition> conditions_;
  std::vector<std::string> names_;
  IdealGas gas_;
  PreconditionerOptions precon_;
  mutable std::vector<std::vector<Vec5>> dirichlet_cache_;  // per patch, filled on first apply
  std::vector<std::vector<Vec3>> face_velocity_;            // per patch, per face (empty: at rest)
};

/// Fills edge ghost cells (outside exactly two faces) of every block by linear
/// extrapolation from the adjacent face ghosts: Q(a,b) = Q(a,b0) + Q(a0,b) − Q(a0,b0),
/// falling back to the average of the two face ghosts where that is not admissible.
void fill_edge_ghosts(const MultiblockGrid& grid, FlowField& q);

}  // namespace fsi::fluid
