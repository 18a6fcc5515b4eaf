#include "coupling/dimensional_fluid.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace fsi::coupling {

void FluidUnits::validate() const {
  const auto check = [](double v, const char* name, const char* unit) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(fmt::format("fluid units: {} = {} {} must be finite and > 0", name, v, unit));
  };
  check(density, "density", "kg/m^3");
  check(speed, "speed", "m/s");
  check(length, "length", "m per grid unit");
}

DimensionalFluid::DimensionalFluid(CouplingParticipant& nondimensional, const FluidUnits& units)
    : fluid_(nondimensional), units_(units) {
  units_.validate();
}

VecX DimensionalFluid::displacement_to_grid(const VecX& si) const {
  if (si.size() % 6 != 0)
    throw InputError(fmt::format("dimensional fluid: {} interface values (need 6 per node)", si.size()));
  VecX out = si;
  for (Eigen::Index a = 0; a < si.size(); a += 6) out.segment<3>(a) /= units_.length;  // θ unchanged
  return out;
}

VecX DimensionalFluid::loads_to_si(const VecX& nd) const {
  if (nd.size() % 6 != 0)
    throw InputError(fmt::format("dimensional fluid: {} load values (need 6 per node)", nd.size()));
  VecX out(nd.size());
  for (Eigen::Index a = 0; a < nd.size(); a += 6) {
    out.segment<3>(a) = units_.force() * nd.segment<3>(a);
    out.segment<3>(a + 3) = units_.moment() * nd.segment<3>(a + 3);
  }
  return out;
}

VecX DimensionalFluid::solve(const VecX& displacement) {
  return loads_to_si(fluid_.solve(displacement_to_grid(displacement)));
}

}  // namespace fsi::coupling
