#pragma once
// Solution storage of the steady/unsteady flow solver: primitive variables
// Q = (p, u, v, w, T) (seed eq. 1-2) per block, in cell slots with two ghost
// layers (the padded layout of structured_block.hpp).

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/parallel_errors.hpp"
#include "fluid/gas.hpp"
#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

/// Q of the cell with linear index c of a 5-variable field.
inline Eigen::Map<Vec5> cell_q(Field& f, std::ptrdiff_t c) {
  return Eigen::Map<Vec5>(f.cell(c));
}
inline Eigen::Map<const Vec5> cell_q(const Field& f, std::ptrdiff_t c) {
  return Eigen::Map<const Vec5>(f.cell(c));
}

/// Whether a block is large enough for its cell/face loops to run OpenMP-parallel:
/// below ~16k cells the fork/join and barrier cost (severe on an oversubscribed
/// machine) exceeds the work, so small blocks run serially.
inline bool parallel_worthwhile(const BlockLayout& layout) {
  return layout.cell_count() >= 16384;
}

/// body(b) for every block b of the grid, where the blocks are independent (each call
/// writes only block b's data). Blocks large enough for their own OpenMP loops
/// (parallel_worthwhile) run one after another, each with all threads inside its loops;
/// the small ones are shared out among the threads (dynamic schedule), each running
/// serially inside (its loops' `if (parallel_worthwhile)` is false), so that a grid of
/// many small blocks runs in parallel too. The first exception of any call is rethrown
/// here, after the others have finished.
template <class Body>
void for_each_block(const MultiblockGrid& grid, Body&& body) {
  std::vector<int> small;
  for (int b = 0; b < grid.block_count(); ++b) {
    if (parallel_worthwhile(grid.block(b).layout()))
      body(b);
    else
      small.push_back(b);
  }
  if (small.size() == 1) body(small.front());
  if (small.size() <= 1) return;
  ParallelErrors errors;
  const auto count = static_cast<std::ptrdiff_t>(small.size());
#pragma omp parallel for schedule(dynamic)
  for (std::ptrdiff_t i = 0; i < count; ++i) errors.run([&] { body(small[static_cast<std::size_t>(i)]); });
  errors.rethrow();
}

/// f(b, i, j, k, c) for every real cell c = (i, j, k) (linear index c) of every block b,
/// serially, block by block, i fastest.
template <class F>
void for_each_real_cell(const MultiblockGrid& grid, F&& f) {
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    const auto& lay = blk.layout();
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) f(b, i, j, k, lay.index(i, j, k));
  }
}

/// A cell named for messages.
struct CellLocation {
  int block = 0;
  std::string block_name;
  int i = 0, j = 0, k = 0;
  std::string text() const;  ///< "block 'name' (#0) cell (i, j, k)"
};

class FlowField {
 public:
  FlowField() = default;
  /// One 5-variable field per block of the (finalized) grid, all set to `q`.
  FlowField(const MultiblockGrid& grid, const Vec5& q);

  /// Sets every real cell to f(centre).
  void set_from_function(const MultiblockGrid& grid, const std::function<Vec5(const Vec3&)>& f);

  int block_count() const { return static_cast<int>(blocks_.size()); }
  Field& block(int b) { return blocks_[static_cast<std::size_t>(b)]; }
  const Field& block(int b) const { return blocks_[static_cast<std::size_t>(b)]; }
  std::vector<Field>& blocks() { return blocks_; }
  const std::vector<Field>& blocks() const { return blocks_; }

  /// First real cell whose state is not admissible (non-finite entry, p <= 0 or T <= 0).
  std::optional<CellLocation> find_inadmissible(const MultiblockGrid& grid) const;
  /// First real cell with a non-finite entry (e.g. of a residual).
  std::optional<CellLocation> find_non_finite(const MultiblockGrid& grid) const;
  /// Where a failure that left every state admissible (an overflowing flux, a
  /// singular line pivot) is reported: the real cell with the largest local Mach
  /// number |u|/sqrt(T) (∝ |u|/c for an ideal gas), where a blow-up shows first.
  /// Never a ghost cell.
  CellLocation fastest_cell(const MultiblockGrid& grid) const;

 private:
  std::vector<Field> blocks_;
};

}  // namespace fsi::fluid
