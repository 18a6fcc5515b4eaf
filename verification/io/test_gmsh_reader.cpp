// gmsh 4.1 reader and writer: a hand-written file with known content, exact
// write -> read round trips of generated meshes, and one test per input error
// (each message must name the file and the offending line).

#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/gmsh_reader.hpp"
#include "io/gmsh_writer.hpp"
#include "io/surface_mesher.hpp"
#include "support/report.hpp"

namespace {

namespace fs = std::filesystem;
using fsi::io::TriMesh;

// Two triangles on the unit square: nodes with gaps in their tags, spread over
// three entities (one with parametric coordinates); triangles listed out of tag
// order; named groups of dims 0, 1 and 2; one quadrangle that must be skipped.
const std::string kSquare = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
3
0 5 "corner"
1 6 "bottom edge"
2 7 "plate"
$EndPhysicalNames
$Entities
1 1 1 0
1 0 0 0 1 5
1 0 0 0 1 0 0 1 6 2 1 -2
1 0 0 0 1 1 0 1 7 1 1
$EndEntities
$Nodes
3 4 10 40
0 1 0 1
10
0 0 0
1 1 1 1
20
1 0 0 0.5
2 1 0 2
30
40
1 1 0
0 1 0
$EndNodes
$Elements
4 5 1 5
0 1 15 1
1 10
1 1 1 1
2 10 20
2 1 2 2
4 10 30 40
3 10 20 30
2 1 3 1
5 10 20 30 40
$EndElements
)";

class GmshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("fsi-gmsh-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    fsi::log::set_sink(log_);
  }
  void TearDown() override {
    fsi::log::set_sink(std::cerr);
    fs::remove_all(dir_);
  }
  fs::path write(const std::string& text, const std::string& name = "mesh.msh") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
  std::ostringstream log_;
};

/// 1-based number of the `occurrence`-th line of `text` equal to `line`.
int line_of(const std::string& text, const std::string& line, int occurrence = 1) {
  std::istringstream in(text);
  std::string l;
  int n = 0, seen = 0;
  while (std::getline(in, l)) {
    ++n;
    if (l == line && ++seen == occurrence) return n;
  }
  ADD_FAILURE() << "test setup: line '" << line << "' not in the text";
  return -1;
}

std::string replace_line(std::string text, const std::string& from, const std::string& to,
                         int occurrence = 1) {
  std::size_t pos = 0;
  for (int k = 0; k < occurrence; ++k) {
    pos = text.find("\n" + from + "\n", k == 0 ? 0 : pos + 1);
    if (pos == std::string::npos) {
      ADD_FAILURE() << "test setup: line '" << from << "' not in the text";
      return text;
    }
  }
  return text.replace(pos + 1, from.size(), to);
}

