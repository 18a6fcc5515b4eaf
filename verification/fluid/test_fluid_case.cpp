// The fluid_steady case and its input checks: every bad input (file, key, value, grid, divergence) is
// reported with its location (file/key, block/cell), and a diverging run stops
// with the failing cell and hands back the last good state.
#include <gtest/gtest.h>

#include <malloc.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "fluid/adi.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/fluid_case.hpp"
#include "fluid/fluid_case_input.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"
#include "fluid/steady_solver.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

fsi::CaseSchema schema() {
  fsi::CaseSchema s;
  s.add(fsi::string_key("case.type", "", std::nullopt, {"fluid_steady"})).required();
  s.add(fsi::string_key("case.name", "", "case"));
  s.add(fsi::string_key("case.description", "", ""));
  declare_fluid_steady_case(s);
  return s;
}

fsi::CaseFile parse(const std::string& text) {
  static const fsi::CaseSchema s = schema();  // the case file keeps a reference to its schema
  return fsi::CaseFile::parse(text, "test.toml", s);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const fsi::InputError& e) {
    return std::string("input: ") + e.what();
  } catch (const fsi::NumericalError& e) {
    return std::string("numerical: ") + e.what();
  }
  return "no error";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const char* kBump = R"(
[case]
type = "fluid_steady"
name = "bump"
[flow]
mach = 0.1
inviscid = true
[grid]
generator = "bump_channel"
ni = 24
nj = 8
[solver]
max_iterations = 300
residual_drop = 1e-6
)";

}  // namespace

TEST(FluidCase, NonPositiveMachIsRejected) {
  std::string text = kBump;
  text.replace(text.find("mach = 0.1"), 10, "mach = 0.0");
  const std::string m = message_of([&] { read_fluid_steady_case(parse(text)); });
  EXPECT_TRUE(contains(m, "input:") && contains(m, "flow.mach")) << m;
  text.replace(text.find("mach = 0.0"), 10, "mach = -1.0");
  const std::string m2 = message_of([&] { read_fluid_steady_case(parse(text)); });
  EXPECT_TRUE(contains(m2, "input:") && contains(m2, "flow.mach")) << m2;
}

TEST(FluidCase, UnknownBoundaryTypeIsRejected) {
  const std::string text = R"(
[case]
type = "fluid_steady"
[flow]
mach = 0.3
[grid]
generator = "box"
ni = 4
nj = 4
nk = 4
box_patches = ["farfield", "farfield", "wal", "farfield", "farfield", "farfield"]
)";
  const std::string m = message_of([&] { read_fluid_steady_case(parse(text)); });
  EXPECT_TRUE(contains(m, "input:") && contains(m, "grid.box_patches") && contains(m, "'wal'") &&
              contains(m, "symmetry"))
      << m;
  EXPECT_TRUE(contains(message_of([] { (void)bc_kind_from_patch_type("slip"); }), "allowed are")) << "kind";
}

TEST(FluidCase, NonPositiveVolumeNamesBlockAndCell) {
  BoxSpec b;
  b.ni = b.nj = b.nk = 3;
  b.name = "inverted";
  std::vector<Vec3> nodes = box_nodes(b);
  // Push node (2, 1, 1) far past its i-neighbours: the cells (1, 0..1, 0..1) turn inside out.
  const auto id = [&](int i, int j, int k) { return static_cast<std::size_t>(i + 4 * (j + 4 * k)); };
  nodes[id(2, 1, 1)].x() -= 3.0;
  MultiblockGrid g;
  g.add_block(StructuredBlock("inverted", 3, 3, 3, nodes));
  for (Face f : kAllFaces) g.add_boundary(0, f, "farfield");
  const std::string m = message_of([&] { g.finalize(); });
  EXPECT_TRUE(contains(m, "input:") && contains(m, "inverted") && contains(m, "(1, ")) << m;
}

TEST(FluidCase, NonMatchingInterfaceIsRejected) {
  BoxSpec a, c;
  a.ni = a.nj = a.nk = 4;
  c = a;
  c.origin = Vec3(1.0, 0.0, 0.0);
  c.nj = 5;  // 5 cells against 4 on the shared face
  MultiblockGrid g;
  g.add_block(StructuredBlock("left", a.ni, a.nj, a.nk, box_nodes(a)));
  g.add_block(StructuredBlock("right", c.ni, c.nj, c.nk, box_nodes(c)));
  const std::string m =
      message_of([&] { g.connect(0, Face::i_max, std::nullopt, 1, Face::i_min, std::nullopt); });
  EXPECT_TRUE(contains(m, "input:") && contains(m, "left") && contains(m, "right")) << m;
}

