// Single-mode base-excitation estimate (structure/base_excitation): the participation
// factor of the uniform cantilever from its analytic mode shape, the exact inversion of
// the model, and the whole chain on a response the estimate did not produce — an SDOF
// oscillator integrated in time and fitted by first_harmonic/phase_lag_deg, as the
// coupled case does with its tip history.
#include "structure/base_excitation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "structure/harmonic_fit.hpp"
#include "support/csv_table.hpp"
#include "support/report.hpp"

using namespace fsi::structure;

TEST(BaseExcitation, UniformCantileverParticipationFromTheModeShape) {
  // φ(x) = cosh βx − cos βx − σ (sinh βx − sin βx), β L = 1.8751041, σ = (cosh βL + cos βL)/(sinh βL + sin
  // βL).
  const double bl = 1.87510407, sigma = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
  const auto phi = [&](double x) {
    return std::cosh(bl * x) - std::cos(bl * x) - sigma * (std::sinh(bl * x) - std::sin(bl * x));
  };
  const int n = 2000;  // Simpson: error ~ h⁴ φ'''' ≈ 1e-13
  double s1 = 0, s2 = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = static_cast<double>(i) / n, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s1 += w * phi(x);
    s2 += w * phi(x) * phi(x);
  }
  const double tip = phi(1.0);
  const double gamma = (s1 / tip) / (s2 / (tip * tip));  // the h/3 factors cancel
  // The constant carries 4 significant digits: |Γ − 1.566| ≤ 5e-4.
  EXPECT_TRUE(fsi::testing::report_at_most("uniform cantilever participation", "|Gamma - 1.566|",
                                           std::abs(gamma - kUniformCantileverParticipation), 5e-4));
}

TEST(BaseExcitation, InversionRecoversFrequencyRatioAndDamping) {
  double worst = 0;
  for (double r : {0.2, 0.6, 0.95, 1.3, 2.5})
    for (double zeta : {0.02, 0.1, 0.4}) {
      const auto h = base_excitation_transmissibility(r, zeta, 1.566);
      const ModalEstimate e = modal_estimate_from_transmissibility(h, 1.566);
      ASSERT_TRUE(e.valid) << r << " " << zeta;
      worst = std::max({worst, std::abs(e.frequency_ratio - r) / r, std::abs(e.damping_ratio - zeta) / zeta});
    }
  // Closed-form inversion of a rational map: a few roundings of O(1) numbers (the
  // smallest Re G, at r = 0.2, costs ~10 ulp).
  EXPECT_TRUE(fsi::testing::report_at_most("base excitation inversion", "max rel. error", worst, 1e-12));
  EXPECT_FALSE(modal_estimate_from_transmissibility({1.0, 0.0}, 1.566).valid);  // no response: no mode
  EXPECT_FALSE(modal_estimate_from_transmissibility({1.1, 0.2}, 1.566).valid);  // tip leads: active
  EXPECT_THROW(modal_estimate_from_transmissibility({1.1, -0.1}, 0.0), fsi::InputError);
  EXPECT_THROW(modal_estimate_from_transmissibility({std::nan(""), 0.0}, 1.5), fsi::InputError);
}

