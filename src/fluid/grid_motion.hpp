#pragma once
// Moving and deforming grids for the dual-time solver (seed §2.1: "the geometric
// conservation law is applied when computing the volume of the deforming grid";
// Thomas & Lombard 1979, AIAA J. 17(10):1030-1037).
//
// The unit keeps the real node positions of every block at three time levels,
// x^{n−1}, x^n (committed) and x^{n+1} (trial), and from them
//   - the swept volume δV_f of every face between two levels: the volume of the
//     hexahedron spanned by the face at the old and at the new level, computed with
//     the same formula as the cell volumes (StructuredBlock::compute_metrics,
//     V = ⅓ Σ x̄_f·S_f). That formula is a sum of one term per oriented face, so the
//     lateral faces of neighbouring swept hexahedra cancel and
//         V^{n+1} − V^n = Σ_{faces of the cell} ±δV_f^{n→n+1}       (to round-off);
//   - the face volume flux (w|S|)_f = (a₁ δV_f^{n→n+1} − a₀ δV_f^{n−1→n})/Δt with
//     (a₁, a₀) = (3/2, 1/2) for BDF2 and (1, 0) for BDF1, so that the discrete GCL
//         (3V^{n+1} − 4V^n + V^{n−1})/(2Δt) = Σ_f ±(w|S|)_f      (BDF2; BDF1 alike)
//     holds exactly: a uniform flow stays uniform in the conservative d(VW)/dt form
//     (dual_time.hpp), whatever the volumes do. The face normal speed handed to the
//     fluxes is w_f = (w|S|)_f / |S_f^{n+1}|.
//   - the face velocity vector v_f of boundary faces (moving walls, boundary
//     conditions; patch_face_velocities): the mean of
//     the face's four node velocities ẋ = (a₁'x^{n+1} − 2x^n + a₀'x^{n−1})/Δt (BDF2:
//     (3x^{n+1} − 4x^n + x^{n−1})/(2Δt); BDF1: (x^{n+1} − x^n)/Δt), with its normal
//     component replaced by w_f, so that v_f·n̂ = w_f exactly (no mass through a wall).
//
// Core API ("here are the new real node positions at t_{n+1}"): set_trial_nodes.
// Prescribed motions (rigid plunge/pitch/translation, an analytic deformation) are
// NodeMaps x(X, t) of the reference (initial) node positions X, evaluated by
// nodes_from_map. The coupling's mesh deformation hands node positions directly.
//
// After set_trial_nodes the grid (MultiblockGrid) holds the x^{n+1} geometry (nodes,
// ghost nodes, metrics); everything precomputed from metrics elsewhere must then be
// refreshed (Residual::update_geometry; DualTimeSolver does it).

#include <functional>
#include <string>
#include <vector>

#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

/// Position at time t of the node whose reference (initial) position is X.
using NodeMap = std::function<Vec3(const Vec3& reference, double t)>;

/// Rigid translation x = X + d·(z0 sin(2π f t + φ) − z0 sin φ): a plunge of amplitude
/// z0 along the unit direction d (the grid starts at its reference position at t = 0).
NodeMap plunge_motion(const Vec3& direction, double amplitude, double frequency, double phase = 0.0);
/// Rigid pitch about the axis through `pivot` along the unit vector `axis`:
/// α(t) = α0 sin(2π f t + φ) − α0 sin φ (radians), x = pivot + R(α)(X − pivot).
NodeMap pitch_motion(const Vec3& pivot, const Vec3& axis, double amplitude, double frequency,
                     double phase = 0.0);
/// Rigid translation with constant velocity: x = X + v t.
NodeMap translation_motion(const Vec3& velocity);
/// Composition: x = outer(inner(X, t), t) (e.g. pitch then plunge).
NodeMap compose_motions(NodeMap inner, NodeMap outer);

/// Order of the backward difference of a time step.
enum class BdfOrder { bdf1 = 1, bdf2 = 2 };

/// Per-face geometric data of one block (slots of the block layout, direction d).
struct FaceMotion {
  std::array<std::vector<double>, 3> swept_new;    ///< δV_f from x^n to x^{n+1}
  std::array<std::vector<double>, 3> swept_old;    ///< δV_f from x^{n−1} to x^n
  std::array<std::vector<double>, 3> volume_flux;  ///< (w|S|)_f of the step (GCL-consistent)
  std::array<std::vector<double>, 3> speed;        ///< w_f = (w|S|)_f / |S_f^{n+1}| (0 on zero-area faces)
};

