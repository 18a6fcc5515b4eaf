#include "structure/base_excitation.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace fsi::structure {

std::complex<double> base_excitation_transmissibility(double r, double zeta, double participation) {
  const std::complex<double> denominator(1.0 - r * r, 2.0 * zeta * r);
  return 1.0 + participation * r * r / denominator;
}

ModalEstimate modal_estimate_from_transmissibility(std::complex<double> h, double participation) {
  if (!std::isfinite(participation) || !(participation > 0.0))
    throw InputError(
        fmt::format("modal estimate: participation factor {} must be finite and > 0", participation));
  if (!std::isfinite(h.real()) || !std::isfinite(h.imag()))
    throw InputError(
        fmt::format("modal estimate: transmissibility ({}, {}) is not finite", h.real(), h.imag()));
  ModalEstimate e;
  const std::complex<double> g = (h - 1.0) / participation;
  if (g.real() == 0.0) return e;  // H − 1 purely imaginary (or 0): no finite r in the model
  const double m = std::norm(g) / g.real();
  if (!(m > 0.0) && !(m < -1.0)) return e;  // r² = m/(1 + m) would be ≤ 0
  const double r2 = m / (1.0 + m);
  const double r = std::sqrt(r2);
  const double zeta = -g.imag() * (1.0 - r2) / (2.0 * r * g.real());
  if (!std::isfinite(zeta) || zeta < 0.0) return e;  // the response leads: not a passive mode
  e.valid = true;
  e.frequency_ratio = r;
  e.damping_ratio = zeta;
  return e;
}

}  // namespace fsi::structure