// q̈ + 2ζω_n q̇ + ω_n² q = −Γ z̈_r, z_r = Z sin ωt, integrated by RK4 (h = T/400) for 40
// periods (the transient e^{−ζω_n t} has decayed below 1e-9), tip z_r + q fitted over
// the last period.
TEST(BaseExcitation, TimeIntegratedOscillatorThroughTheHarmonicFit) {
  const double omega = 2.0 * std::numbers::pi * 1.738, z0 = 0.0175, gamma = 1.566;
  for (const auto& [r, zeta] : {std::pair{0.6, 0.15}, std::pair{1.4, 0.25}}) {
    const double wn = omega / r, period = 2.0 * std::numbers::pi / omega, h = period / 400.0;
    const auto accel = [&](double t, double q, double v) {
      return gamma * omega * omega * z0 * std::sin(omega * t) - 2.0 * zeta * wn * v - wn * wn * q;
    };
    double q = 0, v = 0, t = 0;
    std::vector<double> ts, root, tip;
    for (int step = 0; step < 40 * 400; ++step) {
      const double k1q = v, k1v = accel(t, q, v);
      const double k2q = v + 0.5 * h * k1v, k2v = accel(t + 0.5 * h, q + 0.5 * h * k1q, v + 0.5 * h * k1v);
      const double k3q = v + 0.5 * h * k2v, k3v = accel(t + 0.5 * h, q + 0.5 * h * k2q, v + 0.5 * h * k2v);
      const double k4q = v + h * k3v, k4v = accel(t + h, q + h * k3q, v + h * k3v);
      q += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += h;
      if (step >= 39 * 400) {
        ts.push_back(t);
        root.push_back(z0 * std::sin(omega * t));
        tip.push_back(z0 * std::sin(omega * t) + q);
      }
    }
    const auto fr = first_harmonic(ts, root, omega), ft = first_harmonic(ts, tip, omega);
    const double lag = phase_lag_deg(fr[1], ft[1]) * std::numbers::pi / 180.0;
    const ModalEstimate e = modal_estimate_from_transmissibility(std::polar(ft[0] / fr[0], -lag), gamma);
    ASSERT_TRUE(e.valid);
    // RK4 at 400 steps per period (and ≥ 100 per natural period): relative error ~ (ωh)⁴ ≈ 6e-8.
    EXPECT_TRUE(fsi::testing::report_at_most("SDOF response -> frequency ratio", "rel. error",
                                             std::abs(e.frequency_ratio - r) / r, 1e-6));
    EXPECT_TRUE(fsi::testing::report_at_most("SDOF response -> damping ratio", "rel. error",
                                             std::abs(e.damping_ratio - zeta) / zeta, 1e-6));
  }
}

// The shell's own dry response (validation/heathcote/results: the shell_dynamic sweep
// of cases/heathcote/*_plate.toml and the shell_modal frequencies, two independent
// solver paths) through the estimate: the modal first-bending frequency and the case's
// mass-proportional damping ζ = α/(2ω₁) (rayleigh_mass α = 2 s⁻¹) come back. Model
// error: the 936-triangle plate is not a uniform Euler-Bernoulli beam (Γ = 1.566 is the
// beam's; Poisson coupling, chordwise plate modes), measured 0.3-0.9 % in f and ~2 % in ζ
// for kG ≤ 2.8 (beyond, the second mode at 41 Hz starts to contribute): bounds 1.5 % and 5 %.
TEST(BaseExcitation, DryPlateSweepGivesTheModalFrequencyAndDamping) {
  for (const char* wing : {"flexible", "highly_flexible"}) {
    std::vector<std::string> hs, hf;
    const std::string dir = fsi::testing::source_path("validation/heathcote/results/");
    const auto sweep = fsi::testing::read_csv(dir + wing + "_sweep.csv", hs);
    const auto modes = fsi::testing::read_csv(dir + wing + "_frequencies.csv", hf);
    ASSERT_FALSE(sweep.empty());
    ASSERT_FALSE(modes.empty());
    ASSERT_EQ(hs[3], "tip_amplitude_ratio");
    ASSERT_EQ(hs[4], "tip_phase_lag_deg");
    const double f1 = modes[0][2], zeta1 = 2.0 / (2.0 * modes[0][1]);
    for (const auto& row : sweep) {
      if (row[0] > 2.8) continue;
      const auto h = std::polar(row[3], -row[4] * std::numbers::pi / 180.0);
      const ModalEstimate e = modal_estimate_from_transmissibility(h, kUniformCantileverParticipation);
      ASSERT_TRUE(e.valid) << wing << " kG " << row[0];
      EXPECT_TRUE(fsi::testing::report_at_most(std::string(wing) + " dry: estimated f_1 vs modal",
                                               "rel. error", std::abs(row[1] / e.frequency_ratio - f1) / f1,
                                               0.015));
      EXPECT_TRUE(fsi::testing::report_at_most(std::string(wing) + " dry: estimated zeta vs alpha/(2 w_1)",
                                               "rel. error", std::abs(e.damping_ratio - zeta1) / zeta1,
                                               0.05));
    }
  }
}
