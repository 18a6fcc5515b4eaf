#pragma once
// The "fluid_unsteady" case: time-accurate preconditioned Navier-Stokes flow by
// BDF2 dual time stepping (seed §2.1; dual_time.hpp) on a fixed, rigidly moving or
// deforming grid (grid_motion.hpp), with surface-load histories (surface_loads.hpp).
// Keys: [flow], [grid], [[bc]] and the spatial [numerics] of fluid_case_input.hpp, and
//   [time]   dt | steps_per_period (of motion.frequency); steps | periods
//   [inner]  max_iterations, relative_tolerance, absolute_tolerance, rounding_floor, cfl,
//            cfl_start, cfl_ramp, bdf1_first_step, fail_on_unconverged, solver = adi |
//            newton_krylov, krylov_vectors, krylov_tolerance, coarse_correction, line_search,
//            pseudo_time_length
//   [motion] type = none | plunge | pitch | deformation; amplitude, frequency, phase,
//            direction, pivot, axis (plunge z0 sin(2πft + φ) along direction; pitch
//            α0 sin(2πft + φ) about axis through pivot; deformation: the analytic
//            bubble x = X + A L sin(2πft + φ) sin(πξ) sin(πη) e_dir, ξ, η the reference
//            position scaled to the grid's x and y extent, L the smaller extent — it
//            leaves the bounding box fixed, for tests of deforming grids)
//   [loads]  patches, moment_point, reference_area, reference_length, lift_direction
//   [initial] lift_velocity (initial state u_inf + value |u_inf| e_lift: an asymmetric start)
//   [output] vtk, vtk_every, checkpoint_every, cp_stations (span stations y of chordwise
//            C_p CSV files <name>_cp_<step>.csv written with the flow: surface_pressure.hpp)
// Outputs: <name>.pvd with <name>_<step>.vtm (flow as fluid_steady), <name>_steps.csv
// (per step: inner iterations, convergence, largest residual drop last/first over the
// equations above inner.absolute_tolerance, and the final L2 of R*/V per equation),
// <name>_loads.csv (force, moment, power and coefficients of the [loads] patches),
// a progress line with ETA (core/progress).
//
// Checkpoint/restart: every output.checkpoint_every steps and at the end, the committed
// state (Q^n, Q^{n−1} with their ghost cells, real nodes at n and n−1, step, time) and
// the history rows go atomically to OUTDIR/<name>.checkpoint (io/checkpoint: header,
// fingerprint, checksums, bounded reads), written directly (not staged). `fsi run CASE
// --restart -o OUTDIR` continues from it, bit for bit the uninterrupted run (same
// thread count). The fingerprint hashes everything the solution depends on (flow,
// grid nodes, numerics, time step, inner controls, motion), not the step count or the
// output keys; a file of another case, another format version, a truncated or a
// corrupt file are distinct InputErrors (exit 2).

#include <string>

#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "io/output_dir.hpp"

namespace fsi::fluid {

void declare_fluid_unsteady_case(CaseSchema& schema);

struct UnsteadyCaseSummary {
  int steps = 0;        ///< committed steps at the end
  double time = 0.0;    ///< t at the end
  int unconverged = 0;  ///< steps whose inner iterations did not converge
  int total_inner = 0;  ///< inner iterations of the steps run here
};

/// Runs a validated fluid_unsteady case (restart: continue from OUTDIR/<name>.checkpoint).
/// InputError before any output for bad input; NumericalError (exit 3) for a diverging
/// step or a motion that inverts a cell (naming block, cell and step).
UnsteadyCaseSummary run_fluid_unsteady_case(const CaseFile& c, io::OutputDir& out, bool restart);

}  // namespace fsi::fluid
