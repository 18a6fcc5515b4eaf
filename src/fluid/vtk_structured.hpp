#pragma once
// ParaView output of structured blocks: one XML StructuredGrid file (.vts,
// ASCII) per block with named cell-data arrays of any number of components,
// and a multiblock file (.vtm) referencing them. Numbers are written in the
// shortest form that reads back to the same double (fmt's "{}"), so every value
// round-trips exactly: the output is as precise as the solver's state.

#include <filesystem>
#include <string>
#include <vector>

#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

/// A cell-data array: `components` values per real cell starting at variable
/// `first` of the field (components = 0: all remaining variables).
struct VtkCellArray {
  std::string name;
  const Field* field = nullptr;
  int first = 0;
  int components = 0;
};

/// Writes one block. Throws InputError for a field of another layout or a bad
/// component range, NumericalError (naming array, block and cell) for a
/// non-finite value.
void write_vts(const std::filesystem::path& file, const StructuredBlock& block,
               const std::vector<VtkCellArray>& arrays);

/// Writes `vtm` and, next to it, "<vtm stem>_<b>.vts" for every block b
/// (arrays[b] are block b's arrays; arrays may be empty for geometry only).
/// Returns the .vts paths.
std::vector<std::filesystem::path> write_vtm(const std::filesystem::path& vtm, const MultiblockGrid& grid,
                                             const std::vector<std::vector<VtkCellArray>>& arrays = {});

}  // namespace fsi::fluid
