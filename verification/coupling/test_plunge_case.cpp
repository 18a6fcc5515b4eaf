// The fsi_plunge case (plunge_case.hpp) on a CI-sized wing (the "tiny" wing grid,
// 3,840 cells, and a 2 × 4-cell plate; not a resolved flow — the Heathcote runs use
// the coarse level and up): every coupled step converges; the SI forces of the
// history and its coefficients agree with the hand-computed water units (ρU²A/2 with
// A = c s); restart is bit for bit and a checkpoint of another case is refused; bad
// input is named and writes nothing.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/plunge_case.hpp"
#include "io/checkpoint.hpp"
#include "structure/base_excitation.hpp"
#include "support/csv_table.hpp"
#include "support/plunge_schema.hpp"
#include "support/report.hpp"

using namespace fsi;
namespace fs = std::filesystem;

namespace {

// 16 steps per period at kG = 1.82 (f = 1.738 Hz); `periods` 1/16 per step.
std::string case_text(double periods, const std::string& extra = "", double E = 193e9) {
  return fmt::format(R"(
[case]
type = "fsi_plunge"
name = "wing"
[mesh]
type = "plate"
lx = 0.1
ly = 0.3
nx = 2
ny = 4
[material]
E = {}
nu = 0.29
thickness = 0.001
density = 15000.0
[[bc]]
group = "ymin"
type = "clamped"
[flow]
mach = 0.05
[grid]
generator = "wing"
level = "tiny"
[inner]
solver = "newton_krylov"
max_iterations = 10
relative_tolerance = 1e-3
cfl = 5.0
cfl_start = 5.0
[motion]
amplitude = 0.0175
kG = 1.82
chord = 0.1
phase = 90.0
[time]
steps_per_period = 16
periods = {}
[coupling]
accelerator = "iqn_ils"
relative_tolerance = 1e-4
max_subiterations = 30
[response]
periods = 0.125
[output]
checkpoint_every = 1
{}
)",
                     E, periods, extra);
}

std::vector<coupling::PlungeRunSummary> run(const std::string& text, const fs::path& dir,
                                            bool restart = false) {
  static const CaseSchema s = fsi::testing::fsi_plunge_schema();
  const CaseFile c = CaseFile::parse(text, "wing.toml", s);
  io::OutputDir out(dir);
  return coupling::run_fsi_plunge_case(c, out, restart);
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fsi_plunge_case_" + name);
  fs::remove_all(d);
  return d;
}

using fsi::testing::read_csv;

}  // namespace

