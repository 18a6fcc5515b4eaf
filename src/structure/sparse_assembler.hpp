#pragma once
// Sparse assembly with a fixed pattern. The CSC pattern of the global matrix is
// built ONCE from the element connectivity (each element lists its global
// equation numbers, -1 for an eliminated DOF) together with a scatter map from
// every (element, local row, local column) to its slot in the value array.
// Each Newton iteration then only refills the values: no searching, no
// re-allocation, and the symbolic factorisation of the solver can be reused.
//
// Parallel refill: elements are greedily coloured so that no two elements of
// one colour share an equation; colours are processed one after the other,
// the elements of one colour in parallel (OpenMP) without write conflicts.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

namespace fsi::structure {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseAssembler {
 public:
  SparseAssembler() = default;
  /// `element_dofs[e]` = global equation numbers of element e's local DOFs
  /// (any length; -1 marks a DOF that is eliminated). `num_equations` = size
  /// of the global system. Throws std::invalid_argument for an index out of range.
  SparseAssembler(const std::vector<std::vector<int>>& element_dofs, int num_equations);

  int num_equations() const { return n_; }
  int num_elements() const { return static_cast<int>(offsets_.size()) - 1; }
  /// The matrix with the fixed pattern (values as last assembled).
  SparseMatrix& matrix() { return matrix_; }
  const SparseMatrix& matrix() const { return matrix_; }

  /// Sets all values of the matrix to zero (the pattern is kept).
  void zero();
  /// Adds the element matrix `ke` (local size × local size, column-major,
  /// any Eigen dense matrix) of element `e`. Safe to call concurrently for
  /// elements that share no equation (one colour): see for_each_element.
  template <typename Derived>
  void add_matrix(int e, const Eigen::MatrixBase<Derived>& ke) {
    const int begin = offsets_[e];
    const int m = offsets_[e + 1] - begin;
    const int* slot = scatter_.data() + static_cast<std::size_t>(scatter_offsets_[e]);
    double* values = matrix_.valuePtr();
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int s = slot[j * m + i];
        if (s >= 0) values[s] += ke(i, j);
      }
  }
  /// Adds the element vector `fe` into `global` (size num_equations()).
  template <typename Derived>
  void add_vector(int e, const Eigen::MatrixBase<Derived>& fe, Eigen::VectorXd& global) const {
    const int begin = offsets_[e];
    const int m = offsets_[e + 1] - begin;
    for (int i = 0; i < m; ++i) {
      const int g = dofs_[begin + i];
      if (g >= 0) global[g] += fe[i];
    }
  }

  /// Calls `body(e)` for every element: colour by colour, the elements of a
  /// colour in parallel when `parallel` is true. `body` may call add_matrix /
  /// add_vector for its own element e without locking. An exception thrown
  /// by `body` is rethrown (the first one) after the colour has finished.
  /// When no colour would run in parallel (`parallel` false, or every colour
  /// below set_min_parallel_colour), one serial pass in element order (cache
  /// locality); an exception then leaves at once.
  void for_each_element(const std::function<void(int)>& body, bool parallel = true) const;

  /// Colours with fewer elements run serially (default 256: a team barrier
  /// costs more than a few hundred element evaluations). Tests set 1.
  void set_min_parallel_colour(int n) { min_parallel_ = n; }

  int num_colours() const { return static_cast<int>(colour_offsets_.size()) - 1; }
  /// Equation numbers of element e (with -1 for eliminated DOFs).
  std::vector<int> element_dofs(int e) const;

 private:
  int n_ = 0;
  std::vector<int> offsets_{0};  // element e's DOFs: dofs_[offsets_[e] .. offsets_[e+1])
  std::vector<int> dofs_;
  std::vector<long> scatter_offsets_;  // start of element e's m×m slot block
  std::vector<int> scatter_;           // value slot of (e, i, j), -1 if eliminated
  std::vector<int> colour_offsets_{0};
  std::vector<int> colour_elements_;
  SparseMatrix matrix_;
  int min_parallel_ = 256;
};

}  // namespace fsi::structure
