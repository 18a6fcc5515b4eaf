#pragma once
// The structural model: a triangle mesh, a shell section and one
// co-rotational OPT-DKT triangle per mesh triangle (seed §3.1), with the nodal
// state (current positions x_i and rotation matrices R_i), the DOF map and the
// assembly of the internal force vector and tangent stiffness.
//
// DOFs: 6 per node, ordered (ux, uy, uz, rx, ry, rz) = 3 translations and 3
// SPATIAL rotation increments: a Newton correction Δφ updates R ← exp(Δφ) R
// (seed eq. 4, multiplicative update). Constrained DOFs are eliminated from the
// system; a constrained DOF may carry a prescribed value, which is reached at
// load factor λ = 1 (value × λ; see set_load_factor).
//
// Life cycle: construct → constrain (fix) → finalize() → solve (set_load_factor,
// assemble, apply_increment, commit/revert). The element loop
// (for_each_element) and the assembler are exposed so that other assemblies
// (mass, gyroscopic, load stiffness) reuse the same pattern and colouring.

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/mesh.hpp"
#include "structure/local_element.hpp"
#include "structure/shell_section.hpp"
#include "structure/sparse_assembler.hpp"

namespace fsi::structure {

/// Component of a nodal DOF.
enum Dof : int { ux = 0, uy = 1, uz = 2, rx = 3, ry = 4, rz = 5 };
inline constexpr int kDofsPerNode = 6;
/// "ux" ... "rz".
const char* dof_name(int dof);

/// A three-node element in global DOFs (6 per node, spatial rotation increments).
class ModelElement {
 public:
  virtual ~ModelElement() = default;
  /// Global internal force (18) and tangent (18 × 18) at current nodal
  /// positions x and rotation matrices R. Must be invariant to a common
  /// translation of the three x (ShellModel passes positions relative to a node).
  virtual void force_and_tangent(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& r, Vec18& f,
                                 Mat18& k) const = 0;
  /// Centroidal stress resultants in the element's current local frame.
  virtual StressResultants resultants(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& r) const = 0;
};

/// Builds the co-rotational OPT-DKT triangle for initial node positions X.
/// Throws InputError for a degenerate triangle (the caller adds element and file).
std::unique_ptr<ModelElement> make_cr_opt_dkt(const std::array<Vec3, 3>& X, const ShellSection& section);

class ShellModel {
 public:
  /// One CR OPT-DKT triangle per mesh triangle. A degenerate triangle throws
  /// InputError naming the element number (1-based) and mesh.source.
  ShellModel(io::TriMesh mesh, std::shared_ptr<const ShellSection> section);
  /// With given elements (one per mesh triangle): tests, other element types.
  ShellModel(io::TriMesh mesh, std::shared_ptr<const ShellSection> section,
             std::vector<std::unique_ptr<ModelElement>> elements);
  ShellModel(ShellModel&&) noexcept;
  ~ShellModel();

  const io::TriMesh& mesh() const { return mesh_; }
  const ShellSection& section() const { return *section_; }
  int num_nodes() const { return static_cast<int>(mesh_.nodes.size()); }
  int num_elements() const { return static_cast<int>(mesh_.triangles.size()); }
  const ModelElement& element(int e) const { return *elements_[e]; }

  // ---- groups (unknown name → InputError listing the groups that exist) ----
  const std::vector<int>& node_group(const std::string& name) const;
  const std::vector<std::array<int, 2>>& edge_group(const std::string& name) const;
  /// Element groups; "surface" / "all" mean every element when the mesh has no such group.
  std::vector<int> element_group(const std::string& name) const;
  /// Node group, or the nodes of an edge or element group of that name.
  std::vector<int> nodes_of_group(const std::string& name) const;

  // ---- constraints (before finalize) ----
  /// Constrains DOF `dof` of `node`, with prescribed value `value` (m or rad)
  /// reached at λ = 1. Constraining twice with different values throws InputError.
  void fix(int node, int dof, double value = 0.0);
  bool is_fixed(int node, int dof) const;
  /// Numbers the free DOFs and builds the sparse pattern. Throws InputError
  /// when nothing is free.
  void finalize();
  bool finalized() const { return finalized_; }
  bool has_nonzero_prescribed() const;

  // ---- DOF map ----
  int num_equations() const { return neq_; }
  /// Equation number of (node, dof), −1 when constrained.
  int equation(int node, int dof) const { return eq_[static_cast<std::size_t>(node) * kDofsPerNode + dof]; }
  SparseAssembler& assembler() { return assembler_; }
  const SparseAssembler& assembler() const { return assembler_; }

  // ---- state ----
  const std::vector<Vec3>& positions() const { return x_; }
  const std::vector<Mat3>& rotations() const { return r_; }
  /// u = x − X, kept as the state itself (full precision, not x − X rounded).
  Vec3 displacement(int node) const { return u_[node]; }
  /// log(R_i): the total rotation vector of node i (|θ| ≤ π).
  Vec3 rotation_vector(int node) const;
  /// Current positions of element e's nodes RELATIVE to the reference position of
  /// its first node, x_a − X_1 = (X_a − X_1) + u_a (elements are invariant to a
  /// common translation; this keeps round-off at ε·h, not ε·|x|), and rotations.
  void element_state(int e, std::array<Vec3, 3>& x, std::array<Mat3, 3>& r) const;

  /// Newton correction on the free DOFs: x += Δu, R ← exp(Δφ) R. Throws
  /// NumericalError for a non-finite increment.
  void apply_increment(const VecX& du);
  /// Moves every constrained DOF to λ × its prescribed value (translations
  /// x = X + λ v; rotations by the spatial increment (λ − λ_old) v about the
  /// fixed global axis: exact for prescribed rotations about one axis).
  void set_load_factor(double lambda);
  double load_factor() const { return lambda_; }
  /// Committed state (for step cuts and undo): commit() stores, revert() restores.
  void commit();
  void revert();
  /// Back to the undeformed configuration (λ = 0).
  void reset();

  // ---- assembly ----
  /// Internal force on the free DOFs (size num_equations()) and, when `tangent`,
  /// the tangent into assembler().matrix() (zeroed first). Parallel over elements.
  /// Throws NumericalError if an element returns a non-finite force.
  void assemble_internal(VecX& f, bool tangent);
  /// Internal force on all 6 N DOFs (reactions at constrained DOFs).
  VecX internal_force_full() const;
  /// Maps a full 6N vector to the free DOFs.
  VecX reduce(const VecX& full) const;
  /// Calls body(e) for every element (colour by colour; parallel when `parallel`).
  void for_each_element(const std::function<void(int)>& body, bool parallel = true) const;
  /// Centroidal stress resultants of element e in its current local frame.
  StressResultants resultants(int e) const;

 private:
  io::TriMesh mesh_;
  std::shared_ptr<const ShellSection> section_;
  std::vector<std::unique_ptr<ModelElement>> elements_;
  std::vector<int> eq_;             // 6N: equation or −1
  std::vector<char> fixed_;         // 6N
  std::vector<double> prescribed_;  // 6N
  int neq_ = 0;
  bool finalized_ = false;
  SparseAssembler assembler_;
  std::vector<Vec3> x_;  // X + u (positions, for output and follower loads)
  std::vector<Vec3> u_;  // displacements: the translational state
  std::vector<Mat3> r_;
  double lambda_ = 0.0;
  std::vector<Vec3> x_committed_, u_committed_;
  std::vector<Mat3> r_committed_;
  double lambda_committed_ = 0.0;
};

}  // namespace fsi::structure
