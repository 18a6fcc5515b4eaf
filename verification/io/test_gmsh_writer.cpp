// write_gmsh: read_gmsh(write_gmsh(m)) reproduces nodes bit for bit (coordinates
// that need all 17 digits), triangles and every group; node tags are kept when
// valid and renumbered 1..N otherwise; a group name gmsh cannot hold, a mesh
// without triangles and an unwritable file are errors naming the problem.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "io/gmsh_reader.hpp"
#include "io/gmsh_writer.hpp"

namespace fs = std::filesystem;
using fsi::Vec3;
using fsi::io::TriMesh;

namespace {

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("fsi_test_gmsh_writer_" + std::to_string(::getpid()) + "_" + name);
}

// Two triangles of a unit square with awkward coordinates, tags and all three group kinds.
TriMesh square() {
  TriMesh m;
  m.nodes = {Vec3(0.1, 1.0 / 3.0, -2.0e-17), Vec3(std::sqrt(2.0), 0.2, 1e300), Vec3(1.4, 1.3, -0.0),
             Vec3(-7.25, 4.0 / 7.0, std::acos(-1.0))};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.node_tags = {11, 12, 13, 14};
  m.node_groups = {{"corner", {3}}, {"bottom", {0, 1}}};
  m.edge_groups = {{"bottom", {{0, 1}}}, {"left", {{3, 0}}}};
  m.element_groups = {{"surface", {0, 1}}, {"half", {1}}};
  m.source = "test square";
  return m;
}

}  // namespace

TEST(GmshWriter, RoundTripIsExact) {
  const TriMesh m = square();
  const fs::path f = temp_file("square.msh");
  fsi::io::write_gmsh(m, f);
  const TriMesh r = fsi::io::read_gmsh(f);
  ASSERT_EQ(r.nodes.size(), m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.nodes[i][c], m.nodes[i][c]) << "node " << i << " component " << c;
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_EQ(r.node_tags, m.node_tags);
  for (const auto& [name, nodes] : m.node_groups) EXPECT_EQ(r.node_groups.at(name), nodes) << name;
  for (const auto& [name, edges] : m.edge_groups) EXPECT_EQ(r.edge_groups.at(name), edges) << name;
  for (const auto& [name, elems] : m.element_groups) EXPECT_EQ(r.element_groups.at(name), elems) << name;
  fs::remove(f);
}

TEST(GmshWriter, InvalidNodeTagsAreRenumbered) {
  TriMesh m = square();
  m.node_tags = {5, 5, 6, 7};  // not unique
  const fs::path f = temp_file("retag.msh");
  fsi::io::write_gmsh(m, f);
  EXPECT_EQ(fsi::io::read_gmsh(f).node_tags, (std::vector<long>{1, 2, 3, 4}));
  fs::remove(f);
}

TEST(GmshWriter, ErrorsNameTheProblem) {
  const fs::path f = temp_file("bad.msh");
  TriMesh quoted = square();
  quoted.node_groups["a\"b"] = {0};
  EXPECT_THROW(fsi::io::write_gmsh(quoted, f), fsi::InputError);
  TriMesh unnamed = square();
  unnamed.element_groups[""] = {0};
  EXPECT_THROW(fsi::io::write_gmsh(unnamed, f), fsi::InputError);
  TriMesh empty = square();
  empty.triangles.clear();
  empty.element_groups.clear();
  EXPECT_THROW(fsi::io::write_gmsh(empty, f), fsi::InputError);
  try {
    fsi::io::write_gmsh(square(), temp_file("no_such_folder") / "x.msh");
    ADD_FAILURE() << "no error";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.msh"), std::string::npos) << e.what();
  }
  fs::remove(f);
}
