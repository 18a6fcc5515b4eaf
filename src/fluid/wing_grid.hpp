#pragma once
// Single-block C-H grid around a rectangular NACA0012 semi-span wing (the
// Heathcote wing of seed §4.1: chord c = 0.1 m, semi-span s = 0.3 m, Re = 3e4).
//
// Geometry and frame: x along the chord (leading edge at x = 0, trailing edge
// at x = c), y along the span (root at y = 0), z normal to the chord plane
// (the plunge direction). The section is NACA0012 (Abbott & von Doenhoff,
// "Theory of Wing Sections", 1959, §6.4) with a closed trailing edge: the x⁴
// coefficient −0.1015 is replaced by −0.1036, so that the five coefficients sum
// to zero and z_t(c) = 0 exactly. That changes only the x⁴ term (at most
// 0.00126 c at the trailing edge, 1e-5 c at maximum thickness) and keeps the
// leading-edge radius, the chord and the maximum thickness, unlike rescaling
// the chord or adding a finite trailing-edge base (which a C-grid would have to
// mesh as a separate wall).
//
// Root: a symmetry plane y = 0. The experiment (Heathcote, Wang & Gursul, JFS
// 24, 2008) cantilevered the wing from the tunnel wall/end plate; the
// symmetry plane models it as a mirror image (no wall boundary layer there),
// which is what the seed's "complete 3D wing" computations also assume.
//
// Tip: rounded over tip_length (default the maximum half thickness 0.06 c):
// for y ∈ [s − tip_length, s] the thickness is scaled by √(1 − ζ²), ζ =
// (y − s + tip_length)/tip_length (an elliptic, almost half-round tip), so the
// section collapses to its chord line at y = s. Outboard of the tip the j = 0
// grid surface is that zero-thickness sheet, whose upper and lower sides are
// connected to each other ("collapsed tip lines").
//
// Topology (one block, right-handed i × j = k):
//   i: around the C, from the downstream end of the upper wake (x = x_out),
//      upstream along the upper wake, over the upper surface from the trailing
//      to the leading edge, back along the lower surface and the lower wake;
//   j: from the surface to the far field (wall-normal, geometric clustering);
//   k: from the root (y = 0) to the tip (y = s) and on to the span far field.
// Patches: j_min = "wing_upper" + "wing_lower" (walls, k < k_tip) + the wake
// cut "wake" (i < i_te_upper with i ≥ i_te_lower reversed, all k) + the sheet
// "tip_sheet" beyond the tip (upper half of the chord with the lower half
// reversed, k ≥ k_tip); j_max "farfield"; i_min/i_max "downstream" (far field
// behind the wing); k_min "root" (symmetry); k_max "span_farfield".
//
// Far field: a C of radius R = (farfield + 1) c about the trailing edge,
// closed by the planes z = ±R and x = x_out = c + R: the leading edge, the
// upper and lower surfaces and the outflow plane are all at least
// farfield·c away; outboard, the far field is farfield·c beyond the tip.
//
// Grid lines in each section: from the surface node S to its far-field node O,
// the straight ray turned towards the section's outward normal n within a few
// local surface spacings ℓ of the wall (nearly orthogonal first cells, no
// crossing where the normal jumps at the trailing edge):
//   x(η) = S + η (O − S) + (1 − η) ℓ (n − (O − S)/R) φ(ηR/ℓ),  φ(t) = t e^(−t),
// with η geometric, first step first_height/R, so the first cell height is
// first_height along the normal at every surface node. The far-field nodes are
// spread along the C with a smoothed spacing. Chordwise nodes are cosine-spaced
// (x = c(1 − cos θ)/2, θ uniform), which clusters them at both edges and keeps
// x(θ), z(θ) smooth through the √x leading edge; the wake starts with the
// trailing-edge spacing and grows geometrically.

#include <string>
#include <string_view>
#include <vector>

#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

struct WingGridSpec {
  std::string name = "wing";
  double chord = 0.1;                // c [m]
  double semi_span = 0.3;            // s [m]: root to tip
  double tip_length = 0.0;           // rounded tip length; 0: 0.06 c (maximum half thickness)
  double farfield = 15.0;            // far-field distance in chords (>= 15 by default)
  double first_height = 2e-4 * 0.1;  // first wall-normal cell height [m] (2e-4 c)
  int n_surface = 56;                // cells around the section (even: half on each side)
  int n_wake = 12;                   // cells along each side of the wake
  int n_normal = 28;                 // cells from the surface to the far field
  int n_span = 10;                   // cells from the root to the start of the tip rounding
  int n_tip = 4;                     // cells over the rounded tip
  int n_outboard = 8;                // cells from the tip to the span far field
};

/// Named resolution levels: "tiny" (3,840 cells: coupled-case tests, far from
/// resolved), "coarse" (~50k cells, tests and CI), "medium"
/// (~160k) and "seed" (389,400 cells, the seed's §4.1 cell count).
const std::vector<std::string>& wing_levels();
/// Spec of a named level (chord, span as above); throws InputError naming the
/// level and listing the allowed ones.
WingGridSpec wing_level(std::string_view level);

/// NACA0012 half thickness z_t/c at x/c ∈ [0, 1], closed trailing edge (x⁴ coefficient −0.1036).
double naca0012_half_thickness(double x_over_c);
/// Thickness factor of the rounded tip at span station y (1 inboard, √(1 − ζ²) on the tip, 0 outboard).
double wing_thickness_factor(const WingGridSpec& spec, double y);

/// Index landmarks of the generated block.
struct WingGridIndices {
  int ni = 0, nj = 0, nk = 0;
  int i_te_upper = 0;   // i of the upper trailing-edge node
  int i_le = 0;         // i of the leading-edge node
  int i_te_lower = 0;   // i of the lower trailing-edge node
  int k_tip_start = 0;  // k of the first node of the rounded tip (y = s − tip_length)
  int k_tip = 0;        // k of the tip node (y = s)
};
WingGridIndices wing_grid_indices(const WingGridSpec& spec);

/// The finalized grid; throws InputError for invalid counts or lengths.
MultiblockGrid wing_grid(const WingGridSpec& spec);

/// The 2D section of the same C-grid (issue 11's section case): one cell of span
/// `depth` at y ∈ [0, depth], the full-thickness section at both span stations, both
/// span faces "symmetry" ("root", "span_end"), the wall patches "wing_upper" and
/// "wing_lower" over the whole span, the wake cut, far field and downstream faces as
/// in wing_grid. The spec's span counts and tip length are not used. Throws
/// InputError for invalid in-plane counts or lengths, or depth ≤ 0.
MultiblockGrid wing_section_grid(const WingGridSpec& spec, double depth);

/// Names of the wall patches of the wing surface ("wing_upper", "wing_lower").
const std::vector<std::string>& wing_surface_patches();

}  // namespace fsi::fluid
