// Validation of the unsteady fluid solver on a rigidly plunging grid: the 2D NACA0012
// section of cases/heathcote/rigid_section.toml (Euler, M 0.05 preconditioned,
// h0/c = 0.02) against Theodorsen's lift and Garrick's power (fluid/theodorsen.hpp).
// Label `long` (about 40 min on one core): three reduced frequencies on the coarse
// level with 64 steps per period, and at kG = 1.82 the step halved (128 per period)
// and the medium level, into <build>/validation_out/plunge_section/<tag>/; and the Mach
// dependence at kG 1.82 (M 0.05, 0.02, 0.01; about 11 min more); and the section at the
// Heathcote amplitude in laminar flow on two grids and two steps (about 17 min more).
//
// Measured quantities over the last full period (4 periods run; the start-up transient
// of the impulsive start decays within the first two): the first harmonic of C_L(t)
// (amplitude and phase relative to z = h0 sin ωt, by the discrete Fourier sums over
// the period's steps) and the mean of C_P.
//
// Why the tolerances: thin-airfoil theory is for a flat plate. The 12 % thick section
// differs by O(t/c) in the lift slope (up to ~+10 % for the steady lift slope of
// NACA0012 in inviscid flow), and the coarse grids add numerical dissipation that
// lowers the lift (below). The bounds are therefore the plate theory's reach, not a
// discretisation error: amplitude within 8 %, phase within 3°, power within 8 %;
// and the grid and time-step changes must be small against those bounds.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "case_text.hpp"
#include "core/case_file.hpp"
#include "fluid/theodorsen.hpp"
#include "fluid/unsteady_case.hpp"
#include "io/output_dir.hpp"
#include "support/report.hpp"