TEST(PlungeCase, ConvergesWithWaterUnitsAndRestartsBitForBit) {
  const fs::path full = fresh("full"), part = fresh("part");
  const auto s = run(case_text(3.0 / 16.0), full);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].unconverged_steps, 0);
  fsi::testing::report("fsi_plunge tiny wing, IQN-ILS", "mean sub-iterations", s[0].mean_subiterations, 0.0,
                       true);
  std::vector<std::string> h;
  const auto rows = read_csv(full / "wing_history.csv", h);
  ASSERT_EQ(rows.size(), 3u);
  const auto col = [&](const std::string& name) { return fsi::testing::csv_column(h, name); };
  // C_T = −F_x/q A and C_L = F_z/q A with q = ½ρU² = 45 Pa and A = c s = 0.03 m²
  // (hand values; the fluid's non-dimensional force times ρU²L² on the one side, its
  // coefficient on the other): agreement to the CSV's 17 significant digits.
  for (const auto& r : rows) {
    EXPECT_EQ(r[col("coupling_converged")], 1.0);
    const double q_a = 0.5 * 1000.0 * 0.09 * 0.03;
    EXPECT_NEAR(r[col("C_T")], -r[col("Fx")] / q_a, 1e-12 * std::abs(r[col("Fz")] / q_a));
    EXPECT_NEAR(r[col("C_L")], r[col("Fz")] / q_a, 1e-12 * std::abs(r[col("Fz")] / q_a));
    // The root moves as prescribed: z0 cos(2π f t); the seed's power coefficient is
    // −F_z v_root/(½ρU³ c s) with v_root = −z0 ω sin ωt.
    const double omega = 2.0 * 1.82 * 0.3 / 0.1, t = r[col("time")];
    EXPECT_NEAR(r[col("root_z")], 0.0175 * std::cos(omega * t), 1e-15);
    const double v_root = -0.0175 * omega * std::sin(omega * t);
    EXPECT_NEAR(r[col("C_P_root")], -r[col("Fz")] * v_root / (q_a * 0.3),
                1e-12 * std::abs(r[col("Fz")] * v_root / (q_a * 0.3)) + 1e-15);
    // Gauge loads: the wall is open at the root plane, where the absolute free-stream
    // pressure p∞ = ρU²/(γM²) = 25.7 kPa would put p∞ A_root ≈ 21 N (A_root = 0.0822 c²
    // for a NACA0012) on the tip along −y. The gauge spanwise force is of order
    // ½ρU² |C_p| A_root ≤ 3 · 45 Pa · A_root (|C_p| ≤ 3 on a plunging tip), below 0.6 % of that.
    const double spurious = 1000.0 * 0.09 / (1.4 * 0.05 * 0.05) * 0.0822 * 0.01;
    EXPECT_LT(std::abs(r[col("Fy")]), 0.01 * spurious) << "step " << r[col("step")];
  }
  // The summary's wet-mode estimate is the single-mode inversion of its own amplitude
  // ratio and phase lag (units Hz, lag sign): the inversion run here on the summary's
  // values decides whether an estimate exists (3 steps from rest are a transient, for
  // which it may not) and, where it does, the forward model reproduces ratio and lag.
  std::vector<std::string> hsum;
  const auto summary = read_csv(full / "wing_summary.csv", hsum);
  ASSERT_EQ(summary.size(), 1u);
  const auto scol = [&](const std::string& name) { return fsi::testing::csv_column(hsum, name); };
  const auto& srow = summary[0];
  // mean C_T over the fit window (t_end − 0.125/f, t_end] (response.periods = 0.125, 16
  // steps per period): the last two steps exactly, not the one before them too
  const double f = 1.82 * 0.3 / (std::numbers::pi * 0.1), t_end = rows.back()[col("time")];
  double sum_ct = 0.0;
  int in_window = 0;
  for (const auto& r : rows)
    if (r[col("time")] > t_end - 0.125 / f + 1e-9) {
      sum_ct += r[col("C_T")];
      ++in_window;
    }
  EXPECT_EQ(in_window, 2);
  EXPECT_NEAR(srow[scol("mean_C_T")], sum_ct / in_window, 1e-12 * std::abs(sum_ct));
  const auto expected = fsi::structure::modal_estimate_from_transmissibility(
      std::polar(srow[scol("tip_amplitude_ratio")],
                 -srow[scol("tip_phase_lag_deg")] * std::numbers::pi / 180.0),
      fsi::structure::kUniformCantileverParticipation);
  EXPECT_EQ(expected.valid, srow[scol("wet_frequency_hz_estimate")] > 0.0);
  if (expected.valid) {
    // the CSV's 17 significant digits, through the inversion's conditioning: 1e-9 relative
    EXPECT_NEAR(srow[scol("wet_frequency_hz_estimate")],
                srow[scol("frequency_hz")] / expected.frequency_ratio,
                1e-9 * srow[scol("wet_frequency_hz_estimate")]);
    const auto model = fsi::structure::base_excitation_transmissibility(
        srow[scol("frequency_hz")] / srow[scol("wet_frequency_hz_estimate")],
        srow[scol("wet_damping_ratio_estimate")], fsi::structure::kUniformCantileverParticipation);
    EXPECT_NEAR(std::abs(model), srow[scol("tip_amplitude_ratio")], 1e-9);
    EXPECT_NEAR(-std::arg(model) * 180.0 / std::numbers::pi, srow[scol("tip_phase_lag_deg")], 1e-7);
  } else {
    EXPECT_EQ(srow[scol("wet_damping_ratio_estimate")], 0.0);
  }
  // The timing split: one row per step; the flow's residual and preconditioner parts lie
  // inside its interval (one monotonic clock), and every remainder is >= 0 up to the
  // CSV's 17 digits.
  {
    std::vector<std::string> ht;
    const auto timing = read_csv(full / "wing_timing.csv", ht);
    ASSERT_EQ(timing.size(), rows.size());
    const auto tcol = [&](const std::string& name) { return fsi::testing::csv_column(ht, name); };
    for (const auto& r : timing) {
      const double flow = r[tcol("fluid_flow_s")], res = r[tcol("fluid_flow_residual_s")],
                   pre = r[tcol("fluid_flow_preconditioner_s")];
      EXPECT_GT(res, 0.0);
      EXPECT_GT(pre, 0.0);
      EXPECT_LE(res + pre, flow * (1.0 + 1e-12));
      EXPECT_GE(r[tcol("coupling_other_s")], -1e-12 * r[tcol("wall_s")]);
    }
  }
  // Restart: 2 steps, then --restart to 3: the same bytes.
  run(case_text(2.0 / 16.0), part);
  run(case_text(3.0 / 16.0), part, true);
  for (const char* file : {"wing_history.csv", "wing_summary.csv", "wing.checkpoint"})
    EXPECT_TRUE(bytes(full / file) == bytes(part / file)) << file << " differs after a restart";
  // Another structure: the checkpoint is refused as another case's.
  try {
    run(case_text(4.0 / 16.0, "", 70e9), part, true);
    ADD_FAILURE() << "restart with another material did not fail";
  } catch (const io::CheckpointError& e) {
    EXPECT_EQ(e.kind(), io::CheckpointError::Kind::other_case) << e.what();
  }
  // Other solver settings (the coupling and inner tolerances, the shell's Newton cap) are
  // not another case: the run continues from step 3 and names each change.
  {
    std::string t = case_text(4.0 / 16.0, "[shell]\nmax_iterations = 40\n");
    t.replace(t.find("relative_tolerance = 1e-4"), 25, "relative_tolerance = 1e-3");
    t.replace(t.find("relative_tolerance = 1e-3"), 25, "relative_tolerance = 3e-3");
    std::ostringstream log;
    fsi::log::set_sink(log);
    std::vector<coupling::PlungeRunSummary> cont;
    try {
      cont = run(t, part, true);
    } catch (...) {
      fsi::log::set_sink(std::cerr);
      throw;
    }
    fsi::log::set_sink(std::cerr);
    ASSERT_EQ(cont.size(), 1u);
    EXPECT_EQ(cont[0].steps, 4);
    const std::string m = log.str();
    EXPECT_NE(m.find("inner.relative_tolerance 0.001 -> 0.003"), std::string::npos) << m;
    EXPECT_NE(m.find("coupling.relative_tolerance 0.0001 -> 0.001"), std::string::npos) << m;
    EXPECT_NE(m.find("shell.max_iterations"), std::string::npos) << m;
  }
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(full);
    fs::remove_all(part);
  }
}