TEST(FluidCase, DivergingRunStopsWithLocationAndKeepsLastGoodState) {
  const FluidSteadySetup s = read_fluid_steady_case(parse(kBump));
  const FreeStream fs = make_free_stream(s.conditions);
  BoundaryConditions bcs(s.grid, fs);
  Residual res(s.grid, fs.gas, s.spatial);
  FlowField q(s.grid, fs.primitive);
  SteadyOptions o = s.steady;
  o.scheme = PseudoTimeScheme::rk;
  o.rk_stages = 1;
  o.cfl = o.cfl_start = 500.0;  // explicit Euler far beyond its stability limit: must blow up
  o.cfl_ramp = 0;
  bool called = false;
  bool good_admissible = false;
  o.on_failure = [&](const FlowField& good, const CellLocation& loc, int) {
    called = true;
    good_admissible = !good.find_inadmissible(s.grid).has_value() && loc.i >= 0;
  };
  const std::string m = message_of([&] { solve_steady(bcs, res, q, o); });
  EXPECT_TRUE(contains(m, "numerical:") && contains(m, "block 'bump'") && contains(m, "cell (")) << m;
  EXPECT_TRUE(called);
  EXPECT_TRUE(good_admissible);
  EXPECT_FALSE(q.find_inadmissible(s.grid).has_value()) << "q must hold the last good state";
}

TEST(FluidCase, RunWritesFlowFieldAndResidualHistory) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fsi_test_fluid_case";
  fs::remove_all(dir);
  {
    fsi::io::OutputDir out(dir);
    run_fluid_steady_case(parse(kBump), out);
  }
  EXPECT_TRUE(fs::exists(dir / "bump.vtm"));
  EXPECT_TRUE(fs::exists(dir / "bump_0.vts"));
  EXPECT_TRUE(fs::exists(dir / "bump_residual.csv"));
  fs::remove_all(dir);
}

// The memory estimate that guards against too-large grids, against the heap the
// pieces of a viscous ADI run actually take (glibc's in-use bytes, mmapped
// blocks included). Within 25%: the estimate leaves out what is O(surface)
// (boundary patches, ADI line buffers) and the node layer one past the cells.
TEST(FluidCase, MemoryEstimateMatchesTheHeapARunUses) {
  FlowConditions fc;
  fc.mach = 0.3;
  fc.reynolds = 100.0;
  const FreeStream fs = make_free_stream(fc);
  const auto heap = [] {
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd);
  };
  const double before = heap();
  double used = 0.0, cells = 0.0;
  {
    BumpChannelSpec b;
    b.ni = 48;
    b.nj = 32;
    b.nk = 8;
    const MultiblockGrid g = bump_channel(b);
    const BoundaryConditions bcs(g, fs);
    Residual res(g, fs.gas, SpatialOptions{});
    FlowField q(g, fs.primitive), r(g, fs.primitive), last_good(g, fs.primitive), q0(g, fs.primitive);
    bcs.apply(g, q);
    res.evaluate(q, r);
    std::vector<Field> dt;
    local_time_steps(res, q, 1.0, dt);
    AdiSolver adi(res, bcs);
    adi.step(q, r, dt);
    const auto out = output_fields(g, q, fs);
    used = heap() - before;
    cells = static_cast<double>((b.ni + 4) * (b.nj + 4) * (b.nk + 4));
  }
  // AddressSanitizer replaces malloc and glibc's counters stay at zero: nothing to compare
  if (used <= 0.0) GTEST_SKIP() << "the allocator does not report its in-use bytes (sanitizer build?)";
  const double estimate = static_cast<double>(fluid_case_bytes_per_cell(true, false)) * cells;
  std::printf("heap used %.0f bytes per cell, estimate %.0f\n", used / cells, estimate / cells);
  EXPECT_GT(estimate, 0.8 * used);
  EXPECT_LT(estimate, 1.25 * used);
}
