// Dry plunge response of the Heathcote plates against the frequency-domain
// solution of the same linearised structure.
//
// The sweep (test_heathcote_dry, cases/heathcote/*.toml) integrates the nonlinear
// co-rotational shell in the moving support frame with HHT-α (seed eqs. 22-26) and
// fits the first harmonic of the tip over the last periods. For a small plunge
// amplitude the steady state is that of the linear system about the undeformed
// plate,
//   M q̈ + C q̇ + K q + ℓ sin ωt = 0,   C = a0 M (mass-proportional Rayleigh),
// where ℓ sin ωt is the moving-frame inertial load M a_m of the plunge
// acceleration a_m = −ω² z0 sin ωt e_z (taken from the problem itself at q = X,
// q̇ = q̈ = 0, t = T/4). With q = Im(Q e^{iωt}):
//   (K − ω² M + iω C) Q = −ℓ,   z_tip = Im((z0 + Q_tip) e^{iωt}),
// so the amplitude ratio is |z0 + Q_tip| / z0 and the phase lag −arg(z0 + Q_tip).
// The reference is a direct complex sparse solve (no modal truncation, no time
// stepping): it shares K and M with the run (both verified elsewhere against
// finite differences and Leissa's plate frequencies) and nothing else — the time
// integrator, the moving-frame load at every step, the transient decay and the
// harmonic fit are what is checked.
//
// 1. Order: on a coarse plate (4 × 12 × 2 triangles, small amplitude, a0 = 10/s so
//    that the start-up transient dies out within the run), the complex tip response
//    converges to the frequency-domain one at order 2 in Δt (HHT-α is second order;
//    a steady forced response of a linear time-invariant scheme is a pure discrete
//    harmonic, so the fit adds no error).
// 2. Settling of the shipped case settings: with the case files' own damping,
//    periods and steps per period, at the highest kG (closest to the first mode,
//    slowest to settle relative to the forcing period), the fitted response is the
//    steady one to within the bound below.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/SparseLU>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "case_text.hpp"
#include "core/case_file.hpp"
#include "io/output_dir.hpp"
#include "structure/base_motion.hpp"
#include "structure/dynamic_case.hpp"
#include "structure/shell_dynamics.hpp"
#include "structure/shell_model.hpp"
#include "structure/shell_section.hpp"
#include "structure/static_case.hpp"
#include "support/report.hpp"

using namespace fsi;
using namespace fsi::structure;
using fsi::testing::get_value;
using fsi::testing::read_text;
using fsi::testing::set_value;

namespace {

constexpr double kSmallAmplitude = 1.0e-5;  // m: tip deflection ~1e-4 of the span, geometrically linear

struct Response {
  std::complex<double> tip;  // (z0 + Q_tip) / z0: amplitude ratio and phase (lag = −arg)
  double frequency_hz = 0.0;
};

// Frequency-domain tip response of the case's plate at reduced frequency kG.
Response frequency_domain(const CaseFile& c, double kg) {
  auto section = std::make_shared<IsotropicSection>(c.real("material.E"), c.real("material.nu"),
                                                    c.real("material.thickness"), c.real("material.density"));
  ShellModel model(build_case_mesh(c), section);
  for (int nd : model.nodes_of_group("ymin"))
    for (int d = 0; d < 6; ++d) model.fix(nd, d);
  model.finalize();
  const double f = kg * c.real("motion.U") / (std::numbers::pi * c.real("motion.chord"));
  const double w = 2.0 * std::numbers::pi * f, z0 = c.real("motion.amplitude");
  BaseMotionParameters bp;
  bp.type = "plunge";
  bp.amplitude = z0;
  bp.omega = w;
  std::shared_ptr<const BaseMotion> motion = make_base_motion(bp);
  ShellDynamics problem(model, motion);  // moving frame, consistent CR inertia (the case's settings)
  const VecX q0 = problem.reference_configuration();
  const VecX zero = VecX::Zero(problem.num_unknowns());
  DynamicEvaluation ev;
  problem.evaluate(q0, zero, zero, 0.25 / f, true, ev);  // ℓ = M a_m at sin ωt = 1
  const VecX& load = ev.inertia_force;
  const double a0 = c.real("time.rayleigh_mass");
  using Complex = std::complex<double>;
  const Eigen::SparseMatrix<Complex> a =
      ev.stiffness.cast<Complex>() + Complex(-w * w, w * a0) * ev.mass.cast<Complex>();
  Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu(a);
  EXPECT_EQ(lu.info(), Eigen::Success);
  const Eigen::VectorXcd q = lu.solve(-load.cast<Complex>());
  Complex tip = 0.0;
  const auto tip_nodes = model.nodes_of_group("ymax");
  for (int nd : tip_nodes) tip += q[model.equation(nd, 2)];
  tip /= static_cast<double>(tip_nodes.size());
  return {(z0 + tip) / z0, f};
}

// Time-domain tip response of the case (first-harmonic fit of the sweep CSV).
Response time_domain(const CaseFile& c, const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("fsi_plunge_fr_" + tag);
  io::OutputDir out(dir);
  const auto r = run_dynamic_case(c, out, false);
  out.commit();
  EXPECT_EQ(r.amplitude_ratio.size(), 1u);
  if (r.amplitude_ratio.empty()) return {};
  const double lag = r.phase_lag_deg[0] * std::numbers::pi / 180.0;
  return {std::polar(r.amplitude_ratio[0], -lag), 0.0};
}

CaseFile coarse_case(const std::string& plate, double kg, int steps_per_period, double periods,
                     double rayleigh_mass) {
  const std::string file = fsi::testing::source_path("cases/heathcote/" + plate + "_plate.toml");
  std::string text = read_text(file);
  set_value(text, "mesh", "nx", "4");
  set_value(text, "mesh", "ny", "12");
  set_value(text, "motion", "amplitude", fmt::format("{}", kSmallAmplitude));
  set_value(text, "motion", "kG_list", fmt::format("[{}]", kg));
  set_value(text, "time", "periods", fmt::format("{}", periods));
  set_value(text, "time", "steps_per_period", fmt::format("{}", steps_per_period));
  set_value(text, "time", "rayleigh_mass", fmt::format("{}", rayleigh_mass));
  set_value(text, "modal", "num_modes", "0");
  return CaseFile::parse(text, file, fsi::testing::shell_dynamic_schema(),
                         std::filesystem::path(file).parent_path());
}

}  // namespace

