// Verification of fluid/plot3d (exact ASCII and binary round trips in both byte
// orders and precisions, clear errors for truncated, oversized or malformed files) and fluid/vtk_structured
// (files and arrays).
#include "fluid/plot3d.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "core/error.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/vtk_structured.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("fsi_test_plot3d_" + std::to_string(::getpid()) + "_" + name);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Plot3dBlock> random_blocks() {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Plot3dBlock> blocks;
  for (auto dims : {std::array<int, 3>{3, 4, 2}, std::array<int, 3>{2, 2, 5}}) {
    Plot3dBlock b{dims[0], dims[1], dims[2], {}};
    for (int q = 0; q < dims[0] * dims[1] * dims[2]; ++q)
      b.xyz.emplace_back(u(gen), 1e-300 * u(gen), 3.1e17 * u(gen));  // every exponent range round-trips
    blocks.push_back(b);
  }
  blocks[0].xyz[0] = Vec3(0.1, -0.0, 1.0 / 3.0);
  return blocks;
}

TEST(Plot3d, RoundTripIsExact) {
  const auto dir = temp_dir("roundtrip");
  const auto blocks = random_blocks();
  write_plot3d(dir / "g.xyz", blocks);
  const auto back = read_plot3d(dir / "g.xyz");
  ASSERT_EQ(back.size(), blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    EXPECT_EQ(back[b].ni, blocks[b].ni);
    EXPECT_EQ(back[b].nj, blocks[b].nj);
    EXPECT_EQ(back[b].nk, blocks[b].nk);
    // 17 significant digits identify every double: bit-exact equality.
    EXPECT_EQ(back[b].xyz, blocks[b].xyz);
  }
  // Through a grid: generator → Plot3D → blocks with the same nodes.
  BoxSpec s;
  s.ni = 3;
  s.nj = 2;
  s.nk = 4;
  s.jitter = 0.3;
  const auto g = cartesian_box(s);
  write_plot3d(dir / "box.xyz", plot3d_blocks(g));
  const auto sb = structured_blocks(read_plot3d(dir / "box.xyz"));
  ASSERT_EQ(sb.size(), 1u);
  EXPECT_EQ(sb[0].ni(), 3);
  EXPECT_EQ(sb[0].real_nodes(), g.block(0).real_nodes());
  fs::remove_all(dir);
}

TEST(Plot3d, BinaryRoundTripInBothByteOrdersAndPrecisions) {
  const auto dir = temp_dir("binary");
  const auto blocks = random_blocks();
  for (ByteOrder order : {ByteOrder::little, ByteOrder::big})
    for (bool single : {false, true}) {
      Plot3dWriteOptions o;
      o.encoding = Plot3dEncoding::binary;
      o.byte_order = order;
      o.single_precision = single;
      const auto file = dir / "g.bin";
      write_plot3d(file, blocks, o);
      // File layout: 3 header records + one per block, each framed by two 4-byte markers.
      std::size_t nodes = 0;
      for (const auto& b : blocks) nodes += b.xyz.size();
      EXPECT_EQ(fs::file_size(file),
                4 + 4 + 4 + 4 + 12 * blocks.size() + 4 + 8 * blocks.size() + 3 * nodes * (single ? 4 : 8));
      {
        // The first record marker (4) in the requested byte order.
        std::ifstream in(file, std::ios::binary);
        unsigned char m[4];
        in.read(reinterpret_cast<char*>(m), 4);
        EXPECT_EQ(m[order == ByteOrder::little ? 0 : 3], 4) << "byte order of the marker";
      }
      Plot3dFileInfo info;
      const auto back = read_plot3d(file, &info);
      EXPECT_EQ(info.encoding, Plot3dEncoding::binary);
      EXPECT_EQ(info.byte_order, order);
      EXPECT_EQ(info.single_precision, single);
      ASSERT_EQ(back.size(), blocks.size());
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        EXPECT_EQ(back[b].ni, blocks[b].ni);
        EXPECT_EQ(back[b].nj, blocks[b].nj);
        EXPECT_EQ(back[b].nk, blocks[b].nk);
        ASSERT_EQ(back[b].xyz.size(), blocks[b].xyz.size());
        for (std::size_t q = 0; q < blocks[b].xyz.size(); ++q)
          for (int c = 0; c < 3; ++c) {
            // Binary is bit-exact: real*8 reproduces the double, real*4 the float it was rounded to.
            const double expect =
                single ? static_cast<double>(static_cast<float>(blocks[b].xyz[q][c])) : blocks[b].xyz[q][c];
            EXPECT_EQ(back[b].xyz[q][c], expect);
          }
      }
    }
  fs::remove_all(dir);
}

