#pragma once
// Case types of the coupling floor, wired to `fsi run` (see case_registry.cpp).
#include "app/case_registry.hpp"

namespace fsi::app {
/// "fsi_plunge": the implicitly coupled flexible wing in plunge (coupling/plunge_case).
CaseType fsi_plunge_case_type();
}  // namespace fsi::app
