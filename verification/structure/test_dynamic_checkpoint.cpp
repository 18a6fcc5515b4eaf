// The shell_dynamic checkpoint on io/checkpoint: a state round-trips bit for bit;
// a file whose records are well formed (valid checksums) but whose content does not
// fit the run is refused with a message naming what: a step outside the run (LONG_MAX
// and −2^62, which overflowed or hung the old reader), a time that is not step × dt,
// state sizes of another model, history not in whole rows, a VTK-entry or history
// count larger than the file, a VTK file name that is a path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include "io/checkpoint.hpp"
#include "structure/dynamic_checkpoint.hpp"

using namespace fsi;
using namespace fsi::structure;
namespace fs = std::filesystem;
using Kind = io::CheckpointError::Kind;

namespace {

constexpr std::uint64_t kFinger = 0xfeedull;

DynamicCheckpointLimits limits() {
  DynamicCheckpointLimits l;
  l.config_size = 24;
  l.unknowns = 6;
  l.last_step = 100;
  l.dt = 0.01;
  l.columns = 4;
  return l;
}

DynamicCheckpoint sample() {
  DynamicCheckpoint c;
  c.step = 10;
  c.time = 0.1;
  c.q = VecX::LinSpaced(24, -1.0, 1.0);
  c.v = VecX::Constant(6, 1.0 / 3.0);
  c.a = VecX::Constant(6, -0.0);
  c.columns = 4;
  c.rows = {0, 0, 0, 0, 10, 0.1, 3, 0.02};
  c.vtk = {{0.0, "strip_step_000000.vtu"}, {0.1, "strip_step_000010.vtu"}};
  return c;
}

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fsi_dyn_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The message of reading `file`, with the kind it must have.
std::string refusal(const fs::path& file, Kind kind, DynamicCheckpointLimits lim = limits()) {
  try {
    read_dynamic_checkpoint(file, kFinger, lim);
  } catch (const io::CheckpointError& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("--restart: ", 0), 0u) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

// A file with the record sequence of write_dynamic_checkpoint but free contents.
void write_raw(const fs::path& file, std::int64_t step, double time, std::int64_t history_values,
               std::int64_t vtk_entries, const std::string& vtk_name) {
  io::CheckpointWriter w("shell_dynamic", kFinger);
  const auto c = sample();
  w.put_int("step", step);
  w.put_real("time", time);
  w.put_reals("q", {c.q.data(), 24});
  w.put_reals("v", {c.v.data(), 6});
  w.put_reals("a", {c.a.data(), 6});
  w.put_int("columns", 4);
  const std::vector<double> rows(static_cast<std::size_t>(history_values), 1.0);
  w.put_reals("history", rows);
  w.put_int("vtk_entries", vtk_entries);
  w.put_real("t", 0.0);
  w.put_string("file", vtk_name);
  w.write(file);
}

}  // namespace

TEST(DynamicCheckpoint, RoundTripIsBitForBit) {
  const auto file = temp_file("a.checkpoint");
  const auto c = sample();
  write_dynamic_checkpoint(file, kFinger, c);
  const auto r = read_dynamic_checkpoint(file, kFinger, limits());
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(r.time, c.time);
  EXPECT_EQ(r.q, c.q);
  EXPECT_EQ(r.v, c.v);
  EXPECT_TRUE(std::signbit(r.a[0]));  // −0 kept
  EXPECT_EQ(r.rows, c.rows);
  EXPECT_EQ(r.vtk, c.vtk);
  // Another fingerprint: another case.
  EXPECT_THROW(read_dynamic_checkpoint(file, kFinger + 1, limits()), io::CheckpointError);
  fs::remove_all(file.parent_path());
}

TEST(DynamicCheckpoint, StepOutsideTheRunIsRefused) {
  const auto file = temp_file("step.checkpoint");
  for (const std::int64_t step : {std::numeric_limits<std::int64_t>::max(), -(std::int64_t{1} << 62),
                                  std::int64_t{-1}, std::int64_t{101}}) {
    write_raw(file, step, 0.1, 8, 1, "x.vtu");
    const std::string m = refusal(file, Kind::corrupt);
    EXPECT_NE(m.find("step " + std::to_string(step)), std::string::npos) << m;
  }
  // The last step itself is a valid (finished) run; a time that is not step × dt is not.
  write_raw(file, 100, 1.0, 8, 1, "x.vtu");
  EXPECT_NO_THROW(read_dynamic_checkpoint(file, kFinger, limits()));
  write_raw(file, 10, 0.2, 8, 1, "x.vtu");
  EXPECT_NE(refusal(file, Kind::corrupt).find("time"), std::string::npos);
  fs::remove_all(file.parent_path());
}

TEST(DynamicCheckpoint, CountsAreBoundedByTheFile) {
  const auto file = temp_file("count.checkpoint");
  // 2^30 VTK entries claimed, one present: refused before reserving anything.
  write_raw(file, 10, 0.1, 8, std::int64_t{1} << 30, "x.vtu");
  EXPECT_NE(refusal(file, Kind::truncated).find("vtk_entries"), std::string::npos);
  // Two entries claimed, one in the file: the loop stops at the end of the file.
  write_raw(file, 0, 0.0, 4, 2, "x.vtu");
  refusal(file, Kind::truncated);  // the second entry is not in the file
  // History not in whole rows, and more rows than steps.
  write_raw(file, 10, 0.1, 7, 1, "x.vtu");
  EXPECT_NE(refusal(file, Kind::corrupt).find("whole number"), std::string::npos);
  write_raw(file, 1, 0.01, 12, 1, "x.vtu");  // 3 rows for steps 0..1
  refusal(file, Kind::corrupt);
  // A file name that is a path would be written into the .pvd.
  for (const char* bad : {"../../x.vtu", "/etc/passwd", "..", "a b.vtu"}) {
    write_raw(file, 10, 0.1, 8, 1, bad);
    EXPECT_NE(refusal(file, Kind::corrupt).find("plain file name"), std::string::npos) << bad;
  }
  // State of another model size.
  auto lim = limits();
  lim.unknowns = 7;
  write_raw(file, 10, 0.1, 8, 1, "x.vtu");
  refusal(file, Kind::corrupt, lim);
  fs::remove_all(file.parent_path());
}
