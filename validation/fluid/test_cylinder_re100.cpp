// Validation: laminar flow past a circular cylinder at Re = 100 (M = 0.1, Weiss-Smith
// preconditioning, BDF2 dual time) on the cylinder O-grid (issue 10): Strouhal number,
// mean drag and lift amplitude against published values (data/cylinder_re100.csv, with
// sources), from three grids and two time steps. Label `long` (about 2.5 hours on one
// core): it runs cases/fluid/cylinder_re100.toml with the grid and time-step overrides
// below to t = 100 D/U into <build>/validation_out/cylinder_re100/<tag>/, and with
// FSI_WRITE_TABLES=1 writes validation/fluid/cylinder_re100_table.md.
//
// Statistics over the last `kPeriods` full lift periods (validation/fluid/shedding_stats.py
// computes the same from any loads CSV): St = D/(U T) with T the mean interval between
// upward zero crossings of C_L − mean(C_L) (linear interpolation); mean C_D over exactly
// those periods; C_L amplitude (max − min)/2; and the change of the per-period mean C_D
// between the last two periods (periodic state reached).
//
// The grid-converged values are Richardson extrapolations (Roache 1998, Verification and
// Validation in Computational Science and Engineering, §5.4) of the three grids 64 x 48,
// 96 x 64 and 128 x 96 at Δt = 0.05 with the observed order p of each quantity, solved from
// (f₁ − f₂)/(f₂ − f₃) = (h₁ᵖ − h₂ᵖ)/(h₂ᵖ − h₃ᵖ), h ∝ 1/n_around (the radial spacing is refined
// in the same ratio); the published values are compared with those, and the finest grid's
// distance from them is its discretisation error.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/case_file.hpp"
#include "fluid/unsteady_case.hpp"
#include "support/csv_table.hpp"
#include "support/report.hpp"

namespace {

using fsi::testing::report_at_least;
using fsi::testing::report_at_most;
namespace fs = std::filesystem;

constexpr int kPeriods = 4;

struct Shedding {
  double strouhal = 0, mean_drag = 0, lift_amplitude = 0, drag_change = 0;
};

using fsi::testing::read_csv;

std::optional<Shedding> shedding(const fs::path& loads) {
  std::vector<std::string> h;
  const auto rows = read_csv(loads, h);
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), n) - h.begin());
  };
  const std::size_t it = col("time"), id = col("C_D"), il = col("C_L"), n = rows.size();
  double mean_cl = 0;
  for (std::size_t i = n / 2; i < n; ++i) mean_cl += rows[i][il] / static_cast<double>(n - n / 2);
  std::vector<double> ups;
  for (std::size_t i = 1; i < n; ++i) {
    const double a = rows[i - 1][il] - mean_cl, b = rows[i][il] - mean_cl;
    if (a < 0 && b >= 0) ups.push_back(rows[i - 1][it] + (rows[i][it] - rows[i - 1][it]) * (-a) / (b - a));
  }
  if (ups.size() < kPeriods + 1) return std::nullopt;
  const std::vector<double> w(ups.end() - (kPeriods + 1), ups.end());
  Shedding s;
  s.strouhal = kPeriods / (w.back() - w.front());
  double sum = 0, lo = 1e300, hi = -1e300;
  int count = 0;
  std::vector<double> per(kPeriods, 0.0), cnt(kPeriods, 0.0);
  for (const auto& r : rows) {
    if (r[it] < w.front() || r[it] >= w.back()) continue;
    sum += r[id];
    ++count;
    lo = std::min(lo, r[il]);
    hi = std::max(hi, r[il]);
    const auto k = static_cast<std::size_t>(std::upper_bound(w.begin(), w.end(), r[it]) - w.begin() - 1);
    per[k] += r[id];
    cnt[k] += 1;
  }
  s.mean_drag = sum / count;
  s.lift_amplitude = 0.5 * (hi - lo);
  s.drag_change = std::abs(per[kPeriods - 1] / cnt[kPeriods - 1] - per[kPeriods - 2] / cnt[kPeriods - 2]);
  return s;
}

struct Config {
  std::string tag;
  int ni, nj;
  double first_height, dt;
  long steps;
};

std::string replace(std::string t, const std::string& from, const std::string& to) {
  const auto p = t.find(from);
  if (p == std::string::npos) throw std::runtime_error("case text lacks '" + from + "'");
  return t.replace(p, from.size(), to);
}

