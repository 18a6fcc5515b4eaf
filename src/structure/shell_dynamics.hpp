#pragma once
// Nonlinear shell dynamics as a DynamicProblem (hht.hpp): the co-rotational
// OPT-DKT stiffness of ShellModel plus the consistent co-rotational inertia of
// cr_inertia (seed §3.2, eqs. 14-21), assembled with the model's fixed sparse
// pattern, and a prescribed rigid-body base motion (seed §3.3, eqs. 24-26).
//
// Configuration q (problem layout): 12 numbers per node, the displacement
// u_i = x_i − X_i (3) and the rotation matrix R_i (9, column-major), for EVERY node
// of the mesh. Displacements, not positions: the element forces are computed from
// positions relative to each element (X_a − X_1) + u_a, so their round-off floor is
// ~ε E t h, independent of where the mesh lies (absolute positions gave ε|x| E t).
// Unknowns: the free DOFs of the model (6 per node minus the constrained ones;
// translations and SPATIAL rotation increments, R ← exp(Δφ) R).
//
// Two frames for a base motion (they must give the same absolute motion; the
// verification tests compare them):
//   moving   (seed eqs. 24-26): q is the configuration RELATIVE to the support
//            frame; constrained DOFs stay at their reference values; the inertial
//            force is f_Km = f_k + M a_m with a_m the support acceleration of every
//            node (element_frame_acceleration). Sign: the absolute acceleration is
//            q̈ + a_m, so the physically right load is +M a_m (seed eq. 24 prints −).
//   absolute the constrained nodes follow the support motion x = X + u_p(t)
//            (plunge or none only), and their velocity/acceleration enter f_k.
// Absolute positions: x_abs = pivot + R_p (x − pivot) + u_p for the moving frame.
//
// External loads: the dead loads q of a LoadSet (follower loads are rejected: their
// load stiffness is not in the dynamic tangent), scaled by a load factor λ(t)
// (LoadHistory: constant by default), f_ext(t) = λ(t) q. Constrained DOFs must have
// zero prescribed values.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "structure/base_motion.hpp"
#include "structure/cr_inertia.hpp"
#include "structure/hht.hpp"
#include "structure/sparse_assembler.hpp"
#include "structure/sparse_solver.hpp"

namespace fsi::structure {

class ShellModel;
class LoadSet;

enum class MotionFrame { moving, absolute };

/// Load factor λ(t) of the external loads.
struct LoadHistory {
  enum class Type {
    constant,  ///< λ = 1
    step,      ///< λ = 1 for t ≥ 0, 0 before (suddenly applied at t = 0)
    ramp,      ///< λ = t / ramp_time for 0 ≤ t ≤ ramp_time, then 1 (0 before)
    sine       ///< λ = sin(2π f t + φ)
  };
  Type type = Type::constant;
  double ramp_time = 0.0;  ///< ramp [s], > 0
  double frequency = 0.0;  ///< sine: f [Hz], > 0
  double phase = 0.0;      ///< sine: φ [rad]
  double operator()(double t) const;
};
/// Throws InputError (naming `where`) for ramp_time ≤ 0 with a ramp or f ≤ 0 with a sine.
void validate(const LoadHistory& h, const std::string& where);

struct ShellDynamicsOptions {
  InertiaOptions inertia;  ///< consistent/lumped, corotational/linear
  MotionFrame frame = MotionFrame::moving;
  /// Rotary inertia about the element normal (the drilling rotation), as a
  /// fraction κ of ρt³/12, with the constant initial normal: J_d = κ (ρt³/12) n₀n₀ᵀ.
  /// The seed's I_ρ has 0 there (seed eq. 15), which leaves M singular; modal
  /// analysis needs an SPD M and uses κ = 1 (the drilling modes are then finite;
  /// bending modes do not involve the drilling DOF of a flat plate).
  double drilling_inertia = 0.0;
  /// λ(t) of the LoadSet given to ShellDynamics (unused without loads).
  LoadHistory load_history;
  /// Linear solves of the dynamic tangent. true: the first Newton iteration of each step
  /// factorises its tangent and the later ones solve theirs by GMRES with those factors
  /// (SparseSolver::solve_reusing; each step starts afresh, so redoing a step or
  /// restarting from a checkpoint is exact); false: every Newton iteration factorises.
  bool reuse_factorization = true;
  FactorReuse factor_reuse;
};

class ShellDynamics final : public DynamicProblem {
 public:
  /// `model` must be finalized and outlive this object; `motion` may be null
  /// (no motion). Throws InputError for follower loads, nonzero prescribed DOFs,
  /// a negative drilling_inertia, or a flap motion (refused in both frames until its
  /// moving-frame load carries the exact rotating-frame terms).
  ShellDynamics(ShellModel& model, std::shared_ptr<const BaseMotion> motion,
                const ShellDynamicsOptions& options = {}, const LoadSet* loads = nullptr);