// motion.ramp_periods reaches the one plunge law that moves the shell's support, the
// fluid grid and the power: the root follows r(t) z0 cos(ωt) with the quintic smoothstep
// r over 2 of the 4 steps (r = 1/2 at the first step, 1 from the second), and the power
// uses the ramped velocity r' z0 cos ωt − r z0 ω sin ωt (hand formulas).
TEST(PlungeCase, RampedStartMovesTheRootByTheSmoothstep) {
  const fs::path dir = fresh("ramp");
  std::string t = case_text(4.0 / 16.0);
  t.replace(t.find("phase = 90.0"), 12, "phase = 90.0\nramp_periods = 0.125");
  const auto s = run(t, dir);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].unconverged_steps, 0);
  std::vector<std::string> h;
  const auto rows = read_csv(dir / "wing_history.csv", h);
  ASSERT_EQ(rows.size(), 4u);
  const auto col = [&](const std::string& name) { return fsi::testing::csv_column(h, name); };
  const double omega = 2.0 * 1.82 * 0.3 / 0.1, tr = 0.125 * 2.0 * std::numbers::pi / omega;
  for (const auto& r : rows) {
    const double time = r[col("time")], x = std::min(time / tr, 1.0);
    const double ramp = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
    const double dramp = 30.0 * x * x * (1.0 - x) * (1.0 - x) / tr;
    EXPECT_NEAR(r[col("root_z")], ramp * 0.0175 * std::cos(omega * time), 1e-15) << "t = " << time;
    const double v_root = 0.0175 * (dramp * std::cos(omega * time) - ramp * omega * std::sin(omega * time));
    const double q_a = 0.5 * 1000.0 * 0.09 * 0.03;
    EXPECT_NEAR(r[col("C_P_root")], -r[col("Fz")] * v_root / (q_a * 0.3),
                1e-12 * std::abs(r[col("Fz")] * v_root / (q_a * 0.3)) + 1e-15)
        << "t = " << time;
  }
  EXPECT_NEAR(rows[0][col("root_z")], 0.5 * 0.0175 * std::cos(omega * tr / 2.0), 1e-15);  // r(T_r/2) = 1/2
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// shell.startup_damping_* reaches the shell: a heavily damped start (ratio 5 at f, held
// for the first step and removed over the second) holds the tip's elastic deflection
// relative to the root below the undamped start's in the damped steps; a restart inside
// the schedule is bit for bit (the restored state's damping force is the schedule's at
// its time), and another schedule is another case.
TEST(PlungeCase, StartupDampingReachesTheShellAndRestartsBitForBit) {
  const fs::path plain = fresh("sd_plain"), full = fresh("sd_full"), part = fresh("sd_part");
  const auto text = [](double periods, double ratio, double hold = 0.0625) {
    std::string t = case_text(periods, "");
    t.replace(t.find("[response]\nperiods = 0.125"), 26, "[response]\nperiods = 0.0625");
    if (ratio > 0.0)
      t += fmt::format(
          "[shell]\nstartup_damping_ratio = {}\nstartup_damping_periods = {}\n"
          "startup_damping_ramp_periods = 0.0625\n",
          ratio, hold);
    return t;
  };
  const fs::path held = fresh("sd_held");
  run(text(3.0 / 16.0, 0.0), plain);
  run(text(3.0 / 16.0, 5.0), full);
  run(text(3.0 / 16.0, 5.0, 1.0), held);  // damped throughout
  std::vector<std::string> h;
  const auto a = read_csv(plain / "wing_history.csv", h), b = read_csv(full / "wing_history.csv", h),
             d = read_csv(held / "wing_history.csv", h);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  ASSERT_EQ(d.size(), 3u);
  const auto col = [&](const std::string& name) { return fsi::testing::csv_column(h, name); };
  for (std::size_t i = 0; i < 2; ++i) {
    const double undamped = std::abs(a[i][col("tip_z_relative")]),
                 damped = std::abs(b[i][col("tip_z_relative")]);
    EXPECT_LT(damped, undamped) << "step " << i + 1;
    EXPECT_EQ(b[i][col("coupling_converged")], 1.0);
  }
  // The schedule acts step by step: the same as the held damping while it is held (step
  // 1, bit for bit), another response once it has been removed (a0 = 0 at step 2).
  EXPECT_EQ(b[0][col("tip_z_relative")], d[0][col("tip_z_relative")]);
  EXPECT_NE(b[2][col("tip_z_relative")], d[2][col("tip_z_relative")]);
  run(text(1.0 / 16.0, 5.0), part);
  run(text(3.0 / 16.0, 5.0), part, true);
  for (const char* file : {"wing_history.csv", "wing_summary.csv", "wing.checkpoint"})
    EXPECT_TRUE(bytes(full / file) == bytes(part / file)) << file << " differs after a restart";
  try {
    run(text(4.0 / 16.0, 2.0), part, true);
    ADD_FAILURE() << "restart with another start-up damping did not fail";
  } catch (const io::CheckpointError& e) {
    EXPECT_EQ(e.kind(), io::CheckpointError::Kind::other_case) << e.what();
  }
  if (!::testing::Test::HasFailure())
    for (const auto& dir : {plain, full, held, part}) fs::remove_all(dir);
}