// HHT-α time integration of the plunging plate → frequency-domain steady state at
// order 2 in Δt, at a kG well below the first mode and at the highest kG of the sweep.
TEST(PlungeFrequencyResponse, TimeIntegrationConvergesAtOrderTwo) {
  for (const double kg : {1.82, 4.8}) {
    const std::array<int, 3> steps = {16, 32, 64};
    // a0 = 10/s: every mode's transient decays like exp(−a0 t/2) (mass-proportional
    // damping), i.e. by exp(−5 · 16/f) ≥ 2.5e7 over 16 periods at f ≤ 4.6 Hz: far
    // below the smallest time-step error measured here (~1e-4).
    const double periods = 16, a0 = 10.0;
    const Response ref = frequency_domain(coarse_case("flexible", kg, steps[0], periods, a0), kg);
    std::array<double, 3> err{};
    for (std::size_t l = 0; l < steps.size(); ++l) {
      const Response r = time_domain(coarse_case("flexible", kg, steps[l], periods, a0),
                                     fmt::format("kG{}_{}", kg, steps[l]));
      err[l] = std::abs(r.tip - ref.tip) / std::abs(ref.tip);
      std::printf(
          "kG %.2f (f %.3f Hz), %d steps/period: ratio %.6f (ref %.6f), lag %.4f deg (ref %.4f), "
          "rel. error %.3e\n",
          kg, ref.frequency_hz, steps[l], std::abs(r.tip), std::abs(ref.tip),
          -std::arg(r.tip) * 180 / std::numbers::pi, -std::arg(ref.tip) * 180 / std::numbers::pi, err[l]);
    }
    for (std::size_t l = 1; l < steps.size(); ++l) {
      const double order = std::log2(err[l - 1] / err[l]);
      // HHT-α is second order; 1.8 leaves room for the pre-asymptotic coarse level.
      EXPECT_TRUE(fsi::testing::report_at_least(
          fmt::format("plunge response vs frequency domain, kG {}, {}->{} steps/period", kg, steps[l - 1],
                      steps[l]),
          "observed order in dt", order, 1.8));
    }
    // 64 steps per period: (ωΔt)² = (2π/64)² ≈ 1e-2 times the phase-error constant of
    // the scheme (~1/12 for the trapezoidal family) amplified by the resonance factor
    // ≲ 3 at kG 4.8: ~3e-3; bound 5e-3.
    EXPECT_TRUE(fsi::testing::report_at_most(
        fmt::format("plunge response vs frequency domain, kG {}, 64 steps/period", kg),
        "|z_tip - z_tip,ref| / |z_tip,ref| (complex)", err[2], 5e-3));
  }
}

// The shipped sweep settings (damping, periods, steps per period) at the highest kG:
// the fitted tip response is the steady one. Bound 1%: the time-step error at 40
// steps per period (the order test above: ≲ 0.5% at kG 4.8) plus what is left of
// the start-up transient after the run.
TEST(PlungeFrequencyResponse, CaseSettingsReachTheSteadyResponse) {
  for (const std::string plate : {"flexible", "highly_flexible"}) {
    const std::string text = read_text(fsi::testing::source_path("cases/heathcote/" + plate + "_plate.toml"));
    const double kg = 4.8;
    const int steps = static_cast<int>(get_value(text, "time", "steps_per_period"));
    const double periods = get_value(text, "time", "periods"), a0 = get_value(text, "time", "rayleigh_mass");
    const CaseFile c = coarse_case(plate, kg, steps, periods, a0);
    const Response ref = frequency_domain(c, kg);
    const Response r = time_domain(c, plate + "_settle");
    const double err = std::abs(r.tip - ref.tip) / std::abs(ref.tip);
    std::printf("%s kG %.1f: ratio %.5f (steady %.5f), lag %.3f deg (steady %.3f), rel. error %.2e\n",
                plate.c_str(), kg, std::abs(r.tip), std::abs(ref.tip),
                -std::arg(r.tip) * 180 / std::numbers::pi, -std::arg(ref.tip) * 180 / std::numbers::pi, err);
    EXPECT_TRUE(fsi::testing::report_at_most(
        fmt::format("Heathcote {} case settings, kG {}: fitted vs steady response", plate, kg),
        "|z_tip - z_tip,steady| / |z_tip,steady| (complex)", err, 0.01));
  }
}
