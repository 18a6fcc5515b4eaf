#pragma once
// One structured block of the cell-centred finite-volume grid (seed §2.1):
// ni × nj × nk hexahedral cells, node coordinates, two ghost layers, and the
// finite-volume metrics (face area vectors, volumes, centres).
//
// Index conventions (all in block index space, ghosts included):
//   nodes   (i, j, k), i ∈ [−G, ni+G], real nodes i ∈ [0, ni]          (G = kGhost = 2)
//   cells   (i, j, k), i ∈ [−G, ni+G−1], real cells i ∈ [0, ni−1]; cell (i,j,k) has
//           nodes (i..i+1, j..j+1, k..k+1)
//   i-faces (i, j, k), i ∈ [−G, ni+G], j ∈ [−G, nj+G−1], k ∈ [−G, nk+G−1]; face i lies
//           between cells (i−1, j, k) and (i, j, k); real faces i ∈ [0, ni] over real j, k
//   (j- and k-faces likewise with the roles of the directions exchanged.)
// Nodes, cells and faces of every direction share one padded layout
// (BlockLayout): the linear index of (i, j, k) is the same for all of them,
// neighbours in direction d are ± layout.stride(d) apart, and the d-face with
// the linear index of cell c lies on the low side of c (between c − stride(d)
// and c). Slots that have no object (e.g. cell i = ni+G) hold zeros.
//
// Face vector orientation: S points towards increasing index, from cell
// (i−1) to cell (i). The outward vectors of cell c are
//   −S_d(c) and +S_d(c + stride(d)), d = 0, 1, 2,
// and they sum to zero to round-off (each S is the vector area of its node
// loop, ½ d₁ × d₂ of the face diagonals).
//
// Looping over the real faces of direction d (fluxes): with n = layout.counts(),
//   for k in [0, n_k + (d==2)), j in [0, n_j + (d==1)), i in [0, n_i + (d==0)):
//     c = layout.index(i, j, k); S = face_vectors(d)[c];   // face between c − stride(d) and c
//     F = flux(q[c − 2 s], q[c − s], q[c], q[c + s], S);    // s = stride(d): MUSCL needs 2 ghosts
//     R[c − s] += F; R[c] −= F;                             // (skip R of ghost cells)
// Zero-area faces (collapsed lines) have S = 0 exactly: skip them or let F·0 vanish.
//
// Moving/deforming grids: set_real_nodes() then (through MultiblockGrid)
// fill the ghost nodes and compute_metrics() again; swept_volumes(d) is the
// storage for the face swept volumes δV_f of the geometric conservation law,
// filled by the grid-motion unit (not here).

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace fsi::fluid {

/// Number of ghost layers around every block.
inline constexpr int kGhost = 2;

/// The six faces of a block: direction (0 = i, 1 = j, 2 = k) and side.
enum class Face { i_min = 0, i_max = 1, j_min = 2, j_max = 3, k_min = 4, k_max = 5 };

inline constexpr std::array<Face, 6> kAllFaces = {Face::i_min, Face::i_max, Face::j_min,
                                                  Face::j_max, Face::k_min, Face::k_max};
inline int face_direction(Face f) {
  return static_cast<int>(f) / 2;
}
inline bool face_is_max(Face f) {
  return static_cast<int>(f) % 2 == 1;
}
inline Face make_face(int direction, bool is_max) {
  return static_cast<Face>(2 * direction + (is_max ? 1 : 0));
}
/// "i_min", "i_max", ... (also accepted by parse_face).
std::string_view face_name(Face f);
/// Parses a face name; throws InputError listing the allowed names.
Face parse_face(std::string_view name);
/// The two tangential directions of a face in ascending order (i-face → j, k; j-face → i, k; k-face → i, j).
inline std::array<int, 2> tangential_directions(Face f) {
  const int d = face_direction(f);
  return d == 0 ? std::array<int, 2>{1, 2} : (d == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1});
}

/// Padded index space of one block, shared by nodes, cells, faces and fields.
class BlockLayout {
 public:
  BlockLayout() = default;
  BlockLayout(int ni, int nj, int nk);