TEST(Plot3d, HeaderIsCheckedAgainstTheFileSizeBeforeAllocating) {
  const auto dir = temp_dir("oversized");
  const auto expect_error = [&](const std::string& content, const std::vector<std::string>& parts) {
    {
      std::ofstream out(dir / "big.xyz", std::ios::binary);
      out << content;
    }
    try {
      read_plot3d(dir / "big.xyz");
      FAIL() << "accepted a header larger than the file";
    } catch (const InputError& e) {
      const std::string w = e.what();
      for (const auto& p : parts) EXPECT_NE(w.find(p), std::string::npos) << p << " missing in: " << w;
      EXPECT_NE(w.find("big.xyz"), std::string::npos) << w;
    }
  };
  // Issue 8 item 2: a 14-byte file claiming 1000^3 nodes (bad_alloc before).
  expect_error("1\n1000 1000 1000", {"header claims", "bytes"});  // 16 bytes
  expect_error("1 1000 1000 10", {"header claims"});              // 14 bytes
  // Binary: a valid header claiming 1000^3 nodes with no coordinates behind it.
  std::string bin;
  const auto put = [&](std::int32_t v) { bin.append(reinterpret_cast<const char*>(&v), 4); };
  for (std::int32_t v : {4, 1, 4, 12, 1000, 1000, 1000, 12}) put(v);
  expect_error(bin, {"truncated", "header claims 1000000000 nodes"});
  // A block record whose length fits neither real*4 nor real*8 for 2 x 2 x 2 nodes.
  std::string odd;
  const auto put_odd = [&](std::int32_t v) { odd.append(reinterpret_cast<const char*>(&v), 4); };
  for (std::int32_t v : {4, 1, 4, 12, 2, 2, 2, 12, 24}) put_odd(v);
  odd.append(200, '\0');
  expect_error(odd, {"block 1 record is 24 bytes", "96 (real*4) or 192 (real*8)"});
  // A 14-byte binary file: cut inside the node-count record.
  expect_error(bin.substr(0, 14), {"block count 1", "14 bytes"});
  fs::remove_all(dir);
}

TEST(Plot3d, TruncatedAndMalformedFilesGiveClearErrors) {
  const auto dir = temp_dir("errors");
  write_plot3d(dir / "g.xyz", random_blocks());
  std::string text = slurp(dir / "g.xyz");
  const auto expect_error = [&](const std::string& content, std::vector<std::string> parts) {
    {
      std::ofstream out(dir / "bad.xyz");
      out << content;
    }
    try {
      read_plot3d(dir / "bad.xyz");
      FAIL() << "accepted: " << content.substr(0, 60);
    } catch (const InputError& e) {
      const std::string w = e.what();
      parts.push_back("bad.xyz");
      for (const auto& p : parts) EXPECT_NE(w.find(p), std::string::npos) << p << " missing in: " << w;
    }
  };
  // Cut in the middle of the second block's z coordinates.
  expect_error(text.substr(0, text.size() - 40), {"truncated", "block 2 of 2", "z coordinates"});
  expect_error("2\n3 4 2\n", {"ni of block 2"});  // header cut
  expect_error("x\n", {"number of blocks"});
  expect_error("1\n2 2 2\n0 0 0 0 0 0 0 abc", {"'abc'"});
  expect_error(text + "7\n", {"unexpected data"});
  EXPECT_THROW(read_plot3d(dir / "missing.xyz"), InputError);
  fs::remove_all(dir);
}

TEST(VtkStructured, WritesMultiblockWithNamedCellArrays) {
  const auto dir = temp_dir("vtk");
  BoxSpec s;
  s.ni = 3;
  s.nj = 2;
  s.nk = 2;
  const auto g = cartesian_box(s);
  Field q = g.block(0).make_field(5, 1.25);
  const auto files = write_vtm(dir / "flow.vtm", g, {{{"q", &q, 0, 5}, {"p", &q, 0, 1}}});
  ASSERT_EQ(files.size(), 1u);
  const std::string vtm = slurp(dir / "flow.vtm");
  EXPECT_NE(vtm.find("file=\"flow_0.vts\""), std::string::npos);
  const std::string vts = slurp(files[0]);
  EXPECT_NE(vts.find("Name=\"q\" NumberOfComponents=\"5\""), std::string::npos);
  EXPECT_NE(vts.find("Name=\"p\" NumberOfComponents=\"1\""), std::string::npos);
  EXPECT_NE(vts.find("WholeExtent=\"0 3 0 2 0 2\""), std::string::npos);
  // 12 cells × (5 + 1) values of 1.25.
  std::size_t count = 0;
  for (std::size_t pos = vts.find("1.25"); pos != std::string::npos; pos = vts.find("1.25", pos + 1)) ++count;
  EXPECT_EQ(count, 12u * 6u);
  q(1, 1, 0, 2) = std::nan("");
  EXPECT_THROW(write_vts(dir / "nan.vts", g.block(0), {{"q", &q, 0, 0}}), NumericalError);
  EXPECT_THROW(write_vts(dir / "bad.vts", g.block(0), {{"q", &q, 3, 4}}), InputError);
  fs::remove_all(dir);
}

}  // namespace
