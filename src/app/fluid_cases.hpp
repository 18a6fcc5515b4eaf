#pragma once
// Case types of the fluid floor, wired to `fsi run` (see case_registry.cpp).
#include "app/case_registry.hpp"

namespace fsi::app {
/// "fluid_steady": steady preconditioned Navier-Stokes on a structured grid (fluid/fluid_case).
CaseType fluid_steady_case_type();
/// "fluid_unsteady": BDF2 dual time stepping on fixed/moving grids (fluid/unsteady_case).
CaseType fluid_unsteady_case_type();
}  // namespace fsi::app
