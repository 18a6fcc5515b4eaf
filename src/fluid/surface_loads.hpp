#pragma once
// Surface loads on the wall faces of named patches (issue 11 item 3): per-face
// traction vectors, total force and moment, and the non-dimensional coefficients
// of a flapping/plunging wing (thrust, lift, input power, propulsive efficiency),
// for the 2D/3D plunge cases of Cho, Lee, Shin & Lee (2019) §4 and the cylinder
// validation.
//
// Traction: the force per unit area the fluid exerts on the wall,
//   t = (p I − τ) n,   n the outward unit normal of the FLUID domain (pointing into
//   the body), τ = μ(∇u + ∇uᵀ − ⅔(∇·u)I) (seed eq. 2; Stokes),
// so F = Σ_f t_f A_f, M = Σ_f (x_f − x₀) × t_f A_f.
//
// Reference (gauge) pressure: the tractions are ((p − p_ref) I − τ) n with p_ref set
// by set_reference_pressure (0: absolute). On a closed surface a uniform p_ref has no
// net force or moment, so the choice changes nothing; on an OPEN wall surface it does.
// The wing grid's wall ends at the root symmetry plane, so the absolute free-stream
// pressure integrates to p∞ A_root e_y there, a spanwise force on the tip that does
// not exist on the real wing (water at ambient pressure is also inside the root
// clamp, the structure is loaded by p − p∞ only). At M∞ 0.05 it is ρU²/(γM²) A_root:
// ≈ 21 N on the Heathcote wing, half the Euler load of the steel plate, and it grows
// as 1/M². Structural loads therefore use p_ref = p∞ (coupling/fluid_participant).
//
// Sources of the face tractions:
//   from_residual  the momentum part of the residual's own wall-face flux (F − F_v)·S_out
//                  divided by |S| (Residual::face_flux at the evaluated state). This is the
//                  conservative definition: the force the flow puts on the wall is
//                  exactly the momentum that leaves the fluid through the wall faces,
//                  so the total equals the momentum balance of the discrete equations.
//   from_fields    pressure and viscous stress functions sampled at the face centres
//                  (analytic checks and externally computed fields).
//
// Power and efficiency (as for oscillating foils: Anderson, Streitlien, Barrett &
// Triantafyllou 1998, J. Fluid Mech. 360:41-72; Heathcote & Gursul 2007, AIAA J.
// 45(5):1066-1079): input power is the rate of work of the wall on the fluid,
// P = −Σ_f (t_f · v_f) A_f (v_f the wall velocity of
// face f), C_P = P/(½ρU³A), thrust C_T = −F·e_D/(½ρU²A), η = C_T/C_P.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "fluid/grid_motion.hpp"
#include "fluid/multiblock_grid.hpp"
#include "fluid/residual.hpp"

namespace fsi::fluid {

/// One wall cell face.
struct WallFace {
  int patch = 0;  ///< index into grid.patches()
  int block = 0;
  int direction = 0;           ///< face direction d (0, 1, 2)
  std::ptrdiff_t slot = 0;     ///< linear index of the face in the block layout
  bool is_max = false;         ///< face on the max side of the block (S points out of the fluid)
  Vec3 normal = Vec3::Zero();  ///< outward unit normal of the fluid (into the body); 0 if collapsed
  double area = 0.0;
  Vec3 centre = Vec3::Zero();
};

struct LoadTotals {
  Vec3 force = Vec3::Zero();   ///< Σ t A
  Vec3 moment = Vec3::Zero();  ///< Σ (x − x₀) × t A
  double power = 0.0;          ///< −Σ (t · v) A (0 without wall velocities)
  double area = 0.0;           ///< Σ A
};

/// Reference quantities of the coefficients; directions must be orthonormal.
struct LoadReference {
  double density = 1.0;
  double speed = 1.0;
  double area = 1.0;    ///< e.g. chord × span, or diameter × depth
  double length = 1.0;  ///< moment reference length
  Vec3 drag_direction = Vec3::UnitX();
  Vec3 lift_direction = Vec3::UnitZ();
};
/// InputError unless density, speed, area, length are finite and > 0 and the two
/// directions are unit vectors (to 1e-12) and orthogonal (|e_D·e_L| ≤ 1e-12).
void validate(const LoadReference& reference);

struct LoadCoefficients {
  double drag = 0.0;           ///< C_D = F·e_D / (½ρU²A)
  double thrust = 0.0;         ///< C_T = −C_D
  double lift = 0.0;           ///< C_L = F·e_L / (½ρU²A)
  double side = 0.0;           ///< C_S = F·(e_L × e_D) / (½ρU²A)
  Vec3 moment = Vec3::Zero();  ///< M / (½ρU²A L)
  double power = 0.0;          ///< C_P = P / (½ρU³A)
  /// η = C_T/C_P where C_P > 0 (the wall does work on the fluid); 0 otherwise
  /// (a wall at rest or one extracting energy has no propulsive efficiency).
  double efficiency = 0.0;
};
LoadCoefficients coefficients(const LoadTotals& totals, const LoadReference& reference);

class SurfaceLoads {
 public:
  /// Wall faces of the patches named in `patch_names` (empty: every "wall" patch).
  /// Throws InputError for a name that no patch has, or a named patch whose type is
  /// not "wall" (naming it and listing the wall patch names).
  SurfaceLoads(const MultiblockGrid& grid, const std::vector<std::string>& patch_names = {});

  const std::vector<WallFace>& faces() const { return faces_; }
  /// Traction of each face (same order as faces()), from the last from_residual / from_fields.
  const std::vector<Vec3>& tractions() const { return tractions_; }

  /// Face areas, normals and centres from the grid's current metrics (after the grid
  /// moved: the moment arms and tractions then refer to the moved faces). The grid must
  /// be the one the loads were built on.
  void update_geometry(const MultiblockGrid& grid);
  /// The pressure subtracted from every traction from now on (see the header); InputError
  /// unless finite.
  void set_reference_pressure(double pressure);
  double reference_pressure() const { return reference_pressure_; }
  /// Tractions from the residual's wall-face fluxes at q (Residual::face_flux: those of
  /// an evaluate(q) with the same U_r and face speeds; see the header), less p_ref n.
  void from_residual(const Residual& residual, const FlowField& q);
  /// Tractions ((p − p_ref) I − τ) n at the face centres; `stress` may be empty (inviscid).
  void from_fields(const std::function<double(const Vec3&)>& pressure,
                   const std::function<Mat3(const Vec3&)>& stress = {});

  /// Force and moment about `moment_point`; power from per-face wall velocities
  /// (`wall_velocity` empty: power 0; else one entry per face, InputError otherwise).
  LoadTotals totals(const Vec3& moment_point, std::span<const Vec3> wall_velocity = {}) const;
  /// Velocity of each face (same order as faces()) of the grid motion's last trial step
  /// (GridMotion::patch_face_velocities): the wall velocity of the power integral.
  std::vector<Vec3> face_velocities(const GridMotion& motion) const;

 private:
  std::vector<WallFace> faces_;
  std::vector<Vec3> tractions_;
  double reference_pressure_ = 0.0;
};

}  // namespace fsi::fluid
