// The fluid_steady case and its input checks: every bad input (file, key, value, grid, divergence) is
// reported with its location (file/key, block/cell), and a diverging run stops
// with the failing cell and hands back the last good state.
#include <gtest/gtest.h>

#include <malloc.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "fluid/adi.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/dual_time.hpp"
#include "fluid/fluid_case.hpp"
#include "fluid/fluid_case_input.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"
#include "fluid/plot3d.hpp"
#include "fluid/steady_solver.hpp"
#include "fluid/wing_grid.hpp"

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

TEST(FluidCase, AdiFormIsReadAndAnUnknownOneIsRejected) {
  EXPECT_EQ(read_fluid_steady_case(parse(kBump)).steady.adi_form, AdiForm::block);  // the default
  std::string text = kBump;
  text += "[numerics]\nadi = \"diagonal\"\n";
  EXPECT_EQ(read_fluid_steady_case(parse(text)).steady.adi_form, AdiForm::diagonal);
  text.replace(text.find("\"diagonal\""), 10, "\"scalar\"");
  const std::string m = message_of([&] { read_fluid_steady_case(parse(text)); });
  EXPECT_TRUE(contains(m, "numerics.adi") && contains(m, "scalar") && contains(m, "diagonal")) << m;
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

// The same for an unsteady run with the newton_krylov inner solver, whose storage comes
// on first use and in part only during GMRES (newton_krylov_bytes_per_cell): the peak of
// the process's resident memory (VmHWM, reset through /proc/self/clear_refs) over the
// construction and one physical step of 2 Newton steps × 20 GMRES products, against the
// estimate with its per-real-cell parts counted per real cell (the case check counts them
// per cell, an upper bound by the ghost fraction: 1.5 on this small box), for double and
// single-precision factors. Within 25% as above (plus page and thread-stack granularity,
// small at 39k cells).
TEST(FluidCase, NewtonKrylovMemoryEstimateMatchesThePeakOfAStep) {
  const auto status_kb = [](const std::string& key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1));
    return -1.0;
  };
  for (const bool single : {false, true}) {
    malloc_trim(0);  // what earlier tests freed goes back to the system: new storage faults in
    {
      std::ofstream reset("/proc/self/clear_refs");
      reset << "5";
      reset.flush();
      if (!reset) GTEST_SKIP() << "/proc/self/clear_refs not writable: the peak cannot be reset";
    }
    const double rss0 = status_kb("VmRSS");
    if (rss0 < 0 || status_kb("VmHWM") < 0) GTEST_SKIP() << "no VmRSS/VmHWM in /proc/self/status";
    double cells = 0.0, real_cells = 0.0;
    {
      FlowConditions fc;
      fc.mach = 0.1;
      fc.reynolds = 1.0e4;
      const FreeStream fs = make_free_stream(fc);
      BoxSpec b;
      b.ni = b.nj = 40;
      b.nk = 16;
      b.distortion = 0.05;
      MultiblockGrid g = cartesian_box(b);
      BoundaryConditions bcs(g, fs);
      SpatialOptions so;
      so.set_preconditioning(true);
      Residual res(g, fs.gas, so);
      DualTimeOptions o;
      o.dt = 0.01;
      o.inner_solver = InnerSolver::newton_krylov;
      o.max_inner = 2;
      o.relative_tolerance = 1e-300;  // never met: the whole 2 × 20 products
      o.absolute_tolerance = o.rounding_floor = 0.0;
      o.cfl = o.cfl_start = 5.0;
      o.krylov.restart = o.krylov.max_iterations = 20;
      o.krylov.tolerance = 1e-300;
      o.krylov.right_preconditioned = true;
      o.krylov.single_precision_factors = single;
      FlowField q(g, fs.primitive);
      DualTimeSolver solver(g, res, bcs, q, o);
      const fsi::log::Level was = fsi::log::level();
      fsi::log::set_level(fsi::log::Level::error);  // "not converged" is the point here
      (void)solver.advance(nullptr);
      fsi::log::set_level(was);
      cells = static_cast<double>((b.ni + 4) * (b.nj + 4) * (b.nk + 4));
      real_cells = static_cast<double>(b.ni * b.nj * b.nk);
    }
    const double peak = (status_kb("VmHWM") - rss0) * 1024.0 / cells;
    const NewtonKrylovBytes nk = newton_krylov_bytes_per_cell(20, single);
    const double estimate = static_cast<double>(fluid_case_bytes_per_cell(true, true) + nk.fields) +
                            static_cast<double>(nk.factors + nk.transient) * real_cells / cells;
    std::printf("%s factors: peak %.0f bytes per cell, estimate %.0f\n", single ? "float" : "double", peak,
                estimate);
    EXPECT_GT(estimate, 0.8 * peak) << (single ? "float" : "double");
    EXPECT_LT(estimate, 1.25 * peak) << (single ? "float" : "double");
  }
}

