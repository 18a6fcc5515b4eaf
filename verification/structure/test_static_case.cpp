// shell_static case: every bad input gives its own message and nothing is
// written to the output folder; a good small case runs and writes its files.
#include "structure/static_case.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/output_dir.hpp"

namespace {
using namespace fsi;
namespace fs = std::filesystem;

CaseSchema schema() {
  CaseSchema s;
  s.add(string_key("case.type", "kind", std::nullopt, {"shell_static"})).required();
  s.add(string_key("case.name", "name", "case"));
  s.add(string_key("case.description", "text", ""));
  structure::declare_static_case(s);
  return s;
}

const std::string kGood = R"(
[case]
type = "shell_static"
name = "strip"
[mesh]
lx = 4.0
ly = 1.0
nx = 4
ny = 1
[material]
E = 1e6
nu = 0.0
thickness = 0.1
[[bc]]
group = "xmin"
[[load]]
type = "line"
group = "xmax"
value = [0.0, 0.0, 0.5]
[solver]
type = "newton"
steps = 2
[[output.point]]
name = "tip"
group = "xmax"
)";

/// Runs `text` into a fresh folder; returns the InputError message ("" if none) and
/// whether anything was written into the folder.
std::pair<std::string, bool> run(const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "fsi_test_static_case";
  fs::remove_all(dir);
  std::string msg;
  try {
    static const CaseSchema s = schema();  // the CaseFile keeps a pointer to its schema
    const CaseFile c = CaseFile::parse(text, "t.toml", s, fs::temp_directory_path());
    io::OutputDir out(dir);
    structure::run_static_case(c, out);
    out.commit();
  } catch (const InputError& e) {
    msg = e.what();
  }
  bool written = fs::exists(dir) && !fs::is_empty(dir);
  if (written) {  // the staging folder alone (left empty on failure) does not count
    written = false;
    for (const auto& f : fs::recursive_directory_iterator(dir))
      if (f.is_regular_file()) written = true;
  }
  fs::remove_all(dir);
  return {msg, written};
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return s.replace(p, a.size(), b);
}

TEST(StaticCase, GoodCaseRunsAndWritesFiles) {
  const auto [msg, written] = run(kGood);
  EXPECT_EQ(msg, "");
  EXPECT_TRUE(written);
}

TEST(StaticCase, MissingMeshFile) {
  const auto [msg, written] = run(replace(kGood, "lx = 4.0", "type = \"gmsh\"\nfile = \"no_such_mesh.msh\""));
  EXPECT_NE(msg.find("mesh.file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

TEST(StaticCase, UnknownGroup) {
  const auto [msg, written] = run(replace(kGood, "group = \"xmin\"", "group = \"root\""));
  EXPECT_NE(msg.find("'root'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("xmin"), std::string::npos) << msg;  // lists the groups that exist
  EXPECT_NE(msg.find("bc[1]"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

TEST(StaticCase, NonPositiveThickness) {
  const auto [msg, written] = run(replace(kGood, "thickness = 0.1", "thickness = 0.0"));
  EXPECT_NE(msg.find("material.thickness"), std::string::npos) << msg;
  EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

TEST(StaticCase, PoissonRatioOutOfRange) {
  const auto [msg, written] = run(replace(kGood, "nu = 0.0", "nu = 0.5"));
  EXPECT_NE(msg.find("material.nu"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(-1, 0.5)"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

TEST(StaticCase, UnconstrainedModel) {
  // pinning one corner leaves rotations about it free
  const auto [msg, written] =
      run(replace(kGood, "group = \"xmin\"", "group = \"corner_00\"\ntype = \"pinned\""));
  EXPECT_NE(msg.find("not constrained enough"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

TEST(StaticCase, NoLoad) {
  std::string t =
      replace(kGood, "[[load]]\ntype = \"line\"\ngroup = \"xmax\"\nvalue = [0.0, 0.0, 0.5]\n", "");
  const auto [msg, written] = run(t);
  EXPECT_NE(msg.find("nothing loads the model"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

TEST(StaticCase, ValueWithoutPrescribedType) {
  const auto [msg, written] = run(replace(kGood, "group = \"xmin\"", "group = \"xmin\"\nuz = 0.1"));
  EXPECT_NE(msg.find("bc[1].uz"), std::string::npos) << msg;
  EXPECT_NE(msg.find("prescribed"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

}  // namespace

namespace {

// A degenerate triangle in a gmsh mesh is named by its gmsh element and node
// tags, not by its position in the file (issue 8 item 7).
TEST(StaticCase, DegenerateGmshTriangleIsNamedByItsTags) {
  const fs::path mesh = fs::temp_directory_path() / "fsi_test_static_case_degenerate.msh";
  std::ofstream(mesh)
      << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n1 1 \"xmin\"\n$EndPhysicalNames\n"
         "$Entities\n0 1 1 0\n1 0 0 0 0 1 0 1 1 0\n1 0 0 0 1 1 0 0 0\n$EndEntities\n"
         "$Nodes\n2 4 11 14\n1 1 0 2\n11\n12\n0 0 0\n0 1 0\n2 1 0 2\n13\n14\n1 0 0\n2 0 0\n$EndNodes\n"
         "$Elements\n2 3 100 102\n1 1 1 1\n100 11 12\n2 1 2 2\n101 11 13 14\n102 11 13 12\n"
         "$EndElements\n";
  std::string text =
      replace(kGood, "lx = 4.0", "type = \"gmsh\"\nfile = \"" + mesh.filename().string() + "\"");
  text = replace(text, "[[load]]\ntype = \"line\"\ngroup = \"xmax\"\nvalue = [0.0, 0.0, 0.5]\n", "");
  text = replace(text, "[[output.point]]\nname = \"tip\"\ngroup = \"xmax\"\n", "");
  const auto [msg, written] = run(text);
  fs::remove(mesh);
  EXPECT_NE(msg.find("element 101 (nodes 11, 13, 14) is degenerate"), std::string::npos) << msg;
  EXPECT_FALSE(written);
}

}  // namespace
