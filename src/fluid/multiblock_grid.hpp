#pragma once
// Multi-block structured grid: blocks, boundary patches and one-to-one
// connectivity (seed §2.1: cell-centred finite volumes on structured blocks).
//
// Every cell face on a block boundary belongs to exactly one patch:
//   - a boundary patch: type wall | farfield | symmetry | inflow | outflow;
//   - one side of a connection (type "interface" or "periodic"): a one-to-one
//     match of nodes with another patch, of the same block or another one, in
//     any index orientation (8 possibilities, found from the coordinates).
//     A C-grid wake cut is a block face connected to itself with the index
//     reversed; a periodic pair matches after a translation.
// Collapsed grid lines (block faces or edges degenerated to a line/point) are
// allowed: their faces have zero area, which the metrics handle.
//
// Patch ranges are cell ranges [lo, hi) along the face's two tangential
// directions in ascending order (i-face: j, k; j-face: i, k; k-face: i, j).
//
// Ghost cells: after finalize() the ghost nodes next to a connection are copies
// of the donor's nodes (translated for periodic), so ghost-cell geometry equals
// the donor cells' geometry; elsewhere ghost nodes are reflections (see
// StructuredBlock). exchange() copies field values into the ghost cells of all
// connections (both layers, over the patch's real tangential range; edge and
// corner ghost cells only on request).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fluid/structured_block.hpp"

namespace fsi::fluid {

/// Cell range on a block face: [lo[0], hi[0]) × [lo[1], hi[1]) along tangential_directions(face).
struct PatchRange {
  std::array<int, 2> lo{0, 0};
  std::array<int, 2> hi{0, 0};
  int size(int t) const { return hi[static_cast<std::size_t>(t)] - lo[static_cast<std::size_t>(t)]; }
};

struct BoundaryPatch {
  int block = 0;
  Face face = Face::i_min;
  PatchRange range;
  std::string type;     // one of MultiblockGrid::patch_types()
  std::string name;     // user label (may be empty)
  int connection = -1;  // index into connections() for "interface"/"periodic", else -1
};

/// Rigid map of a periodic pair: x_b = rotation (x_a − origin) + origin + translation
/// (a translation, a rotation about an axis through `origin`, or both).
struct PeriodicTransform {
  Mat3 rotation = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
  Vec3 translation = Vec3::Zero();
  /// Rotation by angle_rad about the unit vector along `axis` through `origin` (right-hand rule).
  static PeriodicTransform rotation_about(const Vec3& axis, double angle_rad,
                                          const Vec3& origin = Vec3::Zero());
  static PeriodicTransform shift(const Vec3& translation);
  bool rotates() const { return !(rotation == Mat3::Identity()); }
  /// Point of b matching point x of a, and the inverse.
  Vec3 to_b(const Vec3& x) const { return rotation * (x - origin) + origin + translation; }
  Vec3 to_a(const Vec3& x) const { return rotation.transpose() * (x - origin - translation) + origin; }
};

/// One-to-one match between patch a and patch b. Tangential index t (0/1) of a
/// runs along tangential index perm[t] of b, in the same sense if sign[t] = +1
/// and reversed if −1. Matching nodes satisfy x_b = transform.to_b(x_a)
/// (x_b = x_a for an interface).
struct Connection {
  int patch_a = 0;
  int patch_b = 0;
  std::array<int, 2> perm{0, 1};
  std::array<int, 2> sign{1, 1};
  bool periodic = false;
  Vec3 translation = Vec3::Zero();  // = transform.translation
  PeriodicTransform transform;
  /// Largest node mismatch found when the connection was made (absolute length).
  double max_mismatch = 0.0;
};

class MultiblockGrid {
 public:
  /// "wall", "farfield", "symmetry", "inflow", "outflow", "periodic", "interface".
  static const std::vector<std::string>& patch_types();

