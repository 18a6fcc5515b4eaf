#pragma once
// Grid generators for the verification cases of the fluid solver (seed §2.1):
// a Cartesian box (optionally distorted or jittered, for metric and
// freestream tests and manufactured solutions), a flat plate with wall
// clustering (Blasius), a channel with a smooth bump on the lower wall
// (low-Mach inviscid case) and an O-grid around a circular cylinder (unsteady
// laminar shedding). Each returns a finalized single-block grid with
// its boundary patches set.

#include <array>
#include <string>
#include <vector>

#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

struct BoxSpec {
  std::string name = "box";
  Vec3 origin = Vec3::Zero();
  double lx = 1.0, ly = 1.0, lz = 1.0;
  int ni = 8, nj = 8, nk = 8;
  /// Smooth interior distortion amplitude A (fraction of the box length):
  ///   δx = A lx sin(πξ) cos(2πη) cos(2πζ), and cyclically for y and z,
  /// with ξ = i/ni, η = j/nj, ζ = k/nk. Boundary planes stay flat (nodes move
  /// within them) and opposite faces stay periodic-compatible. Cells stay
  /// valid for A up to about 0.1.
  double distortion = 0.0;
  /// Random displacement of interior nodes (off every boundary), each component uniform in
  /// [−jitter, jitter] × the cell size in that direction (seeded, reproducible).
  double jitter = 0.0;
  unsigned seed = 1;
  /// Patch types of the faces i_min, i_max, j_min, j_max, k_min, k_max.
  std::array<std::string, 6> patch_types = {"farfield", "farfield", "farfield",
                                            "farfield", "farfield", "farfield"};
  /// Periodic pairs per direction (translation = box length along the axis);
  /// replaces the patch types of those two faces.
  std::array<bool, 3> periodic = {false, false, false};
};

/// Node coordinates of the box (i fastest), as used by cartesian_box.
std::vector<Vec3> box_nodes(const BoxSpec& spec);
MultiblockGrid cartesian_box(const BoxSpec& spec);

struct FlatPlateSpec {
  std::string name = "plate";
  double plate_length = 1.0;  // plate from x = 0 (leading edge) to x = plate_length, on y = 0
  double upstream = 0.25;     // length of the symmetry region x ∈ [−upstream, 0)
  double height = 0.5;        // domain height
  double depth = 0.05;        // span (z)
  int ni_upstream = 8, ni_plate = 32, nj = 32, nk = 1;
  /// Height of the first cell at the wall; > 0: geometric stretching with
  /// the ratio that fills `height`; 0: tanh clustering with wall_stretching.
  double first_height = 0.0;
  double wall_stretching = 3.0;  // tanh parameter β (y = H(1 − tanh(β(1−η))/tanh β)); ~0: uniform
  double streamwise_stretching = 1.5;  // tanh clustering of x towards the leading edge on both sides
  std::string top_type = "farfield", inflow_type = "inflow", outflow_type = "outflow";
  std::string side_type = "symmetry";  // k faces; "periodic" makes a periodic pair
};

/// Patches: j_min split into "upstream" (symmetry, i < ni_upstream) and
/// "plate" (wall); i_min inflow, i_max outflow, j_max top, k faces side.
MultiblockGrid flat_plate(const FlatPlateSpec& spec);

struct BumpChannelSpec {
  std::string name = "bump";
  double length = 3.0;       // x ∈ [0, length]
  double height = 1.0;       // upper wall y = height
  double bump_start = 1.0;   // x0
  double bump_length = 1.0;  // L
  double bump_height = 0.1;  // h: lower wall y = h sin²(π(x − x0)/L) on [x0, x0 + L], 0 elsewhere
  double depth = 0.1;        // span (z)
  int ni = 48, nj = 16, nk = 1;
  double wall_stretching = 0.0;  // tanh clustering towards the lower wall (0: uniform)
  std::string lower_type = "wall", upper_type = "wall", inflow_type = "inflow", outflow_type = "outflow";
  std::string side_type = "symmetry";  // k faces; "periodic" makes a periodic pair
};

/// Lower wall height of the bump channel at x.
double bump_wall_height(const BumpChannelSpec& spec, double x);
/// Nodes: x uniform, y = y_w(x) + (H − y_w(x)) η_j (vertical grid lines).
MultiblockGrid bump_channel(const BumpChannelSpec& spec);

struct CylinderOGridSpec {
  std::string name = "cylinder";
  double radius = 0.5;  ///< cylinder radius R (D = 2R)
  double farfield_radius =
      30.0;  ///< outer radius, >= 30 D (so that the far-field condition sits in near-free-stream flow)
  double first_height =
      0.01;            ///< radial height of the first cell at the wall (geometric stretching outwards)
  double depth = 1.0;  ///< span of the one-cell-thick slab (z)
  int ni = 128;        ///< cells around
  int nj = 96;         ///< cells radially
};

/// O-grid around a circular cylinder on the z axis, one cell thick in k (2D slab):
/// node (i, j, k) at r_j (cos θ_i, −sin θ_i, k·depth) with θ_i = 2π i/ni (i runs
/// clockwise so that (i, j, k) is right-handed), r_j from geometric_distribution.
/// Patches: j_min wall "cylinder", j_max farfield "farfield", k faces symmetry
/// "side_min"/"side_max"; the cut at θ = 0 (behind the cylinder, x > 0) joins i_min to
/// i_max of the same block (an interface, as a C-grid's wake cut). Throws InputError
/// for ni < 4, nj < 1, R <= 0, depth <= 0, farfield_radius < 30 D or a first cell
/// height outside (0, farfield_radius − R).
MultiblockGrid cylinder_o_grid(const CylinderOGridSpec& spec);

/// One-sided tanh stretching on [0, 1] clustered at 0: s(η) = 1 − tanh(β(1−η))/tanh(β); β ≤ 1e-6 gives η.
double tanh_cluster(double eta, double beta);
/// Geometric distribution of n cells on [0, length] with first cell `first`
/// (ratio r found by bisection, r < 1 if first·n > length); throws InputError
/// unless 0 < first < length.
std::vector<double> geometric_distribution(int n, double length, double first);

}  // namespace fsi::fluid
