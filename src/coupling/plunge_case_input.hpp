#pragma once
// Input of the fsi_plunge case (plunge_case.hpp): the case file read into the solvers'
// options with every check before any output, the accelerator it names, and the
// fingerprint of everything the coupled solution depends on (for the checkpoint).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "coupling/acceleration.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/dimensional_fluid.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/mesh_deformation.hpp"
#include "fluid/dual_time.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/multiblock_grid.hpp"
#include "fluid/residual.hpp"
#include "io/solver_settings.hpp"
#include "structure/hht.hpp"
#include "structure/shell_dynamics.hpp"
#include "structure/shell_model.hpp"
#include "structure/startup_damping.hpp"

namespace fsi::coupling {

/// One coupled run: reduced frequency, frequency [Hz], step [s], step count.
struct PlungePlan {
  double kg = 0.0, f = 0.0, dt = 0.0;
  long steps = 0;
  int steps_per_period = 0;
};

struct PlungeInput {
  std::string name, where;
  std::vector<PlungePlan> plans;
  FluidUnits units;
  fluid::FlowConditions conditions;
  fluid::SpatialOptions spatial;
  double z0 = 0.0, phase = 0.0, chord = 0.0;
  double ramp_periods = 0.0;  ///< motion.ramp_periods: the plunge's start ramp, in periods
  /// shell.startup_damping_*: ratio, reference frequency [Hz] (0: each run's f), hold and
  /// removal in plunge periods (startup_damping() makes the schedule of one run).
  double startup_ratio = 0.0, startup_frequency = 0.0, startup_hold_periods = 0.0, startup_ramp_periods = 0.0;
  structure::HhtOptions hht;
  structure::ShellDynamicsOptions dynamics;
  ConvergenceMeasure measure;
  CoupledStepOptions coupling;
  std::vector<std::string> patches;
  MeshDeformationOptions deformation;
  InterfaceMapOptions map;
  double fit_periods = 1.0;
  double participation = 1.566;  ///< response.participation (structure/base_excitation.hpp)
  long vtk_every = 0;
};

/// The validated input (InputError naming the key otherwise); the model gives the HHT
/// absolute tolerance's default.
PlungeInput read_plunge_input(const CaseFile& c, const structure::ShellModel& model);
/// The start-up damping schedule of one run (times in seconds; inactive when the ratio is 0).
structure::StartupDamping startup_damping(const PlungeInput& in, const PlungePlan& p);
/// The [coupling] accelerator (constant | aitken | iqn_ils with its options).
std::unique_ptr<Accelerator> make_plunge_accelerator(const CaseFile& c, const ConvergenceMeasure& m);
/// Hash of meshes, materials, water, flow, numerics, the coupling's accelerator (whose
/// state the checkpoint holds), deformation, motion and step; not time.periods, the output
/// keys or the solvers' tolerances and controls (plunge_solver_settings).
std::uint64_t plunge_fingerprint(const CaseFile& c, const PlungeInput& in, const PlungePlan& p,
                                 const structure::ShellModel& model, const fluid::MultiblockGrid& grid,
                                 const fluid::DualTimeOptions& fo);
/// What a restart may change, recorded in the checkpoint: the fluid's inner solve
/// (fluid::inner_solver_settings), the shell's Newton tolerances and cap, the coupling's
/// tolerances and sub-iteration cap.
io::SolverSettings plunge_solver_settings(const CaseFile& c, const PlungeInput& in,
                                          const fluid::DualTimeOptions& fo);

}  // namespace fsi::coupling