class GridMotion {
 public:
  /// Takes the finalized grid, which it moves (it must outlive this object). The
  /// current real nodes become the reference X and the levels n and n−1 (at rest).
  explicit GridMotion(MultiblockGrid& grid);

  /// Real nodes of every block at t_{n+1} (per block, i fastest: the layout of
  /// StructuredBlock::real_nodes), for a step of length dt with the given BDF order.
  /// Updates the grid's nodes and metrics to x^{n+1}, the swept volumes, face volume
  /// fluxes, speeds and velocities. May be called again for the same step (the step
  /// is redone from the committed levels). Throws InputError for a wrong block or
  /// node count, a non-finite coordinate or dt <= 0, and NumericalError naming block,
  /// cell and step if a real cell of x^{n+1} is inverted; the grid then keeps x^n.
  void set_trial_nodes(const std::vector<std::vector<Vec3>>& nodes, double dt, BdfOrder order);
  /// Same with the trial nodes at rest (x^{n+1} = x^n; a static step).
  void set_trial_at_rest(double dt, BdfOrder order);
  /// Accepts the trial level: x^{n−1} ← x^n, x^n ← x^{n+1}. The next trial is at rest
  /// (BDF2 with the last dt) until set_trial_nodes/set_trial_at_rest is called.
  void commit();
  /// Restores committed levels (restart): n, n−1 real nodes per block. The trial is at rest.
  void restore(const std::vector<std::vector<Vec3>>& nodes_n, const std::vector<std::vector<Vec3>>& nodes_nm1,
               int committed_steps);

  /// Node positions of a NodeMap at time t for every block (from the reference X).
  std::vector<std::vector<Vec3>> nodes_from_map(const NodeMap& map, double t) const;

  const MultiblockGrid& grid() const { return grid_; }
  /// Committed steps n (the trial is step n + 1); used in messages.
  int committed_steps() const { return steps_; }
  /// Whether any level differs from another (false: static grid, all fluxes zero).
  bool moving() const { return moving_; }

  /// Real nodes per block: reference X, committed n and n−1, trial n+1.
  const std::vector<std::vector<Vec3>>& reference_nodes() const { return reference_; }
  const std::vector<std::vector<Vec3>>& nodes_n() const { return nodes_n_; }
  const std::vector<std::vector<Vec3>>& nodes_nm1() const { return nodes_nm1_; }
  const std::vector<std::vector<Vec3>>& nodes_trial() const { return nodes_np1_; }

  /// Cell volumes of block b at levels n and n−1 (slots of the block layout; real cells valid).
  const std::vector<double>& volumes_n(int b) const { return vol_n_.at(static_cast<std::size_t>(b)); }
  const std::vector<double>& volumes_nm1(int b) const { return vol_nm1_.at(static_cast<std::size_t>(b)); }
  /// Face data of block b for the current trial.
  const FaceMotion& faces(int b) const { return faces_.at(static_cast<std::size_t>(b)); }
  /// Face normal speeds of all blocks (Residual::set_face_speeds takes this).
  std::vector<std::array<std::vector<double>, 3>> face_speeds() const;
  /// v_f of the cell faces of a boundary patch, index (t0 − lo0) + n0 (t1 − lo1) over
  /// the patch range (BoundaryConditions::set_face_velocities takes this).
  std::vector<Vec3> patch_face_velocities(const BoundaryPatch& patch) const;

 private:
  void apply_nodes(const std::vector<std::vector<Vec3>>& nodes);
  void compute_swept(const std::vector<std::vector<Vec3>>& from, const std::vector<std::vector<Vec3>>& to,
                     bool into_new);
  void compute_face_motion(double dt, BdfOrder order);
  void check_nodes(const std::vector<std::vector<Vec3>>& nodes, const char* what) const;
  void update_moving();

  MultiblockGrid& grid_;
  std::vector<std::vector<Vec3>> reference_, nodes_nm1_, nodes_n_, nodes_np1_;
  std::vector<std::vector<double>> vol_n_, vol_nm1_;
  std::vector<FaceMotion> faces_;
  double dt_ = 1.0;
  BdfOrder order_ = BdfOrder::bdf1;
  int steps_ = 0;
  bool moving_ = false;
};

/// Volume of the hexahedron spanned by the quad a (p00, p10, p11, p01) at the old
/// level and the same quad b at the new level, positive when the face moves along
/// its vector S = quad_vector(a): the formula of the cell volumes (trilinear hexahedron).
double swept_volume(const std::array<Vec3, 4>& old_quad, const std::array<Vec3, 4>& new_quad);

}  // namespace fsi::fluid
