#include "coupling/plunge_case_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/iqn_ils.hpp"
#include "fluid/dual_time_checkpoint.hpp"
#include "fluid/fluid_case_input.hpp"
#include "fluid/wing_grid.hpp"
#include "io/checkpoint.hpp"
#include "structure/shell_case_input.hpp"

namespace fsi::coupling {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

PlungeInput read_plunge_input(const CaseFile& c, const structure::ShellModel& model) {
  PlungeInput in;
  in.name = c.string("case.name");
  in.where = c.file().string();
  for (const char* k : {"flow.reynolds", "flow.reference_length"})
    if (c.has(k))
      c.fail(k,
             "is derived in fsi_plunge (Re = water.speed x motion.chord / water.kinematic_viscosity, "
             "length motion.chord / water.length_unit); remove it");
  in.units.density = c.real("water.density");
  in.units.speed = c.real("water.speed");
  in.units.length = c.real("water.length_unit");
  in.chord = c.real("motion.chord");
  in.conditions = fluid::read_flow_conditions(c);
  in.conditions.reference_length = in.chord / in.units.length;
  in.conditions.reynolds = c.boolean("flow.inviscid")
                               ? std::numeric_limits<double>::infinity()
                               : in.units.speed * in.chord / c.real("water.kinematic_viscosity");
  (void)fluid::make_free_stream(in.conditions);  // validates
  in.spatial = fluid::read_spatial_options(c);
  in.z0 = c.real("motion.amplitude");
  if (!std::isfinite(in.z0) || in.z0 < 0.0) c.fail("motion.amplitude", "must be finite and >= 0");
  in.phase = c.real("motion.phase") * kPi / 180.0;
  const int given = int(c.has("motion.frequency")) + int(c.has("motion.kG")) + int(c.has("motion.kG_list"));
  if (given != 1)
    c.fail("motion.frequency", "give exactly one of motion.frequency, motion.kG, motion.kG_list");
  std::vector<double> kgs;
  if (c.has("motion.kG_list")) {
    kgs = c.reals("motion.kG_list");
    if (kgs.empty()) c.fail("motion.kG_list", "is empty");
    for (double k : kgs)
      if (!(k > 0.0) || !std::isfinite(k)) c.fail("motion.kG_list", "every kG must be finite and > 0");
  } else if (c.has("motion.kG")) {
    kgs = {c.real("motion.kG")};
  } else {
    kgs = {kPi * c.real("motion.frequency") * in.chord / in.units.speed};
  }
  const int spp = static_cast<int>(c.integer("time.steps_per_period"));
  const double periods = c.real("time.periods");
  const double n = periods * spp;
  if (std::abs(n - std::round(n)) > 1e-9 * n || std::round(n) < 1 || n > 1e8)
    c.fail("time.periods",
           fmt::format("times time.steps_per_period = {} must be a whole number of steps in [1, "
                       "1e8] (got {})",
                       spp, n));
  for (double kg : kgs) {
    PlungePlan p;
    p.kg = kg;
    p.f = kg * in.units.speed / (kPi * in.chord);
    p.steps_per_period = spp;
    p.dt = 1.0 / (p.f * spp);
    p.steps = std::lround(n);
    in.plans.push_back(p);
  }
  in.fit_periods = c.real("response.periods");
  in.participation = c.real("response.participation");
  if (in.fit_periods > periods) c.fail("response.periods", fmt::format("exceeds time.periods = {}", periods));
  in.ramp_periods = c.real("motion.ramp_periods");
  if (in.ramp_periods > periods - in.fit_periods)
    c.fail("motion.ramp_periods",
           fmt::format("= {} must end before the fitted window: at most time.periods - response.periods = {}",
                       in.ramp_periods, periods - in.fit_periods));
  in.startup_ratio = c.real("shell.startup_damping_ratio");
  in.startup_frequency = c.real("shell.startup_damping_frequency");
  in.startup_hold_periods = c.real("shell.startup_damping_periods");
  in.startup_ramp_periods = c.real("shell.startup_damping_ramp_periods");
  // A warning, not an error: a run may stop inside the schedule and continue with --restart.
  if (in.startup_ratio > 0.0 && in.startup_hold_periods + in.startup_ramp_periods > periods - in.fit_periods)
    log::warn(
        "{}: the start-up damping (shell.startup_damping_periods + _ramp_periods = {} + {} periods) lasts "
        "into the fitted window (the last response.periods = {} of time.periods = {}): this run's summary "
        "is not the undamped response",
        in.where, in.startup_hold_periods, in.startup_ramp_periods, in.fit_periods, periods);
  in.hht = structure::read_hht_options(c, "shell", model);
  in.dynamics.inertia = structure::read_inertia_options(c);
  in.dynamics.reuse_factorization = structure::read_factor_reuse(c, "shell");
  in.dynamics.frame = structure::MotionFrame::moving;
  in.measure.relative = c.real("coupling.relative_tolerance");
  in.measure.absolute = c.real("coupling.absolute_tolerance");
  try {
    in.measure.validate();
  } catch (const InputError& e) {
    c.fail("coupling.relative_tolerance", e.what());
  }
  in.coupling.max_subiterations = static_cast<int>(c.integer("coupling.max_subiterations"));
  const std::string pred = c.string("coupling.predictor");
  in.coupling.predictor = pred == "constant"    ? Predictor::constant
                          : pred == "quadratic" ? Predictor::quadratic
                                                : Predictor::linear;
  in.coupling.fail_on_unconverged = c.boolean("coupling.fail_on_unconverged");
  in.patches = c.strings("loads.patches");
  if (in.patches.empty()) in.patches = fluid::wing_surface_patches();
  in.deformation.kernel = parse_rbf_kernel(c.string("deformation.kernel"));
  in.deformation.radius = c.real("deformation.radius");
  in.deformation.relative_tolerance = c.real("deformation.relative_tolerance");
  in.deformation.max_centres = static_cast<int>(c.integer("deformation.max_centres"));
  in.map.foot = c.string("interface.foot") == "rbf" ? FootInterpolation::rbf : FootInterpolation::barycentric;
  in.vtk_every = c.integer("output.vtk_every");
  return in;
}

structure::StartupDamping startup_damping(const PlungeInput& in, const PlungePlan& p) {
  structure::StartupDamping d;
  d.ratio = in.startup_ratio;
  d.frequency_hz = in.startup_frequency > 0.0 ? in.startup_frequency : p.f;
  d.hold = in.startup_hold_periods / p.f;
  d.ramp = in.startup_ramp_periods / p.f;
  d.validate();
  return d;
}

std::unique_ptr<Accelerator> make_plunge_accelerator(const CaseFile& c, const ConvergenceMeasure& m) {
  const std::string name = c.string("coupling.accelerator");
  const double omega = c.real("coupling.omega");
  if (!(omega > 0.0)) c.fail("coupling.omega", "must be > 0");
  if (name != "iqn_ils") return make_accelerator(name, omega, m);
  IqnIlsOptions o;
  o.initial_omega = omega;
  o.reused_steps = static_cast<int>(c.integer("coupling.reused_steps"));
  o.filter = c.real("coupling.filter");
  try {
    o.validate();
  } catch (const InputError& e) {
    c.fail("coupling.reused_steps", e.what());
  }
  return std::make_unique<IqnIls>(o, m);
}

std::uint64_t plunge_fingerprint(const CaseFile& c, const PlungeInput& in, const PlungePlan& p,
                                 const structure::ShellModel& model, const fluid::MultiblockGrid& grid,
                                 const fluid::DualTimeOptions& fo) {
  // Everything the coupled solution depends on; not the step count or output keys.
  io::Fingerprint h;
  h.text("fsi_plunge/1");
  for (const auto& x : model.mesh().nodes) h.bytes(x.data(), 3 * sizeof(double));
  for (const auto& t : model.mesh().triangles) h.bytes(t.data(), 3 * sizeof(int));
  for (int i = 0; i < model.num_nodes(); ++i)
    for (int d = 0; d < 6; ++d) h.integer(model.equation(i, d));
  for (const char* k : {"material.E",
                        "material.nu",
                        "material.thickness",
                        "material.density",
                        "shell.alpha",
                        "shell.rayleigh_mass",
                        "shell.rayleigh_stiffness",
                        "water.density",
                        "water.kinematic_viscosity",
                        "water.speed",
                        "water.length_unit",
                        "flow.mach",
                        "flow.prandtl",
                        "flow.gamma",
                        "flow.alpha",
                        "flow.beta",
                        "numerics.preconditioning_floor",
                        "numerics.kappa",
                        "numerics.limiter_k",
                        "numerics.entropy_fix",
                        "motion.amplitude",
                        "motion.phase",
                        "motion.chord",
                        "coupling.omega",
                        "coupling.filter",
                        "deformation.radius",
                        "deformation.relative_tolerance"})
    h.real(c.real(k));
  for (const char* k : {"inertia.mass", "inertia.model", "numerics.limiter", "coupling.accelerator",
                        "coupling.predictor", "deformation.kernel", "interface.foot"})
    h.text(c.string(k));
  for (const char* k : {"flow.inviscid", "numerics.preconditioning"}) h.integer(c.boolean(k) ? 1 : 0);
  // Hashed only when on, so that the checkpoints written before the key existed still match.
  if (c.real("motion.ramp_periods") > 0.0) h.real(c.real("motion.ramp_periods"));
  if (in.startup_ratio > 0.0) {
    const structure::StartupDamping d = startup_damping(in, p);
    h.text("startup_damping");
    for (double x : {d.ratio, d.frequency_hz, d.hold, d.ramp}) h.real(x);
  }
  for (const char* k : {"coupling.reused_steps", "deformation.max_centres"}) h.integer(c.integer(k));
  for (const auto& b : c.tables("fluid_bc")) {
    h.text(b.string("name"));
    h.integer(b.boolean("isothermal") ? 1 : 0);
    h.real(b.real("temperature"));
    h.real(b.real("pressure"));
  }
  for (const auto& name : in.patches) h.text(name);
  h.real(p.f);
  h.real(p.dt);
  // The solvers' tolerances and controls are not here: a restart may change them
  // (plunge_solver_settings).
  h.real(fo.dt);
  h.integer(fo.bdf1_first_step ? 1 : 0);
  for (const auto& blk : grid.blocks()) {
    h.integer(blk.ni());
    h.integer(blk.nj());
    h.integer(blk.nk());
    const auto x = blk.real_nodes();
    h.bytes(x.data(), x.size() * sizeof(Vec3));
  }
  return h.value();
}

io::SolverSettings plunge_solver_settings(const CaseFile& c, const PlungeInput& in,
                                          const fluid::DualTimeOptions& fo) {
  io::SolverSettings s = fluid::inner_solver_settings(fo);
  s.real("shell.tolerance", c.real("shell.tolerance"));
  s.real("shell.absolute_tolerance", in.hht.absolute_tolerance);
  s.integer("shell.max_iterations", c.integer("shell.max_iterations"));
  s.real("coupling.relative_tolerance", c.real("coupling.relative_tolerance"));
  s.real("coupling.absolute_tolerance", c.real("coupling.absolute_tolerance"));
  s.integer("coupling.max_subiterations", c.integer("coupling.max_subiterations"));
  return s;
}

}  // namespace fsi::coupling
