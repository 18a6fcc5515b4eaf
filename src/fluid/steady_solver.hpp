#pragma once
// Steady solver: pseudo-time marching of V Γ dQ/dτ = −R(Q) to R = 0 (seed eq. 1
// without the physical-time term; seed §2.1) with local time steps and either
// AF-ADI (adi.hpp) or explicit multistage RK (explicit_rk.hpp). Keeps the residual
// history, detects a diverging run (non-finite residual or inadmissible state),
// restores the last good state and reports block and cell.

#include <functional>
#include <string>
#include <vector>

#include "fluid/boundary_conditions.hpp"
#include "fluid/diagonal_adi.hpp"
#include "fluid/residual.hpp"

namespace fsi::fluid {

enum class PseudoTimeScheme { adi, rk };

struct SteadyOptions {
  PseudoTimeScheme scheme = PseudoTimeScheme::adi;
  AdiForm adi_form = AdiForm::block;  ///< factors of the ADI scheme (adi.hpp, diagonal_adi.hpp)
  double cfl = 20.0;                  ///< final CFL
  double cfl_start = 1.0;             ///< first CFL (geometric ramp)
  int cfl_ramp = 50;                  ///< iterations of the ramp (0: none)
  int rk_stages = 4;
  int max_iterations = 2000;
  /// Converged when the continuity residual (L2 of R/V) has dropped by this factor
  /// from the first iteration, or is below `absolute_tolerance`.
  double residual_drop = 1e-10;
  double absolute_tolerance = 0.0;
  /// Called with the last good state (ghosts filled) and the failing cell before a
  /// NumericalError is thrown (e.g. to write it out).
  std::function<void(const FlowField&, const CellLocation&, int iteration)> on_failure;
  std::string label = "steady";  ///< progress label
};

struct SteadyResult {
  int iterations = 0;  ///< pseudo-time iterations done
  bool converged = false;
  std::vector<Vec5> history;  ///< L2 of R/V per equation, one entry per iteration (before the update)
  double drop = 1.0;          ///< last continuity residual / first
  double seconds = 0.0;
};

/// Validates the options (InputError naming the field and the allowed range).
void validate(const SteadyOptions& options);

/// Marches q (initial guess; real cells) to the steady state. On return q has its
/// ghosts filled and `r` (optional) the final residual. Throws NumericalError on
/// divergence, naming iteration, block and cell; q then holds the last good state.
SteadyResult solve_steady(const BoundaryConditions& bcs, Residual& residual, FlowField& q,
                          const SteadyOptions& options);

}  // namespace fsi::fluid