// ---- [grid] generator = "wing", partial-face patches and periodic maps from the case file ----
namespace {
namespace fs = std::filesystem;

fs::path case_dir(const std::string& name) {
  const auto d =
      fs::temp_directory_path() / ("fsi_test_fluid_case_" + std::to_string(::getpid()) + "_" + name);
  fs::create_directories(d);
  return d;
}

const char* kHead = R"(
[case]
type = "fluid_steady"
name = "grid"
[flow]
mach = 0.1
inviscid = true
)";

// Loads `text` as dir/case.toml.
FluidSteadySetup load(const fs::path& dir, const std::string& text) {
  static const fsi::CaseSchema s = schema();
  {
    std::ofstream out(dir / "case.toml");
    out << text;
  }
  return read_fluid_steady_case(fsi::CaseFile::load(dir / "case.toml", s));
}
std::string load_error(const fs::path& dir, const std::string& text) {
  return message_of([&] { (void)load(dir, text); });
}

// A 4 x 3 x 2 box as Plot3D; its j_min face is split in i by the entries below.
std::string box_case(const fs::path& dir, const std::string& jmin_entries) {
  BoxSpec b;
  b.ni = 4;
  b.nj = 3;
  b.nk = 2;
  write_plot3d(dir / "box.xyz", plot3d_blocks(cartesian_box(b)));
  std::string t = std::string(kHead) + "[grid]\ngenerator = \"plot3d\"\nfile = \"box.xyz\"\n";
  for (const char* f : {"i_min", "i_max", "j_max", "k_min", "k_max"})
    t += fmt::format("[[grid.patch]]\nblock = 0\nface = \"{}\"\ntype = \"farfield\"\n", f);
  return t + jmin_entries;
}
std::string jmin(const std::string& range, const std::string& type, const std::string& name) {
  return fmt::format(
      "[[grid.patch]]\nblock = 0\nface = \"j_min\"\nrange = {}\ntype = \"{}\"\nname = \"{}\"\n", range, type,
      name);
}
}  // namespace

TEST(FluidCase, WingGeneratorAndUnknownLevel) {
  const std::string base = std::string(kHead) + "[grid]\ngenerator = \"wing\"\n";
  const FluidSteadySetup s = read_fluid_steady_case(parse(base));
  EXPECT_EQ(s.grid.cell_count(), 49280u);  // coarse, the default level
  int wing = 0;
  for (const auto& p : s.grid.patches()) wing += p.name == "wing_upper" || p.name == "wing_lower";
  EXPECT_EQ(wing, 2);
  const std::string m = message_of([&] { read_fluid_steady_case(parse(base + "level = \"fine\"\n")); });
  EXPECT_TRUE(contains(m, "input:") && contains(m, "grid.level") && contains(m, "'fine'") &&
              contains(m, "coarse, medium, seed"))
      << m;
}

TEST(FluidCase, PartialFacePatchesAreCheckedOnInput) {
  const auto dir = case_dir("partial");
  // Wall over i in [0, 2), symmetry over [2, 4): accepted, with the ranges kept.
  const auto ok =
      load(dir, box_case(dir, jmin("[0, 2, 0, 2]", "wall", "w") + jmin("[2, 4, 0, 2]", "symmetry", "s")));
  int found = 0;
  for (const auto& p : ok.grid.patches())
    if (p.name == "w" || p.name == "s") {
      ++found;
      EXPECT_EQ(p.range.hi[0] - p.range.lo[0], 2);
      EXPECT_EQ(p.range.lo[0], p.name == "w" ? 0 : 2);
    }
  EXPECT_EQ(found, 2);
  // Overlap: the message names the entry (6th patch), both patches and the ranges.
  const std::string overlap = load_error(
      dir, box_case(dir, jmin("[0, 3, 0, 2]", "wall", "w") + jmin("[2, 4, 0, 2]", "symmetry", "s")));
  EXPECT_TRUE(contains(overlap, "case.toml") && contains(overlap, "[[grid.patch]] entry 7 ('s')") &&
              contains(overlap, "overlaps") && contains(overlap, "'w'"))
      << overlap;
  // Gap: cell i = 2 of j_min on no patch.
  const std::string gap = load_error(
      dir, box_case(dir, jmin("[0, 2, 0, 2]", "wall", "w") + jmin("[3, 4, 0, 2]", "symmetry", "s")));
  EXPECT_TRUE(contains(gap, "case.toml") && contains(gap, "face j_min") && contains(gap, "i = 2") &&
              contains(gap, "no boundary patch"))
      << gap;
  // Outside the face (i has 4 cells).
  const std::string out = load_error(dir, box_case(dir, jmin("[0, 5, 0, 2]", "wall", "w")));
  EXPECT_TRUE(contains(out, "entry 6 ('w')") && contains(out, "outside the face") && contains(out, "[0, 4)"))
      << out;
  // Not cell indices.
  const std::string frac = load_error(dir, box_case(dir, jmin("[0, 1.5, 0, 2]", "wall", "w")));
  EXPECT_TRUE(contains(frac, "grid.patch[6].range") && contains(frac, "integers")) << frac;
  fs::remove_all(dir);
}

