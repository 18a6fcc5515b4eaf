// The `fsi` command line end to end: exit codes (0 ok, 2 input, 3 numerical),
// the message of each refused input, and that a refused run writes nothing.
// Each case here failed before its fix (issue 8): a path-like case.name wrote
// outside the output folder, sizes within range allocated until bad_alloc, an
// unwritable folder was found after the solve, an RK divergence aborted.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;  // exit status; 128 + signal when killed
  std::string output;
};

// Runs `fsi <args>` with stdout and stderr captured. The address space is
// capped (ulimit -v, 4 GiB; not under the sanitizers, see CMakeLists.txt) so
// that a regression to "allocate first" fails with bad_alloc instead of
// exhausting a shared machine.
Result fsi(const std::string& args) {
  const std::string cmd = "ulimit -v " FSI_ADDRESS_LIMIT "; " FSI_EXECUTABLE " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fsi_test_main_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  /// Every entry under the test folder except the case files themselves.
  std::vector<std::string> written() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.path().extension() != ".toml" && e.path().filename() != "file") out.push_back(e.path().string());
    return out;
  }
  fs::path dir_;
};

const std::string kPlate =
    "[case]\ntype = 'shell_static'\n{}\n[material]\nE = 1e7\nnu = 0.3\nthickness = 0.1\n"
    "[mesh]\nnx = 2\nny = 2\n[[bc]]\ngroup = 'xmin'\ntype = 'clamped'\n"
    "[[load]]\ntype = 'point'\ngroup = 'corner_11'\nvalue = [0, 0, 1]\n";

std::string plate(const std::string& extra) {
  std::string s = kPlate;
  return s.replace(s.find("{}"), 2, extra);
}

std::string bump(const std::string& extra) {
  return "[case]\ntype = 'fluid_steady'\nname = 'b'\n[flow]\nmach = 0.3\ninviscid = true\n"
         "[grid]\ngenerator = 'bump_channel'\n" +
         extra;
}

TEST_F(Cli, ThePlateCaseRuns) {
  // the reference for the refusals below: the same case with a good name runs
  const auto r = fsi("run " + write("ok.toml", plate("name = 'ok'")) + " -o " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out"));
}

TEST_F(Cli, PathLikeCaseNameIsRefusedBeforeAnythingIsWritten) {
  for (const std::string& name : {std::string("../../ESCAPED"), std::string(5000, 'n')}) {
    const auto r =
        fsi("run " + write("c.toml", plate("name = '" + name + "'")) + " -o " + (dir_ / "out/a/b").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("key 'case.name'"), std::string::npos) << r.output;
    EXPECT_TRUE(written().empty()) << written().front();  // no .incomplete, no ESCAPED files
  }
}

TEST_F(Cli, CaseTypeMessages) {
  auto r = fsi("run " + write("empty.toml", ""));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("missing required key 'case.type'"), std::string::npos) << r.output;
  r = fsi("run " + write("five.toml", "[case]\ntype = 5\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("wrong type (integer, expected string)"), std::string::npos) << r.output;
}

TEST_F(Cli, UnwritableOutputFolderIsFoundBeforeComputing) {
  // The tests may run as root, who can write anywhere a mode allows; nobody can
  // create a folder below a regular file.
  write("file", "x");
  const auto r = fsi("run " + write("c.toml", plate("name = 'p'")) + " -o " + (dir_ / "file/sub").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("output folder"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Newton"), std::string::npos) << "must fail before the solve: " << r.output;
}

// A folder another live run writes into (its .lock names process 1, which always runs)
// is refused before the solve, and the other run's files are left alone.
TEST_F(Cli, AFolderAnotherRunWritesIntoIsRefused) {
  fs::create_directories(dir_ / "busy");
  std::ofstream(dir_ / "busy" / ".lock") << "1\n";
  std::ofstream(dir_ / "busy" / "theirs.csv") << "x\n";
  const auto r = fsi("run " + write("c.toml", plate("name = 'p'")) + " -o " + (dir_ / "busy").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("another fsi run (process 1)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Newton"), std::string::npos) << "must fail before the solve: " << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "busy" / "theirs.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "busy" / ".lock"));
}

// Sizes each within range whose product does not fit in memory: refused with
// needed vs available before anything is allocated (they ended in bad_alloc).
TEST_F(Cli, CasesTooLargeForMemoryAreRefused) {
  const std::string shell =
      "[case]\ntype = 'shell_static'\nname = 'big'\n[material]\nE = 1e7\nnu = 0.3\n"
      "thickness = 0.1\n[mesh]\nnx = 100000\nny = 100000\n[[bc]]\ngroup = 'xmin'\n"
      "type = 'clamped'\n";
  for (const std::string& text : {shell, bump("ni = 1000\nnj = 1000\nnk = 1000\n")}) {
    const auto r = fsi("run " + write("c.toml", text) + " -o " + (dir_ / "out").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("of memory, more than the"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("available"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
    EXPECT_TRUE(written().empty());
  }
}

TEST_F(Cli, RkDivergenceExitsThreeLikeAdi) {
  // Explicit RK at CFL 1000 blows up within a few iterations (its stability
  // limit is O(1)); the inadmissible state is met in an OpenMP loop.
  for (const std::string scheme : {"rk", "adi"}) {
    const auto r =
        fsi("run " +
            write("c.toml", bump("ni = 16\nnj = 8\n[numerics]\nscheme = '" + scheme +
                                 "'\ncfl = 1000\ncfl_start = 1000\n[solver]\nmax_iterations = 200\n")) +
            " -o " + (dir_ / "out").string());
    if (scheme == "adi" && r.code == 0) continue;  // ADI may well converge at this CFL
    EXPECT_EQ(r.code, 3) << scheme << ": " << r.output;
    EXPECT_NE(r.output.find("diverged"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("(-1, -1, -1)"), std::string::npos) << r.output;
  }
}

TEST_F(Cli, BumpGridTooSmallForTheStencilIsAnInputError) {
  const auto r = fsi("run " + write("c.toml", bump("ni = 1\nnj = 8\n")) + " -o " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'grid.ni' = 1"), std::string::npos) << r.output;
}

TEST_F(Cli, DescribeStatesTheEnforcedRanges) {
  const auto r = fsi("describe fluid_steady");
  ASSERT_EQ(r.code, 0);
  for (const std::string key : {"grid.ni", "grid.nj", "grid.nk", "solver.max_iterations",
                                "numerics.rk_stages", "numerics.cfl_ramp"}) {
    const auto at = r.output.find("  " + key + " ");
    ASSERT_NE(at, std::string::npos) << key;
    const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
    EXPECT_EQ(line.find("any integer"), std::string::npos) << line;
  }
}

}  // namespace