TEST(PlungeCase, BadInputIsNamedAndWritesNothing) {
  const auto fails_with = [](const std::string& text, const std::string& key) {
    const fs::path dir = fresh("bad");
    try {
      run(text, dir);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    bool written = false;
    if (fs::exists(dir))
      for (const auto& f : fs::recursive_directory_iterator(dir))
        if (f.is_regular_file()) written = true;
    EXPECT_FALSE(written) << key;
    fs::remove_all(dir);
  };
  std::string t = case_text(0.125);
  t.replace(t.find("mach = 0.05"), 11, "mach = 0.05\nreynolds = 3e4");
  fails_with(t, "flow.reynolds");
  t = case_text(0.125);
  t.replace(t.find("[response]\nperiods = 0.125"), 26, "[response]\nperiods = 0.5");
  fails_with(t, "response.periods");
  t = case_text(0.125);  // a ramp that runs into the fitted window (0.125 of 0.125 periods)
  t.replace(t.find("phase = 90.0"), 12, "phase = 90.0\nramp_periods = 0.0625");
  fails_with(t, "motion.ramp_periods");
  fails_with(case_text(0.125, "[shell]\nstartup_damping_ratio = -0.3\n"), "shell.startup_damping_ratio");
  t = case_text(0.125);
  t.replace(t.find("kG = 1.82"), 9, "kG = 1.82\nfrequency = 2.0");
  fails_with(t, "motion.frequency");
  fails_with(case_text(0.125, "tip_group = \"nowhere\""), "output.tip_group");
  t = case_text(0.125);
  t.replace(t.find("level = \"tiny\""), 14, "level = \"huge\"");
  fails_with(t, "huge");
}
