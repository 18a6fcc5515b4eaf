#include "structure/sparse_assembler.hpp"

#include "core/parallel_errors.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

namespace fsi::structure {

SparseAssembler::SparseAssembler(const std::vector<std::vector<int>>& element_dofs, int num_equations)
    : n_(num_equations) {
  const int ne = static_cast<int>(element_dofs.size());
  offsets_.assign(1, 0);
  for (int e = 0; e < ne; ++e) {
    for (int g : element_dofs[e]) {
      if (g < -1 || g >= n_)
        throw std::invalid_argument("SparseAssembler: element " + std::to_string(e) + " has equation " +
                                    std::to_string(g) + " outside [-1, " + std::to_string(n_) + ")");
      dofs_.push_back(g);
    }
    offsets_.push_back(static_cast<int>(dofs_.size()));
  }

  // Pattern: for every column the sorted set of rows (union over elements).
  std::vector<std::vector<int>> rows(n_);
  for (int e = 0; e < ne; ++e)
    for (int a = offsets_[e]; a < offsets_[e + 1]; ++a) {
      const int col = dofs_[a];
      if (col < 0) continue;
      for (int b = offsets_[e]; b < offsets_[e + 1]; ++b)
        if (dofs_[b] >= 0) rows[col].push_back(dofs_[b]);
    }
  std::vector<int> outer(n_ + 1, 0);
  for (int c = 0; c < n_; ++c) {
    auto& r = rows[c];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    outer[c + 1] = outer[c] + static_cast<int>(r.size());
  }
  matrix_.resize(n_, n_);
  matrix_.resizeNonZeros(outer[n_]);
  std::copy(outer.begin(), outer.end(), matrix_.outerIndexPtr());
  for (int c = 0; c < n_; ++c) std::copy(rows[c].begin(), rows[c].end(), matrix_.innerIndexPtr() + outer[c]);
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + outer[n_], 0.0);

  // Scatter map: slot of (row i, column j) of each element matrix (column-major).
  scatter_offsets_.assign(1, 0);
  for (int e = 0; e < ne; ++e) {
    const long m = offsets_[e + 1] - offsets_[e];
    scatter_offsets_.push_back(scatter_offsets_.back() + m * m);
  }
  scatter_.assign(static_cast<std::size_t>(scatter_offsets_.back()), -1);
  for (int e = 0; e < ne; ++e) {
    const int m = offsets_[e + 1] - offsets_[e];
    for (int j = 0; j < m; ++j) {
      const int col = dofs_[offsets_[e] + j];
      if (col < 0) continue;
      const int* first = matrix_.innerIndexPtr() + outer[col];
      const int* last = matrix_.innerIndexPtr() + outer[col + 1];
      for (int i = 0; i < m; ++i) {
        const int row = dofs_[offsets_[e] + i];
        if (row < 0) continue;
        const int* p = std::lower_bound(first, last, row);
        scatter_[static_cast<std::size_t>(scatter_offsets_[e] + j * m + i)] =
            static_cast<int>(p - matrix_.innerIndexPtr());
      }
    }
  }

  // Greedy colouring: an element takes the first colour none of its equations
  // already carries (equation → bit set of colours used).
  std::vector<std::vector<int>> colours;
  std::vector<std::vector<bool>> used(n_);
  std::vector<int> colour_of(ne, 0);
  for (int e = 0; e < ne; ++e) {
    int c = 0;
    for (;; ++c) {
      bool free = true;
      for (int a = offsets_[e]; a < offsets_[e + 1] && free; ++a) {
        const int g = dofs_[a];
        if (g >= 0 && c < static_cast<int>(used[g].size()) && used[g][c]) free = false;
      }
      if (free) break;
    }
    for (int a = offsets_[e]; a < offsets_[e + 1]; ++a) {
      const int g = dofs_[a];
      if (g < 0) continue;
      if (static_cast<int>(used[g].size()) <= c) used[g].resize(c + 1, false);
      used[g][c] = true;
    }
    if (static_cast<int>(colours.size()) <= c) colours.resize(c + 1);
    colours[c].push_back(e);
  }
  colour_offsets_.assign(1, 0);
  for (const auto& c : colours) {
    colour_elements_.insert(colour_elements_.end(), c.begin(), c.end());
    colour_offsets_.push_back(static_cast<int>(colour_elements_.size()));
  }
}

void SparseAssembler::zero() {
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
}

void SparseAssembler::for_each_element(const std::function<void(int)>& body, bool parallel) const {
  // No colour large enough for a team (or no parallelism asked): one serial pass in
  // element order instead of colour by colour. Neighbouring elements share matrix rows,
  // so their scatter-adds hit the cache (the colours spread each pass over the whole
  // matrix): the Heathcote plate's evaluation (936 triangles, 8 colours of ~120) takes
  // 14 % less time. The order depends on the mesh only, never on the thread count.
  bool any_parallel = false;
  for (int c = 0; parallel && c < num_colours(); ++c)
    any_parallel = any_parallel || colour_offsets_[c + 1] - colour_offsets_[c] >= min_parallel_;
  if (!any_parallel) {
    const int ne = static_cast<int>(colour_elements_.size());
    for (int e = 0; e < ne; ++e) body(e);
    return;
  }
  for (int c = 0; c < num_colours(); ++c) {
    const int begin = colour_offsets_[c];
    const int end = colour_offsets_[c + 1];
    ParallelErrors errors;  // an exception may not leave an OpenMP region: keep the first, rethrow
    // Small colours run serially: a team barrier costs more than a few hundred
    // element evaluations, and far more on an oversubscribed machine.
    const bool par = parallel && end - begin >= min_parallel_;
#pragma omp parallel for schedule(dynamic, 16) if (par)
    for (int k = begin; k < end; ++k) errors.run([&] { body(colour_elements_[k]); });
    errors.rethrow();
  }
}

std::vector<int> SparseAssembler::element_dofs(int e) const {
  return {dofs_.begin() + offsets_[e], dofs_.begin() + offsets_[e + 1]};
}

}  // namespace fsi::structure
