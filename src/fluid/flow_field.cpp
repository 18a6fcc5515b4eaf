#include "fluid/flow_field.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fsi::fluid {

std::string CellLocation::text() const {
  return fmt::format("block '{}' (#{}) cell ({}, {}, {})", block_name, block, i, j, k);
}

FlowField::FlowField(const MultiblockGrid& grid, const Vec5& q) {
  for (const auto& b : grid.blocks()) {
    Field f = b.make_field(5);
    for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(f.layout().size()); ++c) cell_q(f, c) = q;
    blocks_.push_back(std::move(f));
  }
}

void FlowField::set_from_function(const MultiblockGrid& grid, const std::function<Vec5(const Vec3&)>& f) {
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i)
          cell_q(block(b), blk.layout().index(i, j, k)) = f(blk.centre(i, j, k));
  }
}

std::optional<CellLocation> FlowField::find_inadmissible(const MultiblockGrid& grid) const {
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const auto q = cell_q(block(b), blk.layout().index(i, j, k));
          if (!q.allFinite() || !(q[kP] > 0.0) || !(q[kT] > 0.0)) return CellLocation{b, blk.name(), i, j, k};
        }
  }
  return std::nullopt;
}

std::optional<CellLocation> FlowField::find_non_finite(const MultiblockGrid& grid) const {
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i)
          if (!cell_q(block(b), blk.layout().index(i, j, k)).allFinite())
            return CellLocation{b, blk.name(), i, j, k};
  }
  return std::nullopt;
}

CellLocation FlowField::fastest_cell(const MultiblockGrid& grid) const {
  CellLocation best{0, grid.block(0).name(), 0, 0, 0};
  double best_m = -1.0;
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const Vec5 qc = cell_q(block(b), blk.layout().index(i, j, k));
          const double m = qc.segment<3>(kU).norm() / std::sqrt(qc[kT]);
          if (m > best_m) {
            best_m = m;
            best = CellLocation{b, blk.name(), i, j, k};
          }
        }
  }
  return best;
}

}  // namespace fsi::fluid
