// Field output at full precision (issue 8 item 13: cell data were written with
// 10 significant digits, so a freestream check could not be read back below
// ~5e-10). Write values that need all 17 digits, parse the file back with the
// C library's strtod and compare bit for bit.
#include "fluid/vtk_structured.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fluid/grid_generators.hpp"

using namespace fsi::fluid;

namespace {

/// The numbers between the opening and closing tag of the DataArray `name`.
std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const auto tag = xml.find("Name=\"" + name + "\"");
  EXPECT_NE(tag, std::string::npos) << name;
  const auto begin = xml.find('>', tag) + 1;
  const auto end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> v;
  std::string t;
  while (in >> t) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

}  // namespace

TEST(VtkStructured, CellDataReadBackBitForBit) {
  BoxSpec b;
  b.ni = 3;
  b.nj = 2;
  b.nk = 1;
  b.distortion = 0.05;  // node coordinates that are not short decimals
  const MultiblockGrid g = cartesian_box(b);
  const auto& blk = g.block(0);
  Field f = blk.make_field(2);
  std::vector<double> expect;
  int n = 0;
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i, ++n) {
        double* c = f.cell(blk.layout().index(i, j, k));
        c[0] = 1.0 + n * 1e-15;  // differs from 1 in the 16th digit
        c[1] = std::nextafter(1.0 / 3.0 * (n + 1), 2.0) * std::pow(10.0, -300 + 60 * n);
        expect.push_back(c[0]);
        expect.push_back(c[1]);
      }
  const auto file = std::filesystem::temp_directory_path() / "fsi_test_vtk_structured.vts";
  write_vts(file, blk, {{"pair", &f, 0, 2}});
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  std::filesystem::remove(file);
  const auto got = data_array(text.str(), "pair");
  ASSERT_EQ(got.size(), expect.size());
  for (std::size_t m = 0; m < got.size(); ++m) EXPECT_EQ(got[m], expect[m]) << "value " << m;
  // the node coordinates as well
  const auto pts_at = text.str().find("<Points>");
  ASSERT_NE(pts_at, std::string::npos);
  std::istringstream pts(text.str().substr(text.str().find('>', text.str().find("<DataArray", pts_at)) + 1));
  for (int k = 0; k <= blk.nk(); ++k)
    for (int j = 0; j <= blk.nj(); ++j)
      for (int i = 0; i <= blk.ni(); ++i)
        for (int d = 0; d < 3; ++d) {
          std::string t;
          pts >> t;
          EXPECT_EQ(std::strtod(t.c_str(), nullptr), blk.node(i, j, k)[d]) << i << ' ' << j << ' ' << k;
        }
}
