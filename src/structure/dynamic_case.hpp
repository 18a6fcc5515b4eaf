#pragma once
// The `shell_dynamic` and `shell_modal` case types.
//
// shell_dynamic: HHT-α integration (hht.hpp) of the nonlinear shell
// (shell_dynamics.hpp) under a prescribed support motion [motion] (plunge, flap: refused for now,
// or none; frequency in Hz, or a reduced frequency kG = π f c / U with U and the
// chord), with tip/named-point histories (CSV), a VTK series (.pvd) and a
// checkpoint every N steps. `motion.kG_list` turns the case into a sweep: one run
// per kG, <name>_kG<i>_history.csv each and <name>_sweep.csv with, per kG, the
// tip amplitude ratio and phase lag (definition below) — and [modal] num_modes > 0
// first writes the in-vacuo natural frequencies (<name>_frequencies.csv).
//
// External loads: the shell_static [[load]] tables (dead loads only; follower
// pressure is an InputError, its load stiffness is not in the dynamic tangent),
// scaled in time by [load_factor] type = constant | step | ramp | sine (LoadHistory,
// shell_dynamics.hpp). The [modal] modes are those of the unloaded structure.
//
// Tip response (first harmonic, least squares): over the last `response.periods`
// periods, fit z(t) ≈ C + A cos ωt + B sin ωt to the absolute vertical
// displacement of the root and of each output point; amplitude a = √(A² + B²),
// phase φ = atan2(A, B) (z = C + a sin(ωt + φ)). Amplitude ratio a_tip / a_root,
// phase lag φ_root − φ_tip in degrees wrapped to [−180, 180) (positive: the tip lags).
//
// Checkpoint/restart: every `output.checkpoint_every` steps (and at the end) the
// committed HHT state, the history rows and the VTK series list are written
// atomically to OUTDIR/<name>.checkpoint, directly (not staged, so an interrupted
// run leaves it). `fsi run CASE --restart -o OUTDIR` continues from it; the result is
// bitwise that of the uninterrupted run (same thread count). The file
// (dynamic_checkpoint.hpp on io/checkpoint.hpp) carries checksums and a fingerprint
// (hash of the model, motion and integrator parameters — not t_end or output keys);
// a truncated, corrupt, other-case or other-version file is an InputError saying
// which, and so is a step outside the run's range.
//
// shell_modal: the first N modes about the undeformed state (frequencies CSV,
// logged; mode shapes as VTK with a .pvd). With [[load]] tables (the shell_static
// load keys; dead loads only, follower pressure is an InputError), the model is
// first brought to static equilibrium under them (solve_newton, `prestress.steps`
// equal load steps, default tolerances), and the modes are those of the tangent
// stiffness at that state (CR element tangent, geometric stiffness included,
// symmetrised) and the mass at that state. The mode-shape VTK files are then drawn
// on that equilibrium configuration, with the static displacement as the point field
// "prestress_displacement" next to the mode's "displacement" (warp by either).
// Without [[load]] nothing changes.

#include <array>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "io/output_dir.hpp"
#include "structure/harmonic_fit.hpp"  // first_harmonic (was declared here)

namespace fsi::structure {

void declare_dynamic_case(CaseSchema& schema);
void declare_modal_case(CaseSchema& schema);

struct DynamicCaseSummary {
  int steps = 0;
  double time = 0.0;
  std::vector<double> kg, amplitude_ratio, phase_lag_deg;  ///< sweep (or the single run) response
  std::vector<double> frequencies_hz;                      ///< [modal] num_modes > 0
};

/// Runs a validated shell_dynamic case. Throws InputError for inconsistent input
/// (before any output is written; a bad restart file too) and NumericalError when
/// the integrator fails.
DynamicCaseSummary run_dynamic_case(const CaseFile& c, io::OutputDir& out, bool restart);
/// Runs a validated shell_modal case; returns the frequencies [Hz].
std::vector<double> run_modal_case(const CaseFile& c, io::OutputDir& out);

}  // namespace fsi::structure
