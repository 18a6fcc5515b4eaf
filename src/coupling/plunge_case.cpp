#include "coupling/plunge_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "coupling/body_frame.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/dimensional_fluid.hpp"
#include "coupling/fluid_participant.hpp"
#include "coupling/iqn_ils.hpp"
#include "coupling/plunge_case_input.hpp"
#include "coupling/plunge_checkpoint.hpp"
#include "coupling/shell_participant.hpp"
#include "coupling/timed_participant.hpp"
#include "fluid/dual_time.hpp"
#include "fluid/fluid_case.hpp"
#include "fluid/fluid_case_input.hpp"
#include "fluid/surface_pressure.hpp"
#include "fluid/wing_grid.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_writer.hpp"
#include "structure/base_excitation.hpp"
#include "structure/base_motion.hpp"
#include "structure/harmonic_fit.hpp"
#include "structure/shell_case_input.hpp"
#include "structure/shell_time_stepper.hpp"
#include "structure/startup_damping.hpp"

namespace fsi::coupling {

namespace {

constexpr double kPi = std::numbers::pi;

const std::vector<std::string> kHistoryColumns = {"step",
                                                  "time",
                                                  "root_z",
                                                  "tip_z",
                                                  "tip_z_relative",
                                                  "Fx",
                                                  "Fy",
                                                  "Fz",
                                                  "Mx",
                                                  "My",
                                                  "Mz",
                                                  "power",
                                                  "C_T",
                                                  "C_L",
                                                  "C_P",
                                                  "subiterations",
                                                  "interface_residual",
                                                  "coupling_converged",
                                                  "fluid_inner",
                                                  "fluid_converged",
                                                  "shell_iterations",
                                                  "rbf_centres",
                                                  "C_P_root"};

}  // namespace

void declare_fsi_plunge_case(CaseSchema& s) {
  // structure
  structure::declare_shell_model_keys(s);
  structure::declare_hht_keys(s, "shell");
  s.add(real_key(
            "shell.startup_damping_ratio",
            "added mass-proportional damping ratio at shell.startup_damping_frequency, held and then "
            "removed, to shorten the start-up transient (structure/startup_damping.hpp; 0: none, the seed's "
            "start)",
            "", 0.0))
      .range(0.0, 10.0);
  s.add(real_key("shell.startup_damping_frequency",
                 "reference frequency of the start-up damping, e.g. the wet first bending from a first run's "
                 "summary (0: the plunge frequency f)",
                 "Hz", 0.0))
      .non_negative();
  s.add(real_key("shell.startup_damping_periods", "plunge periods with the full start-up damping", "", 1.0))
      .range(0.0, 1000.0);
  s.add(real_key("shell.startup_damping_ramp_periods",
                 "plunge periods over which the start-up damping is then removed (cosine)", "", 6.0))
      .range(0.0, 1000.0);
  // fluid
  fluid::declare_fluid_input_keys(s, "fluid_bc");
  fluid::declare_inner_keys(s);
  s.add(real_key("water.density", "fluid density rho", "kg/m^3", 1000.0)).positive();
  s.add(real_key("water.kinematic_viscosity", "kinematic viscosity nu (Re = U c / nu)", "m^2/s", 1.0e-6))
      .positive();
  s.add(real_key("water.speed", "free-stream speed U", "m/s", 0.3)).positive();
  s.add(real_key("water.length_unit", "metres per fluid-grid length unit", "m", 1.0)).positive();
  // motion and time
  s.add(real_key("motion.amplitude", "plunge amplitude z0 of the root", "m", std::nullopt))
      .required()
      .non_negative();
  s.add(
       real_key("motion.frequency", "plunge frequency f (or motion.kG / motion.kG_list)", "Hz", std::nullopt))
      .positive();
  s.add(real_key("motion.kG", "reduced frequency kG = pi f c / U", "", std::nullopt)).positive();
  s.add(real_array_key("motion.kG_list", "sweep: one coupled run per reduced frequency", "", std::nullopt));
  s.add(real_key("motion.chord", "chord c (kG, Re and the coefficients)", "m", std::nullopt))
      .required()
      .positive();
  s.add(real_key("motion.phase", "phase phi of z0 sin(2 pi f t + phi)", "deg", 0.0)).range(-360.0, 360.0);
  s.add(
       real_key("motion.ramp_periods",
                "start ramp: the amplitude rises from 0 to z0 over this many periods by a quintic smoothstep "
                "(continuous velocity and acceleration; 0: none, the seed's start)",
                "", 0.0))
      .range(0.0, 1000.0);
  s.add(integer_key("time.steps_per_period", "coupled steps per plunge period", 64)).range(4, 1000000);
  s.add(real_key("time.periods", "plunge periods to run", "", 4.0)).positive();
  // coupling
  s.add(string_key("coupling.accelerator", "interface fixed-point acceleration", "iqn_ils",
                   {"constant", "aitken", "iqn_ils"}));
  s.add(real_key("coupling.omega",
                 "relaxation factor (constant), its bound (aitken) or the first relaxation (iqn_ils)", "",
                 0.1))
      .range(0.0, 1.0);  // and > 0 (make_plunge_accelerator): ω = 1 is the plain fixed-point iteration
  s.add(real_key("coupling.relative_tolerance", "sub-iterations stop at |r| <= this |x~|", "", 1e-4))
      .non_negative();
  s.add(real_key("coupling.absolute_tolerance", "sub-iterations stop at |r| <= this (m, rad)", "", 0.0))
      .non_negative();
  s.add(integer_key("coupling.max_subiterations", "sub-iterations per step at most", 30)).range(1, 1000);
  s.add(string_key("coupling.predictor", "interface displacement guess of a new step", "linear",
                   {"constant", "linear", "quadratic"}));
  // Default 0, measured on the tiny wing (8 steps from rest): reusing 8 past steps' columns
  // took 5-18 sub-iterations per step (growing), without reuse 5-6 (validation/heathcote/fsi_plunge.md).
  s.add(integer_key("coupling.reused_steps", "iqn_ils: past steps whose columns are kept", 0)).range(0, 1000);
  s.add(real_key("coupling.filter", "iqn_ils: QR1 filter epsilon", "", 1e-10)).non_negative();
  s.add(bool_key("coupling.fail_on_unconverged",
                 "stop (exit 3) at a step whose sub-iterations miss the tolerance (else warn)", false));
  s.add(string_key("deformation.kernel", "RBF of the volume-grid deformation", "wendland_c2",
                   {"wendland_c2", "gaussian"}));
  s.add(real_key("deformation.radius", "support radius (wendland_c2) or width (gaussian), grid units", "",
                 0.5))
      .positive();
  s.add(real_key("deformation.relative_tolerance", "greedy centres until the surface error <= this max|d|",
                 "", 1e-3))
      .positive();
  s.add(integer_key("deformation.max_centres", "cap on the greedy centres", 2000)).range(1, 100000);
  s.add(string_key("interface.foot", "interpolation of the plate state to the surface nodes' feet",
                   "barycentric", {"barycentric", "rbf"}));
  s.add(string_array_key("loads.patches", "wall patches of the wing (empty: wing_upper, wing_lower)",
                         std::vector<std::string>{}));
  // output
  s.add(real_array_key(
      "output.cp_stations",
      "span stations y/s of the chordwise C_p files <tag>_cp_<step>.csv (written with the flow)", "",
      std::nullopt, std::vector<double>{0.25, 0.5, 0.75, 0.9}));
  s.add(string_key("output.tip_group", "mesh node group whose mean z is the tip displacement", "ymax"));
  s.add(integer_key("output.vtk_every", "flow and shell output every N steps (0: the last period's quarters)",
                    0))
      .range(0, 100000000);
  s.add(integer_key("output.checkpoint_every", "checkpoint every N steps (and always at the end)", 0))
      .range(0, 100000000);
  s.add(real_key("response.periods", "last periods fitted (tip amplitude, phase) and averaged (C_T, C_P)", "",
                 1.0))
      .positive();
  s.add(
       real_key("response.participation",
                "first-mode participation factor of the wet-frequency estimate from the tip transmissibility "
                "(uniform cantilever: 1.566; structure/base_excitation.hpp)",
                "", structure::kUniformCantileverParticipation))
      .positive();
}

namespace {

double plate_area(const structure::ShellModel& model) {
  double a = 0.0;
  const auto& x = model.mesh().nodes;
  for (const auto& t : model.mesh().triangles) a += 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
  return a;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// One coupled run at one frequency (restart: continue from OUTDIR/<tag>.checkpoint).
PlungeRunSummary run_one(const CaseFile& c, const PlungeInput& in, const PlungePlan& p,
                         const std::string& tag, structure::ShellModel& model, io::OutputDir& out,
                         bool restart) {
  PlungeRunSummary sum;
  sum.kg = p.kg;
  sum.frequency_hz = p.f;
  const double omega = 2.0 * kPi * p.f;
  std::vector<int> tip;
  try {
    tip = model.node_group(c.string("output.tip_group"));
  } catch (const InputError& e) {
    c.fail("output.tip_group", e.what());
  }
  if (tip.empty()) c.fail("output.tip_group", "names an empty node group");
  auto plunge =
      std::make_shared<structure::PlungeMotion>(in.z0, omega, in.phase, Vec3::UnitZ(), in.ramp_periods / p.f);
  const auto rigid_si = [plunge](double t) {
    RigidMotion r;
    r.translation = plunge->displacement(t);
    return r;
  };

  // ---- fluid: wing grid moving with the plunge plus the elastic deformation ----
  const fluid::FreeStream fs = fluid::make_free_stream(in.conditions);
  fluid::MultiblockGrid grid = fluid::read_grid(c, fluid::fluid_case_bytes_per_cell(c, true));
  fluid::BoundaryConditions bcs(grid, fs, in.spatial.preconditioner);
  fluid::apply_bc_tables(c, grid, fs, bcs, "fluid_bc");
  const double time_unit = in.units.time();
  const fluid::DualTimeOptions fo = fluid::read_dual_time_options(c, p.dt / time_unit, tag);
  const std::uint64_t fp = plunge_fingerprint(c, in, p, model, grid, fo);
  const io::SolverSettings settings = plunge_solver_settings(c, in, fo);
  const auto ck_file = out.dir() / (tag + ".checkpoint");
  structure::ShellTimeStepper shell(model, plunge, in.dynamics, in.hht);
  // The Rayleigh mass coefficient of each time level: the case's a0 plus the start-up
  // damping's a0(t), set before the states at t are computed (restore, each step).
  const structure::StartupDamping startup = startup_damping(in, p);
  const auto set_damping = [&shell, &in, &startup](double t) {
    shell.set_rayleigh_damping(in.hht.rayleigh_mass + startup.mass_coefficient(t), in.hht.rayleigh_stiffness);
  };
  std::optional<PlungeCheckpoint> resume;
  if (restart) {
    PlungeCheckpointShape shape;
    shape.configuration = shell.problem().reference_configuration().size();
    shape.unknowns = model.num_equations();
    shape.interface = 6 * model.num_nodes();
    shape.columns = kHistoryColumns.size();
    shape.last_step = p.steps;
    resume = read_plunge_checkpoint(ck_file, fp, grid, fs, shape);
    io::warn_changed_settings(ck_file, resume->solver_settings, settings);
  }
  fluid::Residual residual(grid, fs.gas, in.spatial);
  fluid::DualTimeSolver solver(grid, residual, bcs, fluid::FlowField(grid, fs.primitive), fo);
  FluidParticipantOptions po;
  po.wall_patches = in.patches;
  po.deformation = in.deformation;
  po.map = in.map;
  // Gauge loads: the wall surface ends open at the root plane, where absolute p∞ would
  // put a spurious spanwise force p∞ A_root on the tip (fluid/surface_loads.hpp).
  po.reference_pressure = fs.pressure;
  const double length = in.units.length;
  // The grid is built at the body's position of t = 0: it moves by z(t) − z(0) (a
  // constant offset from the shell's absolute z(t), which a uniform stream does not see).
  const Vec3 z_start = plunge->displacement(0.0);
  po.rigid = [plunge, time_unit, length, z_start](double t) {
    RigidMotion r;
    r.translation = (plunge->displacement(t * time_unit) - z_start) / length;
    return r;
  };
  std::vector<Vec3> plate_grid(model.mesh().nodes.size());
  for (std::size_t a = 0; a < plate_grid.size(); ++a) plate_grid[a] = model.mesh().nodes[a] / length;
  std::optional<FluidParticipant> fluid_nd;
  try {
    fluid_nd.emplace(solver, residual, plate_grid, model.mesh().triangles, po);
  } catch (const InputError& e) {
    c.fail("loads.patches", e.what());
  }
  DimensionalFluid fluid_side(*fluid_nd, in.units);
  // Chordwise C_p rows at y/s on the undeformed wing (material stations).
  std::optional<fluid::ChordwisePressure> cp_rows;
  {
    double span = 0.0;
    for (const Vec3& x : model.mesh().nodes) span = std::max(span, x.y());
    std::vector<double> ys;
    for (double f : c.reals("output.cp_stations")) ys.push_back(f * span / length);
    try {
      cp_rows.emplace(fluid_nd->surface_loads(), ys);
    } catch (const InputError& e) {
      c.fail("output.cp_stations", e.what());
    }
  }
  fluid::LoadReference ref;
  ref.area = plate_area(model) / (length * length);
  ref.length = in.chord / length;
  ref.drag_direction = fs.velocity.normalized();
  ref.lift_direction = Vec3::UnitZ();

  // ---- structure: the shell with its root in plunge, seen from the plunging root ----
  double body_time = 0.0;
  if (resume) {
    // The loads in force at t_n first: the restored state's HHT residual includes them.
    const VecX abs = BodyFrameStructure::loads_to_absolute(resume->loads, rigid_si(resume->body_time));
    std::vector<Vec3> f(static_cast<std::size_t>(model.num_nodes())), m(f.size());
    for (std::size_t a = 0; a < f.size(); ++a) {
      f[a] = abs.segment<3>(6 * static_cast<Eigen::Index>(a));
      m[a] = abs.segment<3>(6 * static_cast<Eigen::Index>(a) + 3);
    }
    shell.set_external_force(f, m);
    set_damping(resume->shell_time);
    shell.restore(resume->shell_time, resume->shell_q, resume->shell_v, resume->shell_a);
    solver.restore(resume->fluid);
    fluid_nd->deformation().restore_centres(resume->centres);
    body_time = resume->body_time;
  } else {
    set_damping(0.0);
    shell.start(0.0);
  }
  ShellParticipant shell_side(shell, p.dt);
  BodyFrameStructure structure_side(shell_side, model.mesh().nodes, rigid_si, body_time, p.dt);
  std::unique_ptr<Accelerator> acc = make_plunge_accelerator(c, in.measure);
  TimedParticipant timed_structure(structure_side);
  CoupledStepper stepper(fluid_side, timed_structure, *acc, in.coupling, VecX::Zero(6 * model.num_nodes()));
  io::CheckpointRows rows;
  std::vector<double> output_steps;
  if (resume) {
    stepper.restore(resume->coupled);
    acc->restore(resume->accelerator);
    rows = std::move(resume->rows);
    output_steps = std::move(resume->output_steps);
    log::info("{}: restarting at step {} (t = {:.6g} s)", tag, stepper.step(), stepper.step() * p.dt);
  }
  log::info(
      "{}: kG = {}, f = {:.4g} Hz, dt = {:.4g} s ({} steps/period, {} steps); fluid {} cells, M = {}, "
      "Re = {:.4g}; shell {} nodes; accelerator {}",
      tag, p.kg, p.f, p.dt, p.steps_per_period, p.steps, grid.cell_count(), in.conditions.mach,
      in.conditions.reynolds, model.num_nodes(), c.string("coupling.accelerator"));
  std::vector<double> extra_steps;  // outputs of this run that the checkpoint does not list
  const auto write_state = [&](long step, bool regular) {
    const std::string flow_file = fmt::format("{}_flow_{:06d}.vtm", tag, step);
    for (const auto& f : fluid::write_flow_vtk(out.file(flow_file), grid, solver.solution(), fs))
      (void)out.file(f.filename().string());
    if (step > 0)  // wall tractions exist once a step has been solved
      cp_rows->write_csv(out.file(fmt::format("{}_cp_{:06d}.csv", tag, step)), fluid_nd->surface_loads(),
                         fs.pressure, 0.5 * fs.density * fs.velocity.squaredNorm());
    std::vector<Vec3> x(model.mesh().nodes.size());
    const auto u = shell.displacements();
    for (std::size_t a = 0; a < x.size(); ++a) x[a] = model.mesh().nodes[a] + u[a];
    const VecX body =
        structure_side.to_body(ShellParticipant::pack(u, shell.rotations()), rigid_si(structure_side.time()));
    std::vector<Vec3> elastic(x.size());
    for (std::size_t a = 0; a < x.size(); ++a) elastic[a] = body.segment<3>(6 * static_cast<Eigen::Index>(a));
    io::write_vtu(
        out.file(fmt::format("{}_shell_{:06d}.vtu", tag, step)), x, model.mesh().triangles,
        {io::VtkArray::vector("displacement", u), io::VtkArray::vector("elastic_displacement", elastic)});
    (regular ? output_steps : extra_steps).push_back(static_cast<double>(step));
  };
  const long ck_every = c.integer("output.checkpoint_every");
  const auto checkpoint = [&]() {
    PlungeCheckpoint ck;
    ck.solver_settings = settings.str();
    ck.shell_time = shell.committed().time;
    ck.body_time = structure_side.time();
    ck.shell_q = shell.committed().q;
    ck.shell_v = shell.committed().v;
    ck.shell_a = shell.committed().a;
    ck.loads = stepper.step() > 0 ? stepper.loads() : VecX::Zero(6 * model.num_nodes());
    ck.fluid = solver.state();
    ck.centres = fluid_nd->deformation().centres();
    ck.coupled = stepper.state();
    ck.accelerator = acc->save();
    ck.rows = rows;
    ck.output_steps = output_steps;
    write_plunge_checkpoint(ck_file, fp, ck);
  };
  if (startup.active())
    log::info(
        "{}: start-up damping: ratio {} at {:.4g} Hz (a0 = {:.4g} 1/s) until t/T = {}, removed by t/T = {}",
        tag, startup.ratio, startup.frequency_hz, startup.mass_coefficient(0.0), startup.hold * p.f,
        startup.end_time() * p.f);
  if (!resume) write_state(0, true);
  const long quarter = p.steps_per_period % 4 == 0 ? p.steps_per_period / 4 : 0;
  const long last_period = p.steps - p.steps_per_period;
  Progress progress(tag, p.steps - stepper.step());
  const long first = stepper.step();
  // Wall time per step and its split (this run's steps only: not part of the checkpoint).
  io::CheckpointRows timing;
  for (long n = first + 1; n <= p.steps; ++n) {
    fluid_nd->reset_timings();
    timed_structure.reset();
    const auto step_start = std::chrono::steady_clock::now();
    set_damping(static_cast<double>(n) * p.dt);
    const CoupledStepReport rep = stepper.advance();
    {
      const FluidTimings& ft = fluid_nd->timings();
      const double wall = seconds_since(step_start), shell_s = timed_structure.seconds();
      timing.push_back({static_cast<double>(n), wall, ft.flow, ft.deformation, ft.loads, ft.mapping, shell_s,
                        wall - ft.flow - ft.deformation - ft.loads - ft.mapping - shell_s, ft.flow_residual,
                        ft.flow_preconditioner});
    }
    const double t = static_cast<double>(n) * p.dt;
    const auto u = shell.displacements();
    double tip_z = 0.0;
    for (int a : tip) tip_z += u[static_cast<std::size_t>(a)].z();
    tip_z /= static_cast<double>(tip.size());
    const double root_z = plunge->displacement(t).z();
    const fluid::LoadTotals& tot = fluid_nd->last_totals();
    const fluid::LoadCoefficients k = fluid::coefficients(tot, ref);
    const Vec3 f_si = in.units.force() * tot.force, m_si = in.units.moment() * tot.moment;
    rows.push_back({static_cast<double>(n), t, root_z, tip_z, tip_z - root_z, f_si.x(), f_si.y(), f_si.z(),
                    m_si.x(), m_si.y(), m_si.z(), in.units.power() * tot.power, k.thrust, k.lift, k.power,
                    static_cast<double>(rep.subiterations), rep.residual_norm, rep.converged ? 1.0 : 0.0,
                    static_cast<double>(fluid_nd->last_report().inner_iterations),
                    fluid_nd->last_report().converged ? 1.0 : 0.0,
                    static_cast<double>(shell_side.last_report().iterations),
                    static_cast<double>(fluid_nd->last_deformation().centres),
                    // The seed's power coefficient (§5): the root's work against the fluid force,
                    // −F_z v_root / (½ρU³ c s); C_P above integrates the wall's own velocity.
                    -tot.force.z() * (plunge->velocity(t).z() / in.units.speed) / (0.5 * ref.area)});
    const bool quarter_output = quarter > 0 && n >= last_period && (n - last_period) % quarter == 0;
    if (in.vtk_every > 0 && n % in.vtk_every == 0)
      write_state(n, true);
    else if (quarter_output)
      write_state(n, false);
    if ((ck_every > 0 && n % ck_every == 0) || n == p.steps) checkpoint();
    progress.update(n - first, rep.residual_norm,
                    fmt::format("step {}/{}, sub {}, C_T {:.4f}, C_L {:.4f}, tip {:.4g} m", n, p.steps,
                                rep.subiterations, k.thrust, k.lift, tip_z - root_z));
  }
  progress.finish();
  // The checkpoint lists the regular (every N) outputs only, so that a run stopped at any
  // step and restarted writes the checkpoint of one that was not: the quarters of the
  // last period and the last state depend on where the run ends, and are added to this
  // run's series only.
  const auto written = [&](double s) {
    return std::find(output_steps.begin(), output_steps.end(), s) != output_steps.end() ||
           std::find(extra_steps.begin(), extra_steps.end(), s) != extra_steps.end();
  };
  if (!written(static_cast<double>(p.steps))) write_state(p.steps, false);
  std::vector<double> series = output_steps;
  series.insert(series.end(), extra_steps.begin(), extra_steps.end());
  std::sort(series.begin(), series.end());

  // ---- outputs (complete histories, also after a restart) ----
  {
    io::CsvWriter csv(out.file(tag + "_history.csv"), kHistoryColumns);
    for (const auto& row : rows) csv.row(row);
  }
  {
    io::CsvWriter csv(
        out.file(tag + "_timing.csv"),
        {"step", "wall_s", "fluid_flow_s", "fluid_deformation_s", "fluid_loads_s", "mapping_s", "shell_s",
         "coupling_other_s", "fluid_flow_residual_s", "fluid_flow_preconditioner_s"});
    std::vector<double> total(10, 0.0);
    for (const auto& row : timing) {
      csv.row(row);
      for (std::size_t k = 1; k < row.size(); ++k) total[k] += row[k];
    }
    if (!timing.empty())
      log::info(
          "{}: {} steps in {:.1f} s wall ({:.2f} s per step): fluid flow {:.1f} % (of which residuals "
          "{:.1f} %, AF-ADI preconditioner {:.1f} %), deformation {:.1f} %, loads {:.1f} %, mapping {:.1f} "
          "%, "
          "shell {:.1f} %, coupling and output {:.1f} %",
          tag, timing.size(), total[1], total[1] / static_cast<double>(timing.size()),
          100 * total[2] / total[1], 100 * total[8] / total[1], 100 * total[9] / total[1],
          100 * total[3] / total[1], 100 * total[4] / total[1], 100 * total[5] / total[1],
          100 * total[6] / total[1], 100 * total[7] / total[1]);
  }
  std::vector<io::PvdWriter::Entry> flow, shell_entries;
  for (double s : series) {
    flow.push_back({s * p.dt, fmt::format("{}_flow_{:06d}.vtm", tag, static_cast<long>(s)), 0});
    shell_entries.push_back({s * p.dt, fmt::format("{}_shell_{:06d}.vtu", tag, static_cast<long>(s)), 0});
  }
  io::write_pvd(out.file(tag + "_flow.pvd"), flow);
  io::write_pvd(out.file(tag + "_shell.pvd"), shell_entries);
  const double fit_start = static_cast<double>(p.steps) * p.dt - in.fit_periods / p.f;
  std::vector<double> ts, zroot, ztip, ct, cp, subs;
  for (const auto& r : rows) {
    subs.push_back(r[15]);
    if (r[17] == 0.0) ++sum.unconverged_steps;
    // The window (t_end − fit_periods/f, t_end]: exactly fit_periods × steps_per_period
    // samples; the step at the window's start is the previous period's last (counting
    // it too weighted one phase twice: −0.9 % in the highly flexible wing's mean C_T).
    if (r[1] <= fit_start + 1e-9 * p.dt) continue;
    ts.push_back(r[1]);
    zroot.push_back(r[2]);
    ztip.push_back(r[3]);
    ct.push_back(r[12]);
    cp.push_back(r[14]);
  }
  sum.steps = static_cast<int>(p.steps);
  sum.mean_thrust = mean_of(ct);
  sum.mean_power = mean_of(cp);
  sum.efficiency = sum.mean_power > 0.0 ? sum.mean_thrust / sum.mean_power : 0.0;
  sum.mean_subiterations = mean_of(subs);
  if (ts.size() >= 3 && in.z0 > 0.0) {
    const auto root = structure::first_harmonic(ts, zroot, omega);
    const auto tipf = structure::first_harmonic(ts, ztip, omega);
    sum.tip_amplitude_ratio = tipf[0] / root[0];
    sum.tip_phase_lag_deg = structure::phase_lag_deg(root[1], tipf[1]);
    const auto h = std::polar(sum.tip_amplitude_ratio, -sum.tip_phase_lag_deg * std::numbers::pi / 180.0);
    const structure::ModalEstimate wet = structure::modal_estimate_from_transmissibility(h, in.participation);
    if (wet.valid) {
      sum.wet_frequency_hz = p.f / wet.frequency_ratio;
      sum.wet_damping_ratio = wet.damping_ratio;
    }
  }
  if (sum.unconverged_steps > 0)
    log::warn("{}: {} of {} steps missed the coupling tolerance in {} sub-iterations", tag,
              sum.unconverged_steps, p.steps, in.coupling.max_subiterations);
  log::info(
      "{}: mean C_T {:.4f}, C_P {:.4f}, eta {:.3f}; tip amplitude ratio {:.4f}, phase lag {:.2f} deg ({}); "
      "{:.2f} sub-iterations per step",
      tag, sum.mean_thrust, sum.mean_power, sum.efficiency, sum.tip_amplitude_ratio, sum.tip_phase_lag_deg,
      sum.wet_frequency_hz > 0.0 ? fmt::format("wet first bending ~{:.3g} Hz, damping ratio {:.3g}",
                                               sum.wet_frequency_hz, sum.wet_damping_ratio)
                                 : std::string("no single-mode fit of the tip response"),
      sum.mean_subiterations);
  return sum;
}

}  // namespace

std::vector<PlungeRunSummary> run_fsi_plunge_case(const CaseFile& c, io::OutputDir& out, bool restart) {
  structure::ShellModel model = structure::build_shell_model(c, true);
  const PlungeInput in = read_plunge_input(c, model);
  const bool sweep = in.plans.size() > 1;
  if (restart && sweep) c.fail("motion.kG_list", "--restart is not supported for a kG sweep");
  std::vector<PlungeRunSummary> all;
  for (std::size_t i = 0; i < in.plans.size(); ++i)
    all.push_back(run_one(c, in, in.plans[i], sweep ? fmt::format("{}_kG{}", in.name, i + 1) : in.name, model,
                          out, restart));
  io::CsvWriter csv(
      out.file(in.name + "_summary.csv"),
      {"kG", "frequency_hz", "mean_C_T", "mean_C_P", "efficiency", "tip_amplitude_ratio", "tip_phase_lag_deg",
       "wet_frequency_hz_estimate", "wet_damping_ratio_estimate", "mean_subiterations", "unconverged_steps"});
  for (const auto& s : all)
    csv.row({s.kg, s.frequency_hz, s.mean_thrust, s.mean_power, s.efficiency, s.tip_amplitude_ratio,
             s.tip_phase_lag_deg, s.wet_frequency_hz, s.wet_damping_ratio, s.mean_subiterations,
             static_cast<double>(s.unconverged_steps)});
  out.commit();
  return all;
}

}  // namespace fsi::coupling
