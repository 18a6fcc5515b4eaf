#pragma once
// Quality figures of a structured multi-block grid (real cells only):
//   - cell volumes (min, max);
//   - scaled corner Jacobian: at each of a hexahedron's 8 corners, the triple
//     product of the three edge vectors leaving it (in i, j, k order, signed so
//     that a right-handed cell gives > 0) divided by the product of their
//     lengths; 1 for a rectangular corner, 0 where two edges are collinear (a
//     collapsed grid line), < 0 for a folded cell. Reported: the minimum.
//   - equiangle skewness of the cell faces (Bhaskaran's form, as used by common
//     grid generators): max over a quadrilateral's corners of
//     max((θ_max − 90°)/90°, (90° − θ_min)/90°); 0 for a rectangle, 1 for a
//     degenerate (180° or 0°) corner. Reported: the maximum.
//   - stretching ratio: along each grid line, the ratio of the widths of two
//     neighbouring cells (width = distance between the centres of the cell's
//     two faces of that direction), max(a/b, b/a). Reported: the maximum.
// and a wall-spacing estimate for a laminar boundary layer:
//   - first-cell height h = V/|S| of each wall cell (volume over wall-face area);
//   - y+ = h u_τ/ν with the flat-plate (Blasius) skin friction at the face's
//     distance x from the wall's most upstream point along the free stream:
//     c_f = 0.664/√Re_x (Schlichting & Gersten, Boundary-Layer Theory, 2017,
//     eq. 6.59), u_τ = U √(c_f/2), so y+ = (h/L) Re √(0.332) Re_x^(−1/4). The
//     estimate is singular at the leading edge (where the flat-plate model does
//     not hold anyway): it is reported for x ≥ x_min (default 0.01 L), and also
//     at the most upstream face.

#include <array>
#include <string>
#include <vector>

#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

/// Where a figure was found: block index and real cell (i, j, k).
struct GridLocation {
  int block = -1;
  std::array<int, 3> cell{-1, -1, -1};
};

struct GridQuality {
  std::size_t cells = 0;
  double min_volume = 0.0, max_volume = 0.0;
  double min_scaled_jacobian = 0.0;
  double max_skewness = 0.0;
  double max_stretching = 0.0;
  GridLocation min_volume_at, min_jacobian_at, max_skewness_at, max_stretching_at;
};

/// Quality figures of every real cell of a finalized grid.
GridQuality grid_quality(const MultiblockGrid& grid);

struct WallSpacing {
  std::size_t faces = 0;                      // wall faces considered
  double min_height = 0.0, max_height = 0.0;  // first-cell height V/|S|
  double max_yplus = 0.0;                     // flat-plate estimate over faces with x ≥ x_min
  double mean_yplus = 0.0;                    // area-weighted mean over the same faces
  double leading_edge_yplus = 0.0;            // at the most upstream face with x > 0
};

/// Wall spacing of the patches named in `patch_names` (all "wall" patches if empty).
/// `reynolds` is based on `reference_length` L and the free-stream speed; x is measured
/// along `flow_direction` from the patches' most upstream node; faces with x < x_min·L
/// are left out of max/mean. Throws InputError if no patch matches.
WallSpacing wall_spacing(const MultiblockGrid& grid, const std::vector<std::string>& patch_names,
                         double reynolds, double reference_length, const Vec3& flow_direction,
                         double x_min = 0.01);

/// Multi-line human-readable report (for logs and `fsi mesh`).
std::string quality_report(const GridQuality& q);
std::string wall_spacing_report(const WallSpacing& w, double reynolds);

}  // namespace fsi::fluid