  int ni() const { return n_[0]; }
  int nj() const { return n_[1]; }
  int nk() const { return n_[2]; }
  /// Cells in direction d (0, 1, 2).
  int n(int d) const { return n_[static_cast<std::size_t>(d)]; }
  std::array<int, 3> counts() const { return n_; }
  /// Distance in linear index between neighbours in direction d.
  std::ptrdiff_t stride(int d) const { return stride_[static_cast<std::size_t>(d)]; }
  /// Linear index of (i, j, k); valid for −G ≤ i ≤ ni+G (etc.).
  std::ptrdiff_t index(int i, int j, int k) const {
    return (i + kGhost) + stride_[1] * (j + kGhost) + stride_[2] * (k + kGhost);
  }
  std::ptrdiff_t index(const std::array<int, 3>& ijk) const { return index(ijk[0], ijk[1], ijk[2]); }
  /// Inverse of index().
  std::array<int, 3> ijk(std::ptrdiff_t index) const;
  /// Number of slots: (ni+1+2G)(nj+1+2G)(nk+1+2G).
  std::size_t size() const { return size_; }
  /// Real cells ni·nj·nk.
  std::size_t cell_count() const {
    return static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) *
           static_cast<std::size_t>(n_[2]);
  }
  bool operator==(const BlockLayout& o) const { return n_ == o.n_; }

 private:
  std::array<int, 3> n_{0, 0, 0};
  std::array<std::ptrdiff_t, 3> stride_{1, 0, 0};
  std::size_t size_ = 0;
};

/// nvar values per cell (ghosts included), stored contiguously per cell:
/// value v of the cell with linear index c is data()[c·nvar + v].
class Field {
 public:
  Field() = default;
  Field(const BlockLayout& layout, int nvar, double init = 0.0);

  const BlockLayout& layout() const { return layout_; }
  int nvar() const { return nvar_; }
  double& operator()(int i, int j, int k, int v) { return values_[offset(layout_.index(i, j, k), v)]; }
  double operator()(int i, int j, int k, int v) const { return values_[offset(layout_.index(i, j, k), v)]; }
  /// The nvar values of the cell with linear index c.
  double* cell(std::ptrdiff_t c) { return values_.data() + offset(c, 0); }
  const double* cell(std::ptrdiff_t c) const { return values_.data() + offset(c, 0); }
  double* cell(int i, int j, int k) { return cell(layout_.index(i, j, k)); }
  const double* cell(int i, int j, int k) const { return cell(layout_.index(i, j, k)); }
  std::span<double> values() { return values_; }
  std::span<const double> values() const { return values_; }
  void fill(double value);

 private:
  std::size_t offset(std::ptrdiff_t c, int v) const {
    return static_cast<std::size_t>(c) * static_cast<std::size_t>(nvar_) + static_cast<std::size_t>(v);
  }
  BlockLayout layout_;
  int nvar_ = 0;
  std::vector<double> values_;
};

/// Vector area of the quadrilateral p00 → p10 → p11 → p01 (½ of the cross
/// product of its diagonals): exact ∫ n dA of the bilinear face, zero for a
/// face collapsed to a line or a point.
Vec3 quad_vector(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01);

/// Centre of the bilinear face x(u,v) = p00 + b u + c v + d uv used for face
/// values: the centroid weighted by the area projected on S (∫ x (n·S) dA / |S|²).
/// On a planar face this is the area centroid, which makes Σ_f S_f x_fᵀ = V I
/// exact for planar-faced cells (Green-Gauss is exact for linear fields); on a
/// zero-area face it is the node average (no division by zero).
Vec3 quad_centre(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01);

class StructuredBlock {
 public:
  /// `nodes`: the (ni+1)(nj+1)(nk+1) real nodes, i fastest, then j, then k.
  /// Throws InputError on non-positive counts, a wrong node count or a
  /// non-finite coordinate. Ghost nodes are filled by fill_face_ghost_nodes()
  /// and fill_edge_ghost_nodes(); MultiblockGrid::finalize() does all of it.
  StructuredBlock(std::string name, int ni, int nj, int nk, const std::vector<Vec3>& nodes);

  const std::string& name() const { return name_; }
  const BlockLayout& layout() const { return layout_; }
  int ni() const { return layout_.ni(); }
  int nj() const { return layout_.nj(); }
  int nk() const { return layout_.nk(); }