namespace {

namespace fs = std::filesystem;
using fsi::testing::report_at_most;

constexpr double kChord = 0.1, kAmplitude = 0.002;  // h0/c = 0.02, as the case file

struct Config {
  std::string tag;
  double kg;
  int steps_per_period;
  std::string level;
  double mach = 0.05;
  // Mach study: smooth start (z = h0 cos ωt from rest, phase 90°) and the inner settings
  // that converge M 0.01-0.05 (40 GMRES vectors with the line search; plunge_section.md).
  bool mach_study = false;
  // Heathcote amplitude in laminar flow: Re 3e4, h0/c 0.175, smooth start.
  bool viscous_heathcote = false;
};

struct Result {
  std::complex<double> lift;  // first harmonic: C_L ≈ Im(lift e^{iωt})
  double mean_power = 0.0;
  std::vector<double> cl, ct;         // the last period's C_L(t), C_T(t)
  double previous_mean_thrust = 0.0;  // mean C_T of the period before the last
};

Result run(const Config& cfg) {
  std::string text = fsi::testing::read_text(fsi::testing::source_path("cases/heathcote/rigid_section.toml"));
  const double f = cfg.kg / (std::numbers::pi * kChord);  // kG = π f c / U, U = 1
  fsi::testing::set_value(text, "motion", "frequency", fmt::format("{}", f));
  fsi::testing::set_value(text, "time", "steps_per_period", fmt::format("{}", cfg.steps_per_period));
  fsi::testing::set_value(text, "grid", "level", fmt::format("\"{}\"", cfg.level));
  fsi::testing::set_value(text, "case", "name", fmt::format("\"{}\"", cfg.tag));
  fsi::testing::set_value(text, "output", "vtk_every", "0");
  fsi::testing::set_value(text, "flow", "mach", fmt::format("{}", cfg.mach));
  if (cfg.viscous_heathcote) {
    fsi::testing::set_value(text, "flow", "inviscid", "false\nreynolds = 3.0e4");
    fsi::testing::set_value(text, "motion", "amplitude", "0.0175");
    fsi::testing::set_value(text, "motion", "direction", "[0.0, 0.0, 1.0]\nphase = 90.0");
  }
  if (cfg.mach_study) {  // keys the case file does not have, added after existing lines
    fsi::testing::set_value(text, "motion", "direction", "[0.0, 0.0, 1.0]\nphase = 90.0");
    fsi::testing::set_value(text, "inner", "cfl_start", "5.0\nkrylov_vectors = 40\nline_search = 3");
  }
  fsi::CaseSchema schema;
  schema.add(fsi::string_key("case.type", "", std::nullopt, {"fluid_unsteady"})).required();
  schema.add(fsi::string_key("case.name", "", "case"));
  schema.add(fsi::string_key("case.description", "", ""));
  fsi::fluid::declare_fluid_unsteady_case(schema);
  const auto c = fsi::CaseFile::parse(text, cfg.tag + ".toml", schema);
  const fs::path dir = fs::path("validation_out") / "plunge_section" / cfg.tag;
  {
    fsi::io::OutputDir out(dir);
    fsi::fluid::run_fluid_unsteady_case(c, out, false);
  }
  // loads CSV: step, time, ..., C_L (column 10), ..., C_T (column 12), C_P (column 13)
  std::ifstream csv(dir / (cfg.tag + "_loads.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<double> t, cl, ct, cp;
  while (std::getline(csv, line)) {
    std::stringstream ls(line);
    std::vector<double> r;
    for (std::string v; std::getline(ls, v, ',');) r.push_back(std::stod(v));
    t.push_back(r.at(1));
    cl.push_back(r.at(10));
    ct.push_back(r.at(12));
    cp.push_back(r.at(13));
  }
  const int n = cfg.steps_per_period;
  if (static_cast<int>(t.size()) < 2 * n) throw std::runtime_error(cfg.tag + ": fewer than two periods");
  const double w = 2.0 * std::numbers::pi * f;
  Result res;
  double a = 0.0, b = 0.0;
  for (std::size_t s = t.size() - static_cast<std::size_t>(n); s < t.size(); ++s) {
    a += 2.0 / n * cl[s] * std::cos(w * t[s]);
    b += 2.0 / n * cl[s] * std::sin(w * t[s]);
    res.mean_power += cp[s] / n;
    res.cl.push_back(cl[s]);
    res.ct.push_back(ct[s]);
    res.previous_mean_thrust += ct[s - static_cast<std::size_t>(n)] / n;
  }
  res.lift = {b, a};  // Im((b + ia) e^{iωt}) = b sin ωt + a cos ωt
  return res;
}

double phase_deg(std::complex<double> z) {
  return std::arg(z) * 180.0 / std::numbers::pi;
}

}  // namespace

TEST(PlungeSection, LiftAndPowerAgainstTheodorsenAndGarrick) {
  const std::vector<Config> configs = {{"k100_n64_coarse", 1.0, 64, "coarse"},
                                       {"k182_n64_coarse", 1.82, 64, "coarse"},
                                       {"k280_n64_coarse", 2.8, 64, "coarse"},
                                       {"k182_n128_coarse", 1.82, 128, "coarse"},
                                       {"k182_n64_medium", 1.82, 64, "medium"}};
  std::vector<Result> r;
  for (const auto& cfg : configs) {
    r.push_back(run(cfg));
    const auto th = fsi::fluid::plunge_theory(cfg.kg, kAmplitude / kChord);
    const std::string name = fmt::format("plunging section {}", cfg.tag);
    const double amp_err = std::abs(r.back().lift) / std::abs(th.lift) - 1.0;
    const double phase_err = phase_deg(r.back().lift) - phase_deg(th.lift);
    const double power_err = r.back().mean_power / th.mean_power - 1.0;
    fsi::testing::report(name, "C_L amplitude (Theodorsen " + fmt::format("{:.4f}", std::abs(th.lift)) + ")",
                         std::abs(r.back().lift), 0.0, true);
    fsi::testing::report(name, "C_L phase deg (Theodorsen " + fmt::format("{:.2f}", phase_deg(th.lift)) + ")",
                         phase_deg(r.back().lift), 0.0, true);
    EXPECT_TRUE(report_at_most(name, "|C_L amplitude / Theodorsen - 1|", std::abs(amp_err), 0.08));
    EXPECT_TRUE(report_at_most(name, "|C_L phase - Theodorsen| deg", std::abs(phase_err), 3.0));
    EXPECT_TRUE(report_at_most(name, "|mean C_P / Garrick - 1|", std::abs(power_err), 0.08));
  }
  // Discretisation: halving dt or refining the grid changes the amplitude by less
  // than the plate-theory bound above (the solution is converged to that level).
  const double a = std::abs(r[1].lift);
  EXPECT_TRUE(report_at_most("plunging section kG 1.82", "|amplitude(n128) / amplitude(n64) - 1|",
                             std::abs(std::abs(r[3].lift) / a - 1.0), 0.02));
  EXPECT_TRUE(report_at_most("plunging section kG 1.82", "|amplitude(medium) / amplitude(coarse) - 1|",
                             std::abs(std::abs(r[4].lift) / a - 1.0), 0.04));
}

// Mach dependence of the low-Mach mapping (issue 11 item 4): kG 1.82 at M 0.05, 0.02 and
// 0.01. The loads change by a compressibility effect of the acoustic reduced frequency
// ωb/a = kG·M (0.091 at M 0.05): linearised compressible theory differs from the
// incompressible one at O((kG·M)²), so the C_L amplitude should move as M², i.e. the
// ratio of the changes 0.05→0.02 and 0.02→0.01 should be (0.05² − 0.02²)/(0.02² − 0.01²)
// = 7 (observed exponent within 1.7-2.3: the inner tolerance 1e-3 moves the amplitude by
// < 0.01 %, against a 0.02→0.01 change of 0.12 % measured); between M 0.02 and 0.01
// the histories agree within 1 % of the C_L amplitude (measured 0.19 %).
TEST(PlungeSection, MachDependenceIsQuadraticAndSmallBelowMach002) {
  std::vector<Result> r;
  for (double m : {0.05, 0.02, 0.01})
    r.push_back(run(
        {fmt::format("k182_m{:03d}", static_cast<int>(std::lround(m * 1000))), 1.82, 64, "coarse", m, true}));
  const double a05 = std::abs(r[0].lift), a02 = std::abs(r[1].lift), a01 = std::abs(r[2].lift);
  const double ratio = (a05 - a02) / (a02 - a01);
  // exponent p with (0.05^p − 0.02^p)/(0.02^p − 0.01^p) = ratio, by bisection (monotone in p)
  auto model = [](double p) {
    return (std::pow(0.05, p) - std::pow(0.02, p)) / (std::pow(0.02, p) - std::pow(0.01, p));
  };
  double lo = 0.5, hi = 4.0;
  for (int i = 0; i < 60; ++i) (model(0.5 * (lo + hi)) < ratio ? lo : hi) = 0.5 * (lo + hi);
  const double p = 0.5 * (lo + hi);
  for (std::size_t i = 0; i < r.size(); ++i)
    fsi::testing::report("plunging section kG 1.82 Mach study", fmt::format("C_L amplitude, case {}", i),
                         std::abs(r[i].lift), 0.0, true);
  EXPECT_TRUE(
      fsi::testing::report_at_least("plunging section kG 1.82", "exponent of the Mach dependence", p, 1.7));
  EXPECT_TRUE(report_at_most("plunging section kG 1.82", "exponent of the Mach dependence", p, 2.3));
  double amp = 0.0, dcl = 0.0, dct = 0.0;
  for (std::size_t s = 0; s < r[1].cl.size(); ++s) {
    amp = std::max(amp, std::abs(r[1].cl[s]));
    dcl = std::max(dcl, std::abs(r[1].cl[s] - r[2].cl[s]));
    dct = std::max(dct, std::abs(r[1].ct[s] - r[2].ct[s]));
  }
  EXPECT_TRUE(report_at_most("plunging section kG 1.82", "max |C_L(M 0.02) - C_L(M 0.01)| / C_L amplitude",
                             dcl / amp, 0.01));
  EXPECT_TRUE(report_at_most("plunging section kG 1.82", "max |C_T(M 0.02) - C_T(M 0.01)| / C_L amplitude",
                             dct / amp, 0.01));
}

// The section at the Heathcote amplitude in laminar flow (issue 11: 2D, Re 3e4, kG 1.82,
// h0/c 0.175): mean C_T, C_T peak-to-peak and the C_L first harmonic on the coarse grid
// at 100 and 200 steps per period and on the medium grid at 100 (smooth start, 4
// periods, the last one). No fixed reference exists for these numbers (the experiment
// reports the 3D wings); they are the grid and time-step convergence evidence, reported
// with the differences (plunge_section.md). Asserted is the ordering of the error
// sources the study resolves: the window is periodic (period-to-period change of mean C_T
// ≤ 1 %) and the time step is not the limiting error (halving Δt moves mean C_T, its
// peak-to-peak and |Ĉ_L| by ≤ 2 %, a fifth of the ~10 % the medium grid moves mean C_T;
// measured 0.3 %, 0.2 %, 0.2 %). About 17 min on one core.
TEST(PlungeSection, ViscousHeathcoteAmplitudeGridAndTimeStep) {
  const std::vector<Config> configs = {{"visc_n100_coarse", 1.82, 100, "coarse", 0.05, false, true},
                                       {"visc_n200_coarse", 1.82, 200, "coarse", 0.05, false, true},
                                       {"visc_n100_medium", 1.82, 100, "medium", 0.05, false, true}};
  std::vector<Result> r;
  std::vector<double> thrust, p2p;
  for (const auto& cfg : configs) {
    r.push_back(run(cfg));
    const auto& ct = r.back().ct;
    double mean = 0.0;
    for (double v : ct) mean += v / static_cast<double>(ct.size());
    thrust.push_back(mean);
    p2p.push_back(*std::max_element(ct.begin(), ct.end()) - *std::min_element(ct.begin(), ct.end()));
    const std::string name = fmt::format("viscous section {}", cfg.tag);
    fsi::testing::report(name, "mean C_T", mean, 0.0, true);
    fsi::testing::report(name, "C_T peak-to-peak", p2p.back(), 0.0, true);
    fsi::testing::report(name, "|C_L first harmonic|", std::abs(r.back().lift), 0.0, true);
    fsi::testing::report(name, "C_L phase deg", phase_deg(r.back().lift), 0.0, true);
    fsi::testing::report(name, "mean C_P", r.back().mean_power, 0.0, true);
    EXPECT_TRUE(report_at_most(name, "|period-to-period change of mean C_T| / mean C_T",
                               std::abs(mean - r.back().previous_mean_thrust) / std::abs(mean), 0.01));
  }
  const std::string name = "viscous section kG 1.82";
  EXPECT_TRUE(report_at_most(name, "|mean C_T(n200) / mean C_T(n100) - 1|",
                             std::abs(thrust[1] / thrust[0] - 1.0), 0.02));
  EXPECT_TRUE(
      report_at_most(name, "|C_T p2p(n200) / C_T p2p(n100) - 1|", std::abs(p2p[1] / p2p[0] - 1.0), 0.02));
  EXPECT_TRUE(report_at_most(name, "||C_L1|(n200) / |C_L1|(n100) - 1|",
                             std::abs(std::abs(r[1].lift) / std::abs(r[0].lift) - 1.0), 0.02));
  fsi::testing::report(name, "mean C_T(medium) / mean C_T(coarse) - 1", thrust[2] / thrust[0] - 1.0, 0.0,
                       true);
  fsi::testing::report(name, "|C_L1|(medium) / |C_L1|(coarse) - 1",
                       std::abs(r[2].lift) / std::abs(r[0].lift) - 1.0, 0.0, true);
}