TEST(FluidCase, WingExportReadsBackWithTheSamePatchesAndConnections) {
  const auto dir = case_dir("wing_export");
  const MultiblockGrid g = wing_grid(wing_level("coarse"));
  Plot3dWriteOptions o;
  o.encoding = Plot3dEncoding::binary;
  write_plot3d(dir / "wing.x", plot3d_blocks(g), o);
  const FluidSteadySetup s = load(dir, std::string(kHead) + plot3d_case_grid_section(g, "wing.x"));
  ASSERT_EQ(s.grid.patches().size(), g.patches().size());
  ASSERT_EQ(s.grid.connections().size(), g.connections().size());
  for (std::size_t q = 0; q < g.patches().size(); ++q) {
    // Patches come back in the order of the section: boundaries first, then connection sides.
    const auto& p = g.patches()[q];
    bool same = false;
    for (const auto& r : s.grid.patches())
      same |= r.name == p.name && r.type == p.type && r.face == p.face && r.range.lo == p.range.lo &&
              r.range.hi == p.range.hi;
    EXPECT_TRUE(same) << p.name;
  }
  for (std::size_t c = 0; c < g.connections().size(); ++c) {
    EXPECT_EQ(s.grid.connections()[c].perm, g.connections()[c].perm);
    EXPECT_EQ(s.grid.connections()[c].sign, g.connections()[c].sign);
  }
  EXPECT_EQ(s.grid.block(0).real_nodes(), g.block(0).real_nodes());  // real*8 binary is exact
  fs::remove_all(dir);
}

TEST(FluidCase, RotatedPeriodicInterfaceFromTheCaseFile) {
  const auto dir = case_dir("rotated");
  // Annular sector r in [1, 2], theta in [0, 45 deg], z in [0, 1] (i = r, j = theta, k = z).
  const int nr = 2, nt = 3, nz = 1;
  Plot3dBlock b{nr + 1, nt + 1, nz + 1, {}};
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= nt; ++j)
      for (int i = 0; i <= nr; ++i) {
        const double r = 1.0 + 0.5 * i, t = 0.25 * 3.14159265358979323846 * j / nt;
        b.xyz.emplace_back(r * std::cos(t), r * std::sin(t), static_cast<double>(k));
      }
  write_plot3d(dir / "sector.xyz", {b});
  std::string t = std::string(kHead) + "[grid]\ngenerator = \"plot3d\"\nfile = \"sector.xyz\"\n";
  for (const char* f : {"i_min", "i_max", "k_min", "k_max"})
    t += fmt::format("[[grid.patch]]\nblock = 0\nface = \"{}\"\ntype = \"farfield\"\n", f);
  const std::string rot =
      "[[grid.interface]]\nname = \"theta\"\ntype = \"periodic\"\nblock_a = 0\nface_a = "
      "\"j_min\"\nblock_b = 0\nface_b = \"j_max\"\nrotation_angle = 45\n";
  const auto s = load(dir, t + rot);
  ASSERT_EQ(s.grid.connections().size(), 1u);
  EXPECT_TRUE(s.grid.connections()[0].transform.rotates());
  // A wrong angle does not match; both a translation and a rotation are refused.
  const std::string wrong = load_error(dir, t + rot.substr(0, rot.size() - 3) + "40\n");
  EXPECT_TRUE(contains(wrong, "[[grid.interface]] entry 1 ('theta')") && contains(wrong, "do not match"))
      << wrong;
  const std::string both = load_error(dir, t + rot + "translation = [0, 0, 1]\n");
  EXPECT_TRUE(contains(both, "rotation_angle") && contains(both, "not both")) << both;
  fs::remove_all(dir);
}
