#pragma once
// The "fsi_plunge" case: the implicitly coupled flexible wing in plunge (seed §2.2,
// Algorithm 1; §4.1: the Heathcote wings in water). The co-rotational shell mid-plate
// (HHT-α, its clamped root in prescribed plunge z0 sin(2πft + φ), seed eqs. 24-26) and
// the preconditioned finite-volume fluid on the wing grid (BDF2 dual time, the grid
// moving rigidly with the plunge plus the RBF deformation of the elastic part) are
// sub-iterated to a common interface state every physical step (CoupledStepper with a
// constant, Aitken or IQN-ILS accelerator).
//
// Keys (`fsi describe fsi_plunge` lists all):
//   structure  [mesh] [material] [[bc]] [inertia] as shell_dynamic; [shell] HHT-α and
//              Newton controls (alpha, rayleigh_*, tolerance, absolute_tolerance,
//              max_iterations)
//   fluid      [flow] mach, inviscid, prandtl, gamma (Re and its length are derived
//              from [water], giving them is an error); [grid] [[fluid_bc]] [numerics]
//              [inner] as fluid_unsteady (its [[bc]]); inner.relative_to_step_start
//              measures every sub-iteration's drop from the step's first residual,
//              inner.min_iterations = 1 makes each sub-iteration do a Newton step
//   water      [water] density, kinematic_viscosity, speed U, length_unit (metres per
//              grid unit): Re = U c / ν, and the unit map of dimensional_fluid.hpp
//   motion     [motion] amplitude z0 [m], one of frequency [Hz] | kG | kG_list
//              (kG = π f c / U), chord c [m], phase [deg]; [time] steps_per_period,
//              periods
//   coupling   [coupling] accelerator, omega, relative/absolute tolerance,
//              max_subiterations, predictor, reused_steps, filter,
//              fail_on_unconverged; [deformation] kernel, radius, tolerances,
//              max_centres; [interface] foot = barycentric | rbf
//   loads      [loads] patches (default the wing surface); reference area: the plate's
//              planform area (c s), reference length c
//   output     [output] tip_group, every, vtk_every, checkpoint_every; [response]
//              periods (the fitted last periods)
//
// Frames: the shell integrates in absolute axes with its support moving
// (ShellTimeStepper with PlungeMotion, frame "moving"); BodyFrameStructure turns its
// state into the elastic displacement relative to the plunging root and the fluid's
// body-frame loads into absolute ones; the fluid grid is x = X + s(X) + z(t) e_z.
// The fluid's force enters the shell once, through set_external_force; the inertial
// load of the moving support is the shell's own (ShellDynamics), not a load here.
//
// Outputs per run (tag = name, or name_kG<i> in a sweep): <tag>_history.csv (per
// step: root and tip z, the fluid's force, moment and power in SI, C_T, C_L, C_P =
// −∫t·v_wall dA/(½ρU³cs), sub-iterations and interface residual, fluid inner
// iterations, shell Newton iterations, RBF centres, and the seed's C_P_root =
// −F_z v_root/(½ρU³cs), §5), <tag>_flow.pvd (flow .vtm series with vorticity and C_p)
// and <tag>_shell.pvd (deformed mid-plate); the flow at t/T = 0, ¼, ½, ¾ of the last
// period, each with <tag>_cp_<step>.csv, the chordwise C_p at the span stations
// output.cp_stations (y/s; surface_pressure.hpp); <tag>_timing.csv (this run's steps: wall seconds per step
// split into the fluid's inner iterations, grid deformation, wall loads, plate-surface mapping, the shell,
// and the rest: coupling and output); <name>_summary.csv with one row per kG: mean C_T, C_P and η over the
// fitted periods, tip amplitude ratio a_tip/z0 and phase lag (harmonic_fit.hpp), mean sub-iterations.
//
// Checkpoint/restart (one kG): every output.checkpoint_every steps and at the end, the
// committed coupled state (plunge_checkpoint.hpp) goes atomically to
// OUTDIR/<tag>.checkpoint; `fsi run CASE --restart -o OUTDIR` continues from it, bit
// for bit the uninterrupted run (same thread count). The fingerprint hashes what the
// solution depends on (meshes, materials, water, flow, numerics, inner and coupling
// controls, motion and step), not time.periods or the output keys, so a finished run
// can be extended by more periods.

#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "io/output_dir.hpp"

#include <vector>

namespace fsi::coupling {

void declare_fsi_plunge_case(CaseSchema& schema);

struct PlungeRunSummary {
  double kg = 0.0, frequency_hz = 0.0;
  double mean_thrust = 0.0, mean_power = 0.0, efficiency = 0.0;  ///< C_T, C_P, η over the fit
  double tip_amplitude_ratio = 0.0, tip_phase_lag_deg = 0.0;
  /// Wet first-bending frequency and damping ratio estimated from the tip
  /// transmissibility (structure/base_excitation.hpp; 0 where the single-mode model
  /// has no solution).
  double wet_frequency_hz = 0.0, wet_damping_ratio = 0.0;
  double mean_subiterations = 0.0;
  int steps = 0, unconverged_steps = 0;
};

/// Runs a validated fsi_plunge case. InputError before any output for bad input;
/// NumericalError for a failed solver, an inverted cell or a diverging coupling.
std::vector<PlungeRunSummary> run_fsi_plunge_case(const CaseFile& c, io::OutputDir& out, bool restart);

}  // namespace fsi::coupling