Shedding run(const Config& cfg) {
  std::ifstream in(fsi::testing::source_path("cases/fluid/cylinder_re100.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = replace(text, "ni = 128", fmt::format("ni = {}", cfg.ni));
  text = replace(text, "nj = 96", fmt::format("nj = {}", cfg.nj));
  text = replace(text, "first_height = 0.005", fmt::format("first_height = {}", cfg.first_height));
  text = replace(text, "dt = 0.05", fmt::format("dt = {}", cfg.dt));
  text = replace(text, "steps = 4000", fmt::format("steps = {}", cfg.steps));
  text = replace(text, "name = \"cyl\"", fmt::format("name = \"{}\"", cfg.tag));
  text = replace(text, "vtk_every = 200", "vtk_every = 0");
  fsi::CaseSchema schema;
  schema.add(fsi::string_key("case.type", "", std::nullopt, {"fluid_unsteady"})).required();
  schema.add(fsi::string_key("case.name", "", "case"));
  schema.add(fsi::string_key("case.description", "", ""));
  fsi::fluid::declare_fluid_unsteady_case(schema);
  const auto c = fsi::CaseFile::parse(text, cfg.tag + ".toml", schema);
  const fs::path dir = fs::path("validation_out") / "cylinder_re100" / cfg.tag;
  {
    fsi::io::OutputDir out(dir);
    fsi::fluid::run_fluid_unsteady_case(c, out, false);
  }
  const auto s = shedding(dir / (cfg.tag + "_loads.csv"));
  if (!s) throw std::runtime_error(cfg.tag + ": fewer than kPeriods lift periods: no shedding");
  return *s;
}

// Published [min, max] of a quantity in data/cylinder_re100.csv.
std::pair<double, double> published(const std::string& quantity) {
  std::ifstream in(fsi::testing::source_path("validation/fluid/data/cylinder_re100.csv"));
  std::string line;
  std::getline(in, line);
  double lo = 1e300, hi = -1e300;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    if (line.substr(0, a) != quantity) continue;
    const double v = std::stod(line.substr(a + 1, b - a - 1));
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

// Observed order p of a monotonically converging sequence f1, f2, f3 on grids h1 > h2 > h3
// (bisection on p in [0.2, 6]; NaN if the ratio is outside that range: no monotone convergence).
double observed_order(double f1, double f2, double f3, double h1, double h2, double h3) {
  const double ratio = (f1 - f2) / (f2 - f3);
  const auto model = [&](double p) {
    return (std::pow(h1, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h3, p));
  };
  double lo = 0.2, hi = 6.0;
  if (!(ratio > model(lo) && ratio < model(hi))) return std::nan("");
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (model(mid) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// f₃ + (f₃ − f₂) h₃ᵖ/(h₂ᵖ − h₃ᵖ): the grid-converged estimate from the two finest grids.
double extrapolated(double f2, double f3, double h2, double h3, double p) {
  return f3 + (f3 - f2) * std::pow(h3, p) / (std::pow(h2, p) - std::pow(h3, p));
}

}  // namespace

TEST(CylinderRe100, SheddingAgainstPublishedValuesFromThreeGridsAndTwoTimeSteps) {
  // t = 100 D/U: start-up (shedding from the asymmetric start by t ~ 35) and ~10 periods.
  const std::vector<Config> configs = {{"g64_dt10", 64, 48, 0.01, 0.1, 1000},
                                       {"g64_dt05", 64, 48, 0.01, 0.05, 2000},
                                       {"g96_dt05", 96, 64, 0.0075, 0.05, 2000},
                                       {"g128_dt10", 128, 96, 0.005, 0.1, 1000},
                                       {"g128_dt05", 128, 96, 0.005, 0.05, 2000}};
  std::vector<Shedding> r;
  for (const auto& c : configs) r.push_back(run(c));
  const Shedding &g1 = r[1], &g2 = r[2], &g3 = r[4];  // the grid sequence at dt 0.05
  const double h1 = 1.0 / 64, h2 = 1.0 / 96, h3 = 1.0 / 128;
  struct Estimate {
    double order, value;
  };
  const auto estimate = [&](auto field) {
    const double p = observed_order(field(g1), field(g2), field(g3), h1, h2, h3);
    return Estimate{p, extrapolated(field(g2), field(g3), h2, h3, p)};
  };
  const Estimate st = estimate([](const Shedding& s) { return s.strouhal; });
  const Estimate cd = estimate([](const Shedding& s) { return s.mean_drag; });
  const Estimate cl = estimate([](const Shedding& s) { return s.lift_amplitude; });
  // Monotone convergence at a plausible order: the scheme is second order in space where
  // smooth; the limiter and the grid stretching may lower the observed order, so at least
  // 0.5 (and not above 4: a larger value means the three grids are not in the asymptotic
  // range and the extrapolation is not to be trusted). St and C_D; the C_L amplitude
  // converged non-monotonically when last run (0.3176, 0.3222, 0.3205: the three grids
  // within 1.5 % of each other), so it is compared extrapolated where it converges
  // monotonically and on the finest grid where not.
  for (const auto& [name, e] : {std::pair{"St", st}, std::pair{"C_D", cd}}) {
    EXPECT_TRUE(
        report_at_least(fmt::format("cylinder Re=100 observed order of {}", name), "p", e.order, 0.5));
    EXPECT_TRUE(report_at_most(fmt::format("cylinder Re=100 observed order of {}", name), "p", e.order, 4.0));
  }
  // Strouhal: the band 0.164-0.168 of the published fits at Re 100 (data file: 0.1643-0.1666).
  EXPECT_TRUE(report_at_least("cylinder Re=100 St (grid-converged, dt 0.05)", "St", st.value, 0.164));
  EXPECT_TRUE(report_at_most("cylinder Re=100 St (grid-converged, dt 0.05)", "St", st.value, 0.168));
  // Mean drag and lift amplitude: within the published spread widened by 3% (the 2D
  // computations of the data file differ by 2.5% in C_D and 2% in C_L; 3% more for their
  // own and this extrapolation's discretisation error).
  const auto [cd_lo, cd_hi] = published("mean_drag");
  const auto [cl_lo, cl_hi] = published("lift_amplitude");
  EXPECT_TRUE(report_at_least("cylinder Re=100 mean C_D (grid-converged)", "C_D", cd.value, 0.97 * cd_lo));
  EXPECT_TRUE(report_at_most("cylinder Re=100 mean C_D (grid-converged)", "C_D", cd.value, 1.03 * cd_hi));
  const bool cl_converges = std::isfinite(cl.order) && cl.order >= 0.5 && cl.order <= 4.0;
  const double cl_best = cl_converges ? cl.value : g3.lift_amplitude;
  EXPECT_TRUE(report_at_least("cylinder Re=100 C_L amplitude (extrapolated, else 128 x 96)", "C_L", cl_best,
                              0.97 * cl_lo));
  EXPECT_TRUE(report_at_most("cylinder Re=100 C_L amplitude (extrapolated, else 128 x 96)", "C_L", cl_best,
                             1.03 * cl_hi));
  // Periodic state on the finest run: the last two periods' mean C_D agree to 0.1% (the
  // shedding is established from t ~ 50; by t = 100 the per-period change is ~2e-4 C_D).
  EXPECT_TRUE(report_at_most("cylinder Re=100 periodic (128 x 96, dt 0.05)", "|dC_D| per period",
                             g3.drag_change, 1e-3 * g3.mean_drag));
  // Time step: halving dt changes St on both grids by less than the finest grid's
  // discretisation error in St, so that dt 0.05 does not limit the comparison.
  const double dt_coarse = std::abs(r[1].strouhal - r[0].strouhal);
  const double dt_fine = std::abs(r[4].strouhal - r[3].strouhal);
  const double grid_error = std::abs(st.value - g3.strouhal);
  EXPECT_TRUE(report_at_most("cylinder Re=100 dt change of St (64 x 48) vs grid error", "|dSt|", dt_coarse,
                             grid_error));
  EXPECT_TRUE(report_at_most("cylinder Re=100 dt change of St (128 x 96) vs grid error", "|dSt|", dt_fine,
                             grid_error));
  if (const char* w = std::getenv("FSI_WRITE_TABLES"); w && std::string(w) == "1") {
    std::ofstream md(fsi::testing::source_path("validation/fluid/cylinder_re100_table.md"));
    md << "| grid | dt | St | mean C_D | C_L amplitude | last-period dC_D |\n|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < configs.size(); ++i)
      md << fmt::format("| {} x {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.1e} |\n", configs[i].ni,
                        configs[i].nj, configs[i].dt, r[i].strouhal, r[i].mean_drag, r[i].lift_amplitude,
                        r[i].drag_change);
    md << fmt::format("| extrapolated (p = {:.2f}, {:.2f}, {:.2f}) | 0.05 | {:.4f} | {:.4f} | {:.4f} | |\n",
                      st.order, cd.order, cl.order, st.value, cd.value, cl.value);
  }
}

// The extrapolation helpers on sequences with a known limit and order: f = 1 + c h^p.
TEST(CylinderRe100, RichardsonHelpersRecoverAKnownOrderAndLimit) {
  for (const double p : {0.7, 1.0, 2.0, 3.1}) {
    const double h1 = 1.0 / 64, h2 = 1.0 / 96, h3 = 1.0 / 128;
    const auto f = [&](double h) { return 1.0 - 5.0 * std::pow(h, p); };
    const double q = observed_order(f(h1), f(h2), f(h3), h1, h2, h3);
    // bisection to 100 halvings and exact data: rounding only (differences of O(1e-4) values)
    EXPECT_NEAR(q, p, 1e-9);
    EXPECT_NEAR(extrapolated(f(h2), f(h3), h2, h3, q), 1.0, 1e-12);
  }
  // not monotone: no order
  EXPECT_TRUE(std::isnan(observed_order(1.0, 1.1, 1.05, 1.0 / 64, 1.0 / 96, 1.0 / 128)));
}
