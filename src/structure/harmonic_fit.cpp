#include "structure/harmonic_fit.hpp"

#include <Eigen/Core>
#include <Eigen/QR>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace fsi::structure {

std::array<double, 3> first_harmonic(const std::vector<double>& t, const std::vector<double>& z,
                                     double omega) {
  const std::size_t n = t.size();
  if (n < 3 || z.size() != n)
    throw NumericalError("first harmonic fit: needs at least 3 samples (times and values of equal count)");
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = std::cos(omega * t[i]);
    a(i, 2) = std::sin(omega * t[i]);
    b[i] = z[i];
  }
  if (!a.allFinite() || !b.allFinite()) throw NumericalError("first harmonic fit: non-finite samples");
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  // z = C + A cos + B sin = C + a sin(ωt + φ), a cos φ = B, a sin φ = A.
  return {std::hypot(x[1], x[2]), std::atan2(x[1], x[2]), x[0]};
}

double phase_lag_deg(double phase_reference, double phase_response) {
  const double lag = (phase_reference - phase_response) * 180.0 / std::numbers::pi;
  double w = std::fmod(lag + 180.0, 360.0);
  if (w < 0.0) w += 360.0;
  return w - 180.0;  // [−180, 180)
}

}  // namespace fsi::structure
