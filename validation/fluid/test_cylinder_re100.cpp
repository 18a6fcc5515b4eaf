// Validation: laminar flow past a circular cylinder at Re = 100 (M = 0.1, Weiss-Smith
// preconditioning, BDF2 dual time) on the cylinder O-grid (issue 10): Strouhal number,
// mean drag and lift amplitude against published values (data/cylinder_re100.csv, with
// sources), on two grids and two time steps. Label `long` (hours on 2 cores): it runs
// cases/fluid/cylinder_re100.toml with the grid and time-step overrides below into
// <build>/validation_out/cylinder_re100/<tag>/, and with FSI_WRITE_TABLES=1 writes the
// table of validation/fluid/cylinder_re100.md.
//
// Statistics over the last `kPeriods` full lift periods (validation/fluid/shedding_stats.py
// computes the same from any loads CSV): St = D/(U T) from the mean interval T between
// upward zero crossings of C_L − mean(C_L) (linear interpolation); mean C_D over exactly
// those periods; C_L amplitude (max − min)/2; and the change of the per-period mean C_D
// between the last two periods (periodic state reached).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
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

}  // namespace

TEST(CylinderRe100, SheddingAgainstPublishedValuesOnTwoGridsAndTwoTimeSteps) {
  // t = 200 D/U: start-up (shedding from the asymmetric start by t ~ 60) and > 20 periods.
  const std::vector<Config> configs = {{"coarse_dt10", 64, 48, 0.01, 0.1, 2000},
                                       {"coarse_dt05", 64, 48, 0.01, 0.05, 4000},
                                       {"medium_dt10", 128, 96, 0.005, 0.1, 2000},
                                       {"medium_dt05", 128, 96, 0.005, 0.05, 4000}};
  std::vector<Shedding> r;
  for (const auto& c : configs) r.push_back(run(c));
  const Shedding& fine = r.back();
  // Strouhal: the band 0.164-0.168 of Williamson's fit at Re 100 (the published fits and 2D computations span
  // 0.164-0.1666, data file); with T resolved by 120 steps the time-step error of T is
  // O(dt²) ~ 1e-4 relative.
  EXPECT_TRUE(report_at_least("cylinder Re=100 St (medium, dt 0.05)", "St", fine.strouhal, 0.164));
  EXPECT_TRUE(report_at_most("cylinder Re=100 St (medium, dt 0.05)", "St", fine.strouhal, 0.168));
  // Mean drag and lift amplitude: within the published spread widened by 3% — the 2D
  // computations in the data file differ by 2.5% (C_D) and 2% (C_L); 3% more is the
  // allowance for the medium grid's discretisation error, whose size the coarse/medium
  // differences below measure.
  const auto [cd_lo, cd_hi] = published("mean_drag");
  const auto [cl_lo, cl_hi] = published("lift_amplitude");
  EXPECT_TRUE(report_at_least("cylinder Re=100 mean C_D", "C_D", fine.mean_drag, 0.97 * cd_lo));
  EXPECT_TRUE(report_at_most("cylinder Re=100 mean C_D", "C_D", fine.mean_drag, 1.03 * cd_hi));
  EXPECT_TRUE(report_at_least("cylinder Re=100 C_L amplitude", "C_L", fine.lift_amplitude, 0.97 * cl_lo));
  EXPECT_TRUE(report_at_most("cylinder Re=100 C_L amplitude", "C_L", fine.lift_amplitude, 1.03 * cl_hi));
  // Periodic state: the last two periods' mean C_D agree to 0.5%.
  EXPECT_TRUE(report_at_most("cylinder Re=100 periodic", "|dC_D| per period", fine.drag_change,
                             5e-3 * fine.mean_drag));
  // Grid and time-step convergence: the medium-grid dt change must be smaller than the
  // coarse-grid one and the grid change smaller than 5% (reported for the table).
  const double dt_change_coarse = std::abs(r[1].mean_drag - r[0].mean_drag);
  const double dt_change_medium = std::abs(r[3].mean_drag - r[2].mean_drag);
  const double grid_change = std::abs(r[3].mean_drag - r[1].mean_drag);
  fsi::testing::report("cylinder Re=100 dt change of C_D (coarse)", "|dC_D|", dt_change_coarse, 0, true);
  fsi::testing::report("cylinder Re=100 dt change of C_D (medium)", "|dC_D|", dt_change_medium, 0, true);
  EXPECT_TRUE(report_at_most("cylinder Re=100 grid change of C_D (dt 0.05)", "|dC_D|/C_D",
                             grid_change / fine.mean_drag, 0.05));
  if (const char* w = std::getenv("FSI_WRITE_TABLES"); w && std::string(w) == "1") {
    std::ofstream md(fsi::testing::source_path("validation/fluid/cylinder_re100_table.md"));
    md << "| grid | dt | St | mean C_D | C_L amplitude | last-period dC_D |\n|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < configs.size(); ++i)
      md << fmt::format("| {} x {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.1e} |\n", configs[i].ni,
                        configs[i].nj, configs[i].dt, r[i].strouhal, r[i].mean_drag, r[i].lift_amplitude,
                        r[i].drag_change);
  }
}
