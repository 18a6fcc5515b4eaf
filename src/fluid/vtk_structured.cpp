#include "fluid/vtk_structured.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"

namespace fsi::fluid {

namespace {
void write_file(const std::filesystem::path& file, const fmt::memory_buffer& buf) {
  std::ofstream out(file);
  if (!out) throw InputError(fmt::format("{}: cannot open for writing", file.string()));
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  if (!out) throw InputError(fmt::format("{}: write failed", file.string()));
}
}  // namespace

void write_vts(const std::filesystem::path& file, const StructuredBlock& block,
               const std::vector<VtkCellArray>& arrays) {
  fmt::memory_buffer buf;
  auto out = std::back_inserter(buf);
  const int ni = block.ni(), nj = block.nj(), nk = block.nk();
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"1.0\" "
                 "byte_order=\"LittleEndian\">\n  <StructuredGrid WholeExtent=\"0 {0} 0 {1} 0 {2}\">\n"
                 "    <Piece Extent=\"0 {0} 0 {1} 0 {2}\">\n      <Points>\n"
                 "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
                 ni, nj, nk);
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const Vec3& x = block.node(i, j, k);
        fmt::format_to(out, "{} {} {}\n", x.x(), x.y(), x.z());
      }
  fmt::format_to(out, "        </DataArray>\n      </Points>\n      <CellData>\n");
  for (const auto& a : arrays) {
    if (a.field == nullptr || !(a.field->layout() == block.layout()))
      throw InputError(fmt::format("{}: cell array '{}' is not a field of block '{}'", file.string(), a.name,
                                   block.name()));
    const int nc = a.components > 0 ? a.components : a.field->nvar() - a.first;
    if (a.first < 0 || nc < 1 || a.first + nc > a.field->nvar())
      throw InputError(
          fmt::format("{}: cell array '{}': components [{}, {}) outside the field's {} variables",
                      file.string(), a.name, a.first, a.first + nc, a.field->nvar()));
    fmt::format_to(
        out, "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
        a.name, nc);
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
          const double* v = a.field->cell(i, j, k);
          for (int c = 0; c < nc; ++c) {
            const double x = v[a.first + c];
            if (!std::isfinite(x))
              throw NumericalError(
                  fmt::format("{}: cell array '{}' component {} of block '{}' cell ({}, {}, {}) is {}",
                              file.string(), a.name, c, block.name(), i, j, k, x));
            fmt::format_to(out, "{}{}", x, c + 1 == nc ? '\n' : ' ');
          }
        }
    fmt::format_to(out, "        </DataArray>\n");
  }
  fmt::format_to(out, "      </CellData>\n    </Piece>\n  </StructuredGrid>\n</VTKFile>\n");
  write_file(file, buf);
}

std::vector<std::filesystem::path> write_vtm(const std::filesystem::path& vtm, const MultiblockGrid& grid,
                                             const std::vector<std::vector<VtkCellArray>>& arrays) {
  if (!arrays.empty() && arrays.size() != static_cast<std::size_t>(grid.block_count()))
    throw InputError(
        fmt::format("{}: {} array lists for {} blocks", vtm.string(), arrays.size(), grid.block_count()));
  const std::string stem = vtm.stem().string();
  std::vector<std::filesystem::path> files;
  fmt::memory_buffer buf;
  auto out = std::back_inserter(buf);
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" "
                 "byte_order=\"LittleEndian\">\n  <vtkMultiBlockDataSet>\n");
  for (int b = 0; b < grid.block_count(); ++b) {
    const std::string name = fmt::format("{}_{}.vts", stem, b);
    const auto path = vtm.parent_path() / name;
    write_vts(path, grid.block(b),
              arrays.empty() ? std::vector<VtkCellArray>{} : arrays[static_cast<std::size_t>(b)]);
    files.push_back(path);
    fmt::format_to(out, "    <DataSet index=\"{}\" name=\"{}\" file=\"{}\"/>\n", b, grid.block(b).name(),
                   name);
  }
  fmt::format_to(out, "  </vtkMultiBlockDataSet>\n</VTKFile>\n");
  write_file(vtm, buf);
  return files;
}

}  // namespace fsi::fluid