/// Runs read_gmsh on `text` and checks that it throws InputError whose message
/// names the file, "line <line>" and contains `what`.
void expect_error(GmshTest& t, const fs::path& file, int line, const std::string& what) {
  try {
    fsi::io::read_gmsh(file);
    ADD_FAILURE() << "no error for " << what;
  } catch (const fsi::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    if (line > 0) {
      EXPECT_NE(msg.find(fmt::format("line {}:", line)), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
  (void)t;
}

/// Largest coordinate difference after the round trip (also compared bitwise below).
double expect_same(const TriMesh& a, const TriMesh& b) {
  EXPECT_EQ(a.nodes.size(), b.nodes.size());
  if (a.nodes.size() != b.nodes.size()) return 1e300;
  double diff = 0.0;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i], b.nodes[i]) << "node " << i;  // bitwise: shortest round-trip output
    diff = std::max(diff, (a.nodes[i] - b.nodes[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(a.node_tags, b.node_tags);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.node_groups, b.node_groups);
  EXPECT_EQ(a.edge_groups, b.edge_groups);
  EXPECT_EQ(a.element_groups, b.element_groups);
  return diff;
}

TEST_F(GmshTest, ReadsHandWrittenFile) {
  const TriMesh m = fsi::io::read_gmsh(write(kSquare));
  ASSERT_EQ(m.nodes.size(), 4u);
  EXPECT_EQ(m.node_tags, (std::vector<long>{10, 20, 30, 40}));
  EXPECT_EQ(m.nodes[0], fsi::Vec3(0, 0, 0));
  EXPECT_EQ(m.nodes[1], fsi::Vec3(1, 0, 0));  // the parametric coordinate 0.5 is not a coordinate
  EXPECT_EQ(m.nodes[2], fsi::Vec3(1, 1, 0));
  EXPECT_EQ(m.nodes[3], fsi::Vec3(0, 1, 0));
  // Ordered by element tag (3 before 4), not by position in the file.
  EXPECT_EQ(m.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(m.node_groups.at("corner"), (std::vector<int>{0}));
  EXPECT_EQ(m.node_groups.at("bottom edge"), (std::vector<int>{0, 1}));
  EXPECT_EQ(m.edge_groups.at("bottom edge"), (std::vector<std::array<int, 2>>{{0, 1}}));
  EXPECT_EQ(m.element_groups.at("plate"), (std::vector<int>{0, 1}));
  EXPECT_EQ(m.node_groups.at("plate"), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.node_groups.size(), 3u);
  EXPECT_EQ(m.edge_groups.size(), 1u);
  EXPECT_EQ(m.element_groups.size(), 1u);
  // The quadrangle is skipped with one warning.
  EXPECT_NE(log_.str().find("type 3"), std::string::npos) << log_.str();
}

TEST_F(GmshTest, UnnamedGroupIsNamedByItsTag) {
  std::string text = replace_line(kSquare, "2 7 \"plate\"", "");
  text = replace_line(text, "3", "2");  // the count line of $PhysicalNames
  const TriMesh m = fsi::io::read_gmsh(write(text));
  EXPECT_EQ(m.element_groups.at("7"), (std::vector<int>{0, 1}));
}

TEST_F(GmshTest, RoundTripIsExact) {
  int checked = 0;
  double max_diff = 0.0;
  for (const auto diag : {fsi::io::Diagonal::right, fsi::io::Diagonal::left, fsi::io::Diagonal::cross}) {
    fsi::io::PlateParams p;
    p.lx = 0.3;  // not exactly representable: tests the shortest round-trip output
    p.ly = 1.7;
    p.nx = 5;
    p.ny = 3;
    p.diagonal = diag;
    TriMesh m = fsi::io::make_plate(p);
    // A group that is a subset of the triangles, and a node group that no
    // edge or element group gives.
    m.element_groups["left_half"] = {0, 1, 2, 3, 10, 11};
    std::set<int> nodes;
    for (const int e : m.element_groups["left_half"])
      nodes.insert(m.triangles[e].begin(), m.triangles[e].end());
    m.node_groups["left_half"] = std::vector<int>(nodes.begin(), nodes.end());
    m.node_groups["some"] = {3, 7, 11};
    const fs::path f = dir_ / "plate.msh";
    fsi::io::write_gmsh(m, f);
    max_diff = std::max(max_diff, expect_same(m, fsi::io::read_gmsh(f)));
    ++checked;
  }
  fsi::io::CylinderParams c;
  c.radius = 25.0;
  c.length = 25.0;
  c.theta_min_deg = 0.0;
  c.theta_max_deg = 40.0;
  c.n_axial = 4;
  c.n_circ = 6;
  c.axis = 'y';
  const TriMesh cyl = fsi::io::make_cylinder_panel(c);
  fsi::io::write_gmsh(cyl, dir_ / "cyl.msh");
  max_diff = std::max(max_diff, expect_same(cyl, fsi::io::read_gmsh(dir_ / "cyl.msh")));
  ++checked;
  // Exact: coordinates are written in shortest round-trip form.
  EXPECT_TRUE(
      fsi::testing::report_at_most("gmsh: write -> read round trip", "max coordinate change", max_diff, 0.0));
  EXPECT_EQ(checked, 4);
  EXPECT_EQ(log_.str().find("warning"), std::string::npos) << log_.str();  // nothing dropped or merged
}

TEST_F(GmshTest, WrittenNodeTagsFallBackWhenInvalid) {
  fsi::io::PlateParams p;
  TriMesh m = fsi::io::make_plate(p);
  m.node_tags.assign(m.nodes.size(), 7);  // duplicates: the writer must renumber 1..N
  fsi::io::write_gmsh(m, dir_ / "p.msh");
  const TriMesh r = fsi::io::read_gmsh(dir_ / "p.msh");
  for (std::size_t i = 0; i < r.node_tags.size(); ++i) EXPECT_EQ(r.node_tags[i], static_cast<long>(i + 1));
  EXPECT_EQ(r.triangles, m.triangles);
}

TEST_F(GmshTest, NodeOnNoTriangleIsDroppedOrRejected) {
  // Node 50 is defined but used by no triangle: dropped with a warning.
  std::string text = replace_line(kSquare, "3 4 10 40", "4 5 10 50");
  text = replace_line(text, "$EndNodes", "0 2 0 1\n50\n5 5 5\n$EndNodes");
  TriMesh m = fsi::io::read_gmsh(write(text));
  EXPECT_EQ(m.nodes.size(), 4u);
  EXPECT_NE(log_.str().find("1 of 5 nodes"), std::string::npos) << log_.str();
  // A point group on that node is an error: a shell has no degrees of freedom there.
  text = replace_line(text, "1 10", "1 50");
  expect_error(*this, write(text), line_of(text, "1 50"), "belongs to no triangle");
}

TEST_F(GmshTest, ReadsFileWrittenByGmsh) {
  // verification/io/data/square_gmsh.msh: unstructured mesh of the unit square
  // written by gmsh 4.8.4 from square_gmsh.geo (see data/README.md).
  const TriMesh m = fsi::io::read_gmsh(fsi::testing::source_path("verification/io/data/square_gmsh.msh"));
  ASSERT_GT(m.triangles.size(), 8u);
  double area = 0.0, min_area = 1.0;
  for (const auto& t : m.triangles) {
    const fsi::Vec3 a = m.nodes[t[1]] - m.nodes[t[0]], b = m.nodes[t[2]] - m.nodes[t[0]];
    const double signed_area = 0.5 * (a.x() * b.y() - a.y() * b.x());
    area += signed_area;
    min_area = std::min(min_area, signed_area);
  }
  // gmsh orients plane-surface triangles counter-clockwise about +z; the
  // square's area is 1 up to the round-off of a sum of ~50 terms.
  EXPECT_GT(min_area, 0.0);
  EXPECT_TRUE(fsi::testing::report_at_most("gmsh: file from gmsh, unit square", "|area - 1|",
                                           std::abs(area - 1.0), 1e-14));
  EXPECT_EQ(m.element_groups.at("plate").size(), m.triangles.size());
  ASSERT_EQ(m.node_groups.at("origin").size(), 1u);
  EXPECT_EQ(m.nodes[m.node_groups.at("origin")[0]], fsi::Vec3(0, 0, 0));
  // Every node at y = 0 is in "bottom", every node at x = 0 in "left", and nothing else.
  for (const auto& [name, coord] : {std::pair<std::string, int>{"bottom", 1}, {"left", 0}}) {
    std::vector<int> expected;
    for (int i = 0; i < static_cast<int>(m.nodes.size()); ++i)
      if (m.nodes[i][coord] == 0.0) expected.push_back(i);
    EXPECT_EQ(m.node_groups.at(name), expected) << name;
    double length = 0.0;
    for (const auto& e : m.edge_groups.at(name)) length += (m.nodes[e[1]] - m.nodes[e[0]]).norm();
    EXPECT_NEAR(length, 1.0, 1e-15) << name;  // straight edge of length 1, a few terms of round-off
  }
}

TEST_F(GmshTest, ReadsOurFileResavedByGmsh) {
  // data/plate_resaved_by_gmsh.msh: `fsi mesh plate --lx 2 --ly 1 --nx 3 --ny 2
  // --diagonal cross`, opened and re-saved by gmsh 4.8.4 (which adds empty node
  // blocks and writes 16 significant digits). It must read as the generated mesh.
  fsi::io::PlateParams p;
  p.lx = 2.0;
  p.ly = 1.0;
  p.nx = 3;
  p.ny = 2;
  p.diagonal = fsi::io::Diagonal::cross;
  const TriMesh ref = fsi::io::make_plate(p);
  const TriMesh m =
      fsi::io::read_gmsh(fsi::testing::source_path("verification/io/data/plate_resaved_by_gmsh.msh"));
  ASSERT_EQ(m.nodes.size(), ref.nodes.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) diff = std::max(diff, (m.nodes[i] - ref.nodes[i]).norm());
  // 16 significant digits of coordinates <= 2: at most ~1e-15.
  EXPECT_TRUE(
      fsi::testing::report_at_most("gmsh: our file re-saved by gmsh", "max node distance", diff, 2e-15));
  EXPECT_EQ(m.node_tags, ref.node_tags);
  EXPECT_EQ(m.triangles, ref.triangles);
  EXPECT_EQ(m.node_groups, ref.node_groups);
  EXPECT_EQ(m.edge_groups, ref.edge_groups);
  EXPECT_EQ(m.element_groups, ref.element_groups);
}

TEST_F(GmshTest, MissingFile) {
  const fs::path f = dir_ / "does_not_exist.msh";
  expect_error(*this, f, 0, "not found");
}

TEST_F(GmshTest, RejectsOtherVersionAndBinary) {
  const int l = line_of(kSquare, "4.1 0 8");
  expect_error(*this, write(replace_line(kSquare, "4.1 0 8", "2.2 0 8")), l, "version 2.2");
  expect_error(*this, write(replace_line(kSquare, "4.1 0 8", "4.1 1 8")), l, "binary");
}

TEST_F(GmshTest, TruncatedNodes) {
  const std::string cut = kSquare.substr(0, kSquare.find("1 0 0 0.5\n"));
  expect_error(*this, write(cut), line_of(kSquare, "20"), "unexpected end of file in $Nodes");
}

TEST_F(GmshTest, MissingEndOfSection) {
  const std::string text = replace_line(kSquare, "$EndElements", "");
  // Reported at the last line that holds data.
  expect_error(*this, write(text), line_of(kSquare, "5 10 20 30 40"), "has no $EndElements");
}

TEST_F(GmshTest, SectionCountsTooLarge) {
  // The last node block claims 3 nodes instead of 2.
  const std::string text = replace_line(kSquare, "2 1 0 2", "2 1 0 3");
  // It then reads "1" (first coordinate line) as a tag and runs into $EndNodes.
  expect_error(*this, write(text), line_of(kSquare, "$EndNodes"), "$Nodes section ends early");
}

TEST_F(GmshTest, MalformedNumber) {
  const std::string text = replace_line(kSquare, "1 0 0 0.5", "1 zero 0 0.5");
  expect_error(*this, write(text), line_of(kSquare, "1 0 0 0.5"), "expected a number");
}

TEST_F(GmshTest, UndefinedNode) {
  const std::string text = replace_line(kSquare, "3 10 20 30", "3 10 20 99");
  expect_error(*this, write(text), line_of(kSquare, "3 10 20 30"), "node 99");
}

TEST_F(GmshTest, DuplicateNodeTag) {
  const std::string text = replace_line(kSquare, "40", "20");
  expect_error(*this, write(text), line_of(kSquare, "40"), "duplicate node tag 20");
}

TEST_F(GmshTest, NoTriangles) {
  std::string text = replace_line(kSquare, "2 1 2 2", "2 1 2 0");
  text = replace_line(text, "4 10 30 40", "");
  text = replace_line(text, "3 10 20 30", "");
  text = replace_line(text, "4 5 1 5", "4 3 1 5");
  expect_error(*this, write(text), line_of(kSquare, "$Elements"), "no 3-node triangles");
}

}  // namespace

namespace {

// A coordinate that parses as a number but is not finite ("nan", "inf") is
// refused, naming the node tag (issue 8 item 7).
TEST_F(GmshTest, NonFiniteCoordinate) {
  for (const std::string bad : {"nan", "inf"}) {
    const std::string text = replace_line(kSquare, "1 0 0 0.5", bad + " 0 0 0.5");
    expect_error(*this, write(text), line_of(kSquare, "1 0 0 0.5"), "node 20: coordinate x = " + bad);
  }
}

// Only lines and points (which are read, for groups): the message says what the
// file holds and which type a shell mesh needs (it said "holds no element of a
// type that is read").
TEST_F(GmshTest, OnlyLinesAndPoints) {
  std::string text = replace_line(kSquare, "2 1 2 2", "2 1 2 0");
  text = replace_line(text, "4 10 30 40", "");
  text = replace_line(text, "3 10 20 30", "");
  text = replace_line(text, "2 1 3 1", "");
  text = replace_line(text, "5 10 20 30 40", "");
  text = replace_line(text, "4 5 1 5", "3 2 1 5");
  expect_error(*this, write(text), line_of(kSquare, "$Elements"), "1 line (type 1) and 1 point (type 15)");
  expect_error(*this, write(text), line_of(kSquare, "$Elements"),
               "a shell mesh needs 3-node triangles (type 2)");
}

// Triangles keep their gmsh element tags, so that later messages (a degenerate
// element, a non-finite force) can name the element as the file does.
TEST_F(GmshTest, TriangleTagsAreKept) {
  const TriMesh m = fsi::io::read_gmsh(write(kSquare));
  EXPECT_EQ(m.triangle_tags, (std::vector<long>{3, 4}));
  EXPECT_EQ(fsi::io::triangle_tag(m, 1), 4);
  TriMesh generated = m;
  generated.triangle_tags.clear();
  EXPECT_EQ(fsi::io::triangle_tag(generated, 1), 2);  // no file: 1-based position
}

}  // namespace