  // ---- nodes ----
  const Vec3& node(int i, int j, int k) const { return nodes_[idx(i, j, k)]; }
  Vec3& node(int i, int j, int k) { return nodes_[idx(i, j, k)]; }
  /// All node slots by linear index (ghost nodes included).
  const std::vector<Vec3>& nodes() const { return nodes_; }
  /// Real nodes in input order (i fastest).
  std::vector<Vec3> real_nodes() const;
  /// Replaces the real nodes (a moving/deforming grid); ghosts and metrics are
  /// then stale until refilled and compute_metrics() is called.
  void set_real_nodes(const std::vector<Vec3>& nodes);

  /// Ghost nodes of the face slabs (outside one face, over its real tangential
  /// node range) for every face with skip[face] == false: reflection of the
  /// interior nodes in the tangent plane at the boundary node (ghost cells are
  /// mirror images of the boundary cells for a flat boundary), or point
  /// reflection through the boundary node where the face has no normal
  /// (collapsed lines); linear continuation where the block is too thin.
  void fill_face_ghost_nodes(const std::array<bool, 6>& skip = {});
  /// Edge and corner ghost nodes (outside two or three faces), by linear
  /// extrapolation from the face slabs. Call after the face slabs are final.
  void fill_edge_ghost_nodes();

  /// Face vectors, face centres, cell volumes and centres for every slot,
  /// ghosts included. Throws InputError naming the block and the cell (i, j, k)
  /// if a real cell has a volume ≤ 1e-12·h³ (h its longest edge); counts
  /// non-positive face-ghost volumes (ghost_cells_inverted()) and logs a warning.
  void compute_metrics();

  // ---- metrics (valid after compute_metrics) ----
  double volume(int i, int j, int k) const { return volume_[idx(i, j, k)]; }
  const Vec3& centre(int i, int j, int k) const { return centre_[idx(i, j, k)]; }
  /// Face vector of the direction-d face (i, j, k) (see the orientation above).
  const Vec3& face_vector(int d, int i, int j, int k) const { return face_vector_[dsz(d)][idx(i, j, k)]; }
  /// Centroid of the direction-d face (i, j, k) (quad_centre of its nodes), computed on
  /// demand: only the loads, the grid checks and the auxiliary-cell weights need it, and
  /// storing it cost 72 bytes per cell slot.
  Vec3 face_centre(int d, int i, int j, int k) const;
  /// Arrays by linear index.
  const std::vector<double>& volumes() const { return volume_; }
  const std::vector<Vec3>& centres() const { return centre_; }
  const std::vector<Vec3>& face_vectors(int d) const { return face_vector_[dsz(d)]; }
  /// Hook for the geometric conservation law: swept volume of each direction-d
  /// face over the current time step (empty until a grid-motion unit fills it: a grid at
  /// rest does not hold it).
  std::vector<double>& swept_volumes(int d) { return swept_volume_[dsz(d)]; }
  const std::vector<double>& swept_volumes(int d) const { return swept_volume_[dsz(d)]; }
  /// Face ghost cells (outside one face, next to a boundary face of non-zero
  /// area) with volume ≤ 0 found by the last compute_metrics(). Edge/corner
  /// ghosts and ghosts across a collapsed face (axis) are not counted: their
  /// volumes may be ≤ 0 and must not be used as volumes.
  long ghost_cells_inverted() const { return ghost_inverted_; }

  /// A zero field with this block's layout.
  Field make_field(int nvar, double init = 0.0) const { return Field(layout_, nvar, init); }
  /// True for a real cell index.
  bool is_real_cell(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < ni() && j < nj() && k < nk();
  }

 private:
  std::size_t idx(int i, int j, int k) const { return static_cast<std::size_t>(layout_.index(i, j, k)); }
  static std::size_t dsz(int d) { return static_cast<std::size_t>(d); }
  std::array<Vec3, 4> face_nodes(int d, int i, int j, int k) const;

  std::string name_;
  BlockLayout layout_;
  std::vector<Vec3> nodes_;
  std::vector<double> volume_;
  std::vector<Vec3> centre_;
  std::array<std::vector<Vec3>, 3> face_vector_;
  std::array<std::vector<double>, 3> swept_volume_;
  long ghost_inverted_ = 0;
};

}  // namespace fsi::fluid