  int num_unknowns() const override;
  VecX retract(const VecX& q, const VecX& delta) const override;
  VecX difference(const VecX& q_new, const VecX& q_old, SparseMatrix* jacobian) const override;
  void evaluate(const VecX& q, const VecX& v, const VecX& a, double t, bool tangents,
                DynamicEvaluation& out) override;
  /// UMFPACK (SparseSolver), reusing the symbolic analysis while the pattern is unchanged,
  /// and within a step the numeric factorisation (options().reuse_factorization).
  VecX solve(const SparseMatrix& a, const VecX& b) override;
  /// Drops the kept factorisation (a new step's Newton iteration begins).
  void start_newton_solve() override { solver_.drop_factorization(); }
  /// The tangent solver's counters (factorisations, GMRES products), for reports.
  const SparseSolver& tangent_solver() const { return solver_; }

  /// Additional external nodal loads (e.g. the fluid's), per mesh node, in ABSOLUTE
  /// (inertial) axes: forces and (may be empty) moments. They are dead loads, held
  /// until the next call, added to λ(t) f_ext at every evaluation; in the moving frame
  /// they are rotated into the support frame with R_p(t)ᵀ at the evaluation time.
  /// Components on constrained DOFs are dropped (reactions). Throws InputError for a
  /// size other than the node count or a non-finite entry.
  void set_external_force(const std::vector<Vec3>& forces, const std::vector<Vec3>& moments = {});
  /// Absolute nodal velocities ẋ_abs (constrained nodes included) at (q, v, t).
  std::vector<Vec3> absolute_velocities(const VecX& q, const VecX& v, double t) const;

  /// Undeformed configuration (12 per node: u = 0, R = I).
  VecX reference_configuration() const;
  /// Configuration of the model's current state (its displacements and rotations).
  VecX configuration_of_model() const;
  /// Dynamic equilibrium M a0 = −(f_Km(q0, v0, 0, t0) + r(q0, t0)); DOFs with no
  /// inertia (the drilling rotations when drilling_inertia = 0; |M_ii| below
  /// 1e-10 max|M_jj|) get a0 = 0 there (their rows of M are zero to round-off).
  VecX initial_acceleration(const VecX& q0, const VecX& v0, double t0);
  /// Nodal velocities v_i = v0 + ω × (X_i − c) and angular velocities ω on the
  /// free DOFs (a rigid-body velocity field, for initial conditions).
  VecX rigid_velocity(const Vec3& v0, const Vec3& omega, const Vec3& centre) const;

  // ---- state in absolute (inertial) axes ----
  /// Node positions and rotation matrices (constrained nodes included) at time t.
  void absolute_state(const VecX& q, double t, std::vector<Vec3>& x, std::vector<Mat3>& r) const;
  /// Absolute displacements x_abs − X.
  std::vector<Vec3> absolute_displacements(const VecX& q, double t) const;
  /// Displacements relative to the support frame (x − X of q; equal to the absolute
  /// ones in the absolute frame minus the support translation).
  std::vector<Vec3> relative_displacements(const VecX& q) const;
  /// Kinetic energy ½ Σ (u̇ᵀ M u̇ + ...) of cr_inertia at (q, v) in the problem's
  /// frame (relative velocities in the moving frame).
  double kinetic_energy(const VecX& q, const VecX& v, double t) const;
  /// Linear momentum Σ ∫ρ u̇ dA and angular momentum about the origin
  /// Σ ∫ (x × ρ u̇ + J ω) dA (consistent interpolation), in the problem's frame.
  void momentum(const VecX& q, const VecX& v, double t, Vec3& linear, Vec3& angular) const;

  /// Tangent stiffness and mass on the free DOFs at q (for modal analysis).
  void matrices(const VecX& q, SparseMatrix& stiffness, SparseMatrix& mass);

  const ShellModel& model() const { return model_; }
  const BaseMotion& motion() const { return *motion_; }
  const ShellDynamicsOptions& options() const { return options_; }

 private:
  struct NodeKinematics {
    Vec3 u, x, v, a, w, alpha;  // displacement, position X + u, ...
    Mat3 r;
  };
  void unpack(const VecX& q, const VecX* v, const VecX* a, double t, std::vector<NodeKinematics>& s) const;
  ElementKinematics element_kinematics(int e, const std::vector<NodeKinematics>& s) const;

  ShellModel& model_;
  std::shared_ptr<const BaseMotion> motion_;
  ShellDynamicsOptions options_;
  std::vector<CrInertiaTriangle> inertia_;
  std::vector<Vec3> normal0_;                   // initial element normals (drilling inertia)
  VecX f_ext_;                                  // dead loads on the free DOFs
  std::vector<Vec3> node_force_, node_moment_;  // set_external_force (absolute axes)
  SparseAssembler k_asm_, m_asm_, c_asm_;
  SparseSolver solver_;
  std::vector<NodeKinematics> scratch_;
};

}  // namespace fsi::structure