  /// Adds a block and returns its index.
  int add_block(StructuredBlock block);
  /// A boundary patch of a physical type; without `range` the whole face.
  /// Throws InputError for an unknown type (listing the allowed ones), for
  /// "interface"/"periodic" (use connect / connect_periodic) and for a range outside the face.
  int add_boundary(int block, Face face, const std::string& type, const std::string& name = "",
                   std::optional<PatchRange> range = {});
  /// One-to-one interface between two patches (same block allowed: wake cut).
  /// The orientation is found from the node coordinates; throws InputError
  /// naming both blocks and faces if the sizes differ or no orientation matches
  /// within rel_tol × (mean edge length of the patch).
  int connect(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b, Face face_b,
              std::optional<PatchRange> range_b, const std::string& name = "", double rel_tol = 1e-8);
  /// Periodic pair: nodes match after x_b = x_a + translation.
  int connect_periodic(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b, Face face_b,
                       std::optional<PatchRange> range_b, const Vec3& translation,
                       const std::string& name = "", double rel_tol = 1e-8);
  /// Periodic pair under a general rigid map (rotational periodicity: x_b = R (x_a − o) + o).
  int connect_periodic(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b, Face face_b,
                       std::optional<PatchRange> range_b, const PeriodicTransform& transform,
                       const std::string& name = "", double rel_tol = 1e-8);

  /// Checks that every boundary cell face is covered by exactly one patch
  /// (InputError naming the block, face and cell otherwise), fills all ghost
  /// nodes and computes the metrics of every block.
  void finalize();
  /// After moving real nodes (block(b).set_real_nodes): ghost nodes and metrics again.
  void update_metrics();
  bool finalized() const { return finalized_; }

  /// Copies values into the ghost cells of every connection, for one field per
  /// block (fields[b] must have block b's layout), layer 1 of all connections
  /// before layer 2. Values are copied as they are, except the three components
  /// [vector_first, vector_first + 3) (a vector such as the velocity; −1: none),
  /// which are rotated across a rotated periodic pair (u_b = R u_a into b, Rᵀ into a). Without include_edges
  /// only the patch's own ghost cells are written (real tangential range); with it the range also extends
  /// kGhost cells past each patch end that reaches the edge of its face, filling edge/corner ghosts from the
  /// donor's cells there (the donor's real cells, or its ghosts, which should then already hold their
  /// boundary values: apply boundary conditions first, then exchange with include_edges).
  void exchange(std::vector<Field>& fields, bool include_edges = false, int vector_first = -1) const;

  int block_count() const { return static_cast<int>(blocks_.size()); }
  const StructuredBlock& block(int b) const { return blocks_.at(static_cast<std::size_t>(b)); }
  StructuredBlock& block(int b) { return blocks_.at(static_cast<std::size_t>(b)); }
  const std::vector<StructuredBlock>& blocks() const { return blocks_; }
  const std::vector<BoundaryPatch>& patches() const { return patches_; }
  const std::vector<Connection>& connections() const { return connections_; }
  /// One field per block, all with nvar variables.
  std::vector<Field> make_fields(int nvar, double init = 0.0) const;
  /// Real cells in all blocks.
  std::size_t cell_count() const;

  /// Index (i, j, k) of a node or cell given its index `normal` along the
  /// face's direction and tangential indices t0, t1 (tangential_directions order).
  static std::array<int, 3> face_ijk(Face face, int normal, int t0, int t1);

 private:
  int add_patch(int block, Face face, std::optional<PatchRange> range, const std::string& type,
                const std::string& name);
  int make_connection(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b, Face face_b,
                      std::optional<PatchRange> range_b, bool periodic, const PeriodicTransform& transform,
                      const std::string& name, double rel_tol);
  std::string describe(int patch) const;
  void fill_ghost_nodes();
  void copy_connection_nodes(const Connection& c, bool a_receives, int layer);

  std::vector<StructuredBlock> blocks_;
  std::vector<BoundaryPatch> patches_;
  std::vector<Connection> connections_;
  bool finalized_ = false;
};

}  // namespace fsi::fluid
