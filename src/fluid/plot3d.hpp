#pragma once
// Plot3D multi-block "whole" grid files, ASCII, 3D (x, y, z node coordinates):
//   nblocks
//   ni_1 nj_1 nk_1  ni_2 nj_2 nk_2 ...        (node counts)
//   block 1: all x (i fastest, then j, then k), all y, all z; block 2: ...
// Values are written with 17 significant digits, so write → read is exact.
// Also the common Fortran-unformatted binary form of the same file (what
// structured codes exchange): sequential records, each framed by 4-byte length
// markers, record 1 = nblocks (int32), record 2 = the 3·nblocks node counts
// (int32), then one record per block with x, y, z (real*4 or real*8). The reader
// detects binary vs ASCII, the byte order (from the first record marker, which
// must be 4) and the precision (from the block record lengths). Every header is
// checked against the file size before anything is allocated.

#include <filesystem>
#include <string>
#include <vector>

#include "fluid/multiblock_grid.hpp"

namespace fsi::fluid {

struct Plot3dBlock {
  int ni = 0, nj = 0, nk = 0;  // node counts (cells + 1)
  std::vector<Vec3> xyz;       // ni·nj·nk nodes, i fastest
};

enum class Plot3dEncoding { ascii, binary };
enum class ByteOrder { little, big };

struct Plot3dWriteOptions {
  Plot3dEncoding encoding = Plot3dEncoding::ascii;
  ByteOrder byte_order = ByteOrder::little;  // binary only
  bool single_precision = false;             // binary only: real*4 instead of real*8
};

/// What read_plot3d found.
struct Plot3dFileInfo {
  Plot3dEncoding encoding = Plot3dEncoding::ascii;
  ByteOrder byte_order = ByteOrder::little;
  bool single_precision = false;
};

/// Reads ASCII or binary (detected). Throws InputError naming the file and what
/// is missing or malformed (bad header, header larger than the file, bad record
/// markers, non-numeric token, non-finite value, file ending early, trailing data).
std::vector<Plot3dBlock> read_plot3d(const std::filesystem::path& file, Plot3dFileInfo* info = nullptr);
void write_plot3d(const std::filesystem::path& file, const std::vector<Plot3dBlock>& blocks,
                  const Plot3dWriteOptions& options = {});

/// The [grid] section of a fluid case file that reads `file_name` (the grid's
/// Plot3D export) back with all of the grid's patches and connections, ranges
/// included ([[grid.patch]] and [[grid.interface]] entries; fluid_case.hpp).
std::string plot3d_case_grid_section(const MultiblockGrid& grid, const std::string& file_name);

/// Real nodes of every block of a grid.
std::vector<Plot3dBlock> plot3d_blocks(const MultiblockGrid& grid);
/// Blocks (without patches) named "<prefix><index>"; a Plot3D block needs at least 2 nodes per direction.
std::vector<StructuredBlock> structured_blocks(const std::vector<Plot3dBlock>& blocks,
                                               const std::string& name_prefix = "block");

}  // namespace fsi::fluid
