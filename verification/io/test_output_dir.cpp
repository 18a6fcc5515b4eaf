// OutputDir: all-or-nothing output. Files are written to <dir>/.incomplete and
// moved into <dir> only by commit(); a run that does not commit leaves earlier
// results untouched; leftovers of an earlier failed run are cleared; a folder
// that cannot be created is an fsi::Error naming it.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/output_dir.hpp"

namespace fs = std::filesystem;
using fsi::io::OutputDir;

namespace {

fs::path fresh(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("fsi_test_output_dir_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(OutputDir, CommitMovesStagedFilesAndReplacesEarlierResults) {
  const fs::path d = fresh("commit");
  std::ofstream(d / "a.csv") << "old";
  {
    OutputDir out(d);
    const fs::path a = out.file("a.csv"), v = out.file("vtk/step_1.vtu");
    EXPECT_EQ(a, d / ".incomplete" / "a.csv");
    std::ofstream(a) << "new";
    std::ofstream(v) << "field";
    // Before the commit the earlier result is still there, unchanged.
    EXPECT_EQ(read(d / "a.csv"), "old");
    EXPECT_FALSE(fs::exists(d / "vtk" / "step_1.vtu"));
    EXPECT_EQ(out.files().size(), 2u);
    out.file("a.csv");  // asking again does not list it twice
    EXPECT_EQ(out.files().size(), 2u);
    out.commit();
  }
  EXPECT_EQ(read(d / "a.csv"), "new");
  EXPECT_EQ(read(d / "vtk" / "step_1.vtu"), "field");
  EXPECT_FALSE(fs::exists(d / ".incomplete"));
  fs::remove_all(d);
}

TEST(OutputDir, WithoutCommitEarlierResultsAreUntouched) {
  const fs::path d = fresh("nocommit");
  std::ofstream(d / "a.csv") << "old";
  {
    OutputDir out(d);
    std::ofstream(out.file("a.csv")) << "partial";
  }  // the run failed: no commit
  EXPECT_EQ(read(d / "a.csv"), "old");
  EXPECT_EQ(read(d / ".incomplete" / "a.csv"), "partial");  // kept for inspection
  {
    // The next run starts from a clean staging area.
    OutputDir out(d);
    std::ofstream(out.file("b.csv")) << "b";
    EXPECT_FALSE(fs::exists(d / ".incomplete" / "a.csv"));
    out.commit();
  }
  EXPECT_EQ(read(d / "a.csv"), "old");
  EXPECT_EQ(read(d / "b.csv"), "b");
  fs::remove_all(d);
}

TEST(OutputDir, AFolderThatCannotBeCreatedIsAnError) {
  const fs::path d = fresh("blocked");
  std::ofstream(d / "plain_file") << "x";  // a file where a folder is needed
  OutputDir out(d / "plain_file");
  try {
    out.file("a.csv");
    ADD_FAILURE() << "no error";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("plain_file"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// check_writable, before a solve: a writable place (a folder several levels deep that
// does not exist yet) passes and creates nothing; a file where a folder is needed, and a
// folder without write permission, are InputErrors naming the folder.
TEST(OutputDir, CheckWritableCreatesNothingAndNamesTheBadFolder) {
  const fs::path d = fresh("writable");
  OutputDir deep(d / "a" / "b" / "c");
  EXPECT_NO_THROW(deep.check_writable());
  EXPECT_FALSE(fs::exists(d / "a"));
  EXPECT_TRUE(fs::is_empty(d));  // the probe file is gone
  std::ofstream(d / "plain_file") << "x";
  OutputDir blocked(d / "plain_file" / "out");
  try {
    blocked.check_writable();
    ADD_FAILURE() << "no error for a file in the way";
  } catch (const fsi::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plain_file"), std::string::npos) << e.what();
  }
  const fs::path ro = d / "read_only";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  // root ignores permission bits: only assert where the probe really cannot be written
  if (!static_cast<bool>(std::ofstream(ro / "try"))) {
    OutputDir no_write(ro / "out");
    EXPECT_THROW(no_write.check_writable(), fsi::InputError);
  }
  fs::permissions(ro, fs::perms::owner_all);
  fs::remove_all(d);
}

// One writer per folder: the lock holds this process's id and goes with the OutputDir; a
// live holder (pid 1 always runs) is refused with its id named; a lock left by a process
// that has exited is taken over; a folder the lock created for a run that wrote nothing
// is removed again.
TEST(OutputDir, LockRefusesALiveWriterAndTakesOverAStaleLock) {
  const fs::path d = fresh("lock");
  const fs::path out = d / "run";
  {
    OutputDir dir(out);
    dir.lock();
    ASSERT_TRUE(fs::exists(out / ".lock"));
    EXPECT_EQ(read(out / ".lock"), std::to_string(::getpid()) + "\n");
    std::ofstream(dir.file("a.csv")) << "1\n";
    dir.commit();
  }
  EXPECT_FALSE(fs::exists(out / ".lock"));
  EXPECT_TRUE(fs::exists(out / "a.csv"));
  std::ofstream(out / ".lock") << "1\n";
  try {
    OutputDir dir(out);
    dir.lock();
    ADD_FAILURE() << "a lock held by a live process was taken";
  } catch (const fsi::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("process 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // reaped: the id no longer names a process
  std::ofstream(out / ".lock") << child << "\n";
  {
    OutputDir dir(out);
    EXPECT_NO_THROW(dir.lock());
    EXPECT_EQ(read(out / ".lock"), std::to_string(::getpid()) + "\n");
  }
  EXPECT_TRUE(fs::exists(out / "a.csv"));  // earlier results untouched
  {
    OutputDir dir(d / "empty_run");
    dir.lock();
    EXPECT_TRUE(fs::exists(d / "empty_run"));
  }
  EXPECT_FALSE(fs::exists(d / "empty_run"));
  fs::remove_all(d);
}
