#pragma once
// First-harmonic response of a periodic signal (least squares), for the tip
// amplitude ratio and phase lag of a flapping/plunging wing: over samples z(t_i),
// fit z(t) ≈ C + A cos ωt + B sin ωt; then z = C + a sin(ωt + φ) with
// a = √(A² + B²), φ = atan2(A, B).

#include <array>
#include <vector>

namespace fsi::structure {

/// First-harmonic least-squares fit of samples z(t_i) at angular frequency ω:
/// z ≈ c + a sin(ωt + φ). Returns {a, φ, c}. Throws NumericalError with fewer than
/// 3 samples, sizes that differ, or non-finite samples.
std::array<double, 3> first_harmonic(const std::vector<double>& t, const std::vector<double>& z,
                                     double omega);

/// Phase lag φ_ref − φ of a response behind a reference, in degrees wrapped to
/// [−180, 180) (positive: the response lags).
double phase_lag_deg(double phase_reference, double phase_response);

}  // namespace fsi::structure
