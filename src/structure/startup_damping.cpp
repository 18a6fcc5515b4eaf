#include "structure/startup_damping.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace fsi::structure {

void StartupDamping::validate() const {
  const auto bad = [](double x) { return !(x >= 0.0) || !std::isfinite(x); };
  if (bad(ratio))
    throw InputError(fmt::format("start-up damping: the ratio must be finite and >= 0 (got {})", ratio));
  if (bad(hold) || bad(ramp))
    throw InputError(fmt::format(
        "start-up damping: hold and ramp times must be finite and >= 0 (got {} s, {} s)", hold, ramp));
  if (bad(frequency_hz) || (ratio > 0.0 && !(frequency_hz > 0.0)))
    throw InputError(fmt::format(
        "start-up damping: the reference frequency must be finite and > 0 when the ratio is > 0 (got {} Hz)",
        frequency_hz));
}

double StartupDamping::factor(double t) const {
  if (t <= hold) return 1.0;
  if (t >= hold + ramp) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (t - hold) / ramp));
}

double StartupDamping::mass_coefficient(double t) const {
  if (!active()) return 0.0;
  return 4.0 * std::numbers::pi * ratio * frequency_hz * factor(t);
}

}  // namespace fsi::structure
