#include "fluid/fluid_case.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/log.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/grid_quality.hpp"
#include "fluid/plot3d.hpp"
#include "fluid/vtk_structured.hpp"
#include "fluid/wing_grid.hpp"
#include "io/csv_writer.hpp"

namespace fsi::fluid {

void declare_fluid_steady_case(CaseSchema& s) {
  s.add(real_key("flow.mach", "free-stream Mach number M", "", std::nullopt)).required();
  s.add(real_key("flow.reynolds", "Reynolds number based on flow.reference_length", "", 1e4)).positive();
  s.add(bool_key("flow.inviscid", "Euler equations (ignores flow.reynolds)", false));
  s.add(real_key("flow.prandtl", "Prandtl number", "", 0.72)).positive();
  s.add(real_key("flow.gamma", "ratio of specific heats", "", 1.4));
  s.add(real_key("flow.reference_length", "length Re is based on, in grid units", "", 1.0)).positive();
  s.add(real_key("flow.alpha", "angle of attack (rotation of x towards z)", "deg", 0.0));
  s.add(real_key("flow.beta", "sideslip angle", "deg", 0.0));

  s.add(string_key("grid.generator", "grid source", "box",
                   {"box", "bump_channel", "flat_plate", "plot3d", "wing"}));
  s.add(string_key("grid.level", "wing: resolution level (coarse | medium | seed; fluid/wing_grid.hpp)",
                   "coarse"));
  s.add(integer_key("grid.ni", "cells in i (box, bump_channel; flat_plate: along the plate)", 16));
  s.add(integer_key("grid.nj", "cells in j", 16));
  s.add(integer_key("grid.nk", "cells in k", 1));
  s.add(real_array_key("grid.lengths", "box edge lengths (x, y, z)", "", 3,
                       std::vector<double>{1.0, 1.0, 1.0}));
  s.add(real_key("grid.distortion", "box: smooth interior distortion amplitude", "", 0.0)).range(0.0, 0.2);
  s.add(real_key("grid.bump_height", "bump_channel: bump height / channel height", "", 0.1)).range(0.0, 0.5);
  s.add(real_key("grid.first_height", "flat_plate: first cell height at the wall (0: tanh clustering)", "",
                 0.0))
      .non_negative();
  s.add(string_array_key(
      "grid.box_patches", "box: patch types of i_min, i_max, j_min, j_max, k_min, k_max",
      std::vector<std::string>{"farfield", "farfield", "farfield", "farfield", "farfield", "farfield"}));
  s.add(string_key("grid.file", "plot3d: multi-block whole-grid file (relative to the case file)", ""));
  s.add(table_array_key("grid.patch", "plot3d: boundary patch (a block face or an index range of it)"));
  s.add(integer_key("grid.patch[].block", "block index (0-based)", std::nullopt)).required();
  s.add(string_key("grid.patch[].face", "i_min | i_max | j_min | j_max | k_min | k_max", std::nullopt))
      .required();
  s.add(string_key("grid.patch[].type", "wall | farfield | symmetry | inflow | outflow", std::nullopt))
      .required();
  s.add(string_key("grid.patch[].name", "label used by [[bc]]", ""));
  s.add(real_array_key("grid.patch[].range",
                       "cell range [lo0, hi0, lo1, hi1) along the face's tangential directions in "
                       "ascending order (i-face: j, k; j-face: i, k; k-face: i, j); default the whole face",
                       "", 4));
  s.add(table_array_key("grid.interface", "plot3d: one-to-one or periodic connection of two face ranges"));
  s.add(string_key("grid.interface[].name", "label", ""));
  s.add(string_key("grid.interface[].type", "one-to-one interface or periodic pair", "interface",
                   {"interface", "periodic"}));
  s.add(real_array_key("grid.interface[].range_a", "cell range on face_a (as grid.patch[].range)", "", 4));
  s.add(real_array_key("grid.interface[].range_b", "cell range on face_b", "", 4));
  s.add(real_array_key("grid.interface[].translation", "periodic: x_b = x_a + translation", "", 3,
                       std::vector<double>{0.0, 0.0, 0.0}));
  s.add(real_key("grid.interface[].rotation_angle",
                 "periodic: x_b = x_a rotated by this angle about rotation_axis through rotation_origin "
                 "(instead of a translation; velocity components are rotated in the exchange)",
                 "deg", 0.0))
      .range(-360.0, 360.0);
  s.add(real_array_key("grid.interface[].rotation_axis", "periodic: rotation axis (right-hand rule)", "", 3,
                       std::vector<double>{0.0, 0.0, 1.0}));
  s.add(real_array_key("grid.interface[].rotation_origin", "periodic: a point on the rotation axis", "", 3,
                       std::vector<double>{0.0, 0.0, 0.0}));
  s.add(integer_key("grid.interface[].block_a", "first block", std::nullopt)).required();
  s.add(string_key("grid.interface[].face_a", "face of the first block", std::nullopt)).required();
  s.add(integer_key("grid.interface[].block_b", "second block", std::nullopt)).required();
  s.add(string_key("grid.interface[].face_b", "face of the second block", std::nullopt)).required();

  s.add(table_array_key("bc", "boundary-condition settings of the patches named `name`"));
  s.add(string_key("bc[].name", "patch name", std::nullopt)).required();
  s.add(bool_key("bc[].isothermal", "wall: isothermal (else adiabatic)", false));
  s.add(real_key("bc[].temperature", "wall temperature / T_inf (isothermal)", "", 1.0)).positive();
  s.add(real_key("bc[].pressure", "outflow static pressure / p_inf", "", 1.0)).positive();

  s.add(bool_key("numerics.preconditioning", "Weiss-Smith low-Mach preconditioning", true));
  s.add(real_key("numerics.preconditioning_floor", "reference velocity floor U_r >= value |u_inf|", "", 0.5))
      .range(0.0, 1.0e3);
  s.add(real_key("numerics.kappa", "MUSCL kappa", "", 1.0 / 3.0)).range(-1.0, 1.0);
  s.add(real_key("numerics.limiter_k", "van Albada eps = (K h)^3: K", "", 1.0)).range(0.0, 1.0e3);
  s.add(string_key("numerics.limiter", "MUSCL limiter", "van_albada", {"van_albada", "none", "first_order"}));
  s.add(real_key("numerics.entropy_fix", "Harten entropy fix fraction on u' +- c'", "", 0.0)).range(0.0, 1.0);
  s.add(string_key("numerics.scheme", "pseudo-time scheme", "adi", {"adi", "rk"}));
  s.add(real_key("numerics.cfl", "final pseudo-time CFL", "", 5.0)).positive();
  s.add(real_key("numerics.cfl_start", "initial CFL (geometric ramp)", "", 1.0)).positive();
  s.add(integer_key("numerics.cfl_ramp", "iterations of the CFL ramp", 50));
  s.add(integer_key("numerics.rk_stages", "stages of the explicit scheme", 4));

  s.add(integer_key("solver.max_iterations", "pseudo-time iterations at most", 2000));
  s.add(real_key("solver.residual_drop", "stop when the continuity residual dropped by this factor", "",
                 1e-10))
      .open_range(0.0, 1.0);
  s.add(bool_key("output.vtk", "write <name>.vtm with the flow field", true));
}

namespace {

MultiblockGrid make_grid(const CaseFile& c) {
  const std::string gen = c.string("grid.generator");
  auto count = [&](const std::string& key) {
    const long v = c.integer(key);
    if (v < 1 || v > 100000) c.fail(key, "must be an integer in [1, 100000]");
    return static_cast<int>(v);
  };
  if (gen == "box") {
    BoxSpec b;
    b.ni = count("grid.ni");
    b.nj = count("grid.nj");
    b.nk = count("grid.nk");
    const auto l = c.reals("grid.lengths");
    for (double v : l)
      if (!(v > 0)) c.fail("grid.lengths", "every length must be > 0");
    b.lx = l[0];
    b.ly = l[1];
    b.lz = l[2];
    b.distortion = c.real("grid.distortion");
    const auto types = c.strings("grid.box_patches");
    if (types.size() != 6)
      c.fail("grid.box_patches", "needs 6 entries (i_min, i_max, j_min, j_max, k_min, k_max)");
    for (std::size_t f = 0; f < 6; ++f) {
      try {
        (void)bc_kind_from_patch_type(types[f]);
      } catch (const InputError& e) {
        c.fail("grid.box_patches", e.what());
      }
      b.patch_types[f] = types[f];
    }
    return cartesian_box(b);
  }
  if (gen == "bump_channel") {
    BumpChannelSpec b;
    b.ni = count("grid.ni");
    b.nj = count("grid.nj");
    b.nk = count("grid.nk");
    b.bump_height = c.real("grid.bump_height") * b.height;
    return bump_channel(b);
  }
  if (gen == "wing") {
    try {
      return wing_grid(wing_level(c.string("grid.level")));
    } catch (const InputError& e) {
      c.fail("grid.level", e.what());
    }
  }
  if (gen == "flat_plate") {
    FlatPlateSpec p;
    p.ni_plate = count("grid.ni");
    p.ni_upstream = std::max(2, p.ni_plate / 4);
    p.nj = count("grid.nj");
    p.nk = count("grid.nk");
    p.first_height = c.real("grid.first_height");
    return flat_plate(p);
  }
  // plot3d
  c.require("grid.file", "grid.generator = \"plot3d\"");
  MultiblockGrid g;
  try {
    for (auto& b : structured_blocks(read_plot3d(c.path("grid.file")))) g.add_block(std::move(b));
  } catch (const InputError& e) {
    const std::string file = c.path("grid.file").string();
    const std::string what = e.what();
    if (what.find(file) != std::string::npos) throw;  // the reader's messages name the file
    throw InputError(fmt::format("{}: {}", file, what));
  }
  const auto face_of = [&](const CaseNode& n, const std::string& key) {
    try {
      return parse_face(n.string(key));
    } catch (const InputError& e) {
      n.fail(key, e.what());
    }
  };
  const auto block_of = [&](const CaseNode& n, const std::string& key) {
    const long b = n.integer(key);
    if (b < 0 || b >= g.block_count())
      n.fail(key, fmt::format("the grid has blocks 0..{}", g.block_count() - 1));
    return static_cast<int>(b);
  };
  // Ranges and their checks (inside the face, no overlap) are the grid's; the
  // message is prefixed with the entry so that the user finds it.
  const auto entry_error = [&](const char* table, std::size_t n, const std::string& name,
                               const InputError& e) {
    return InputError(fmt::format("{}: [[{}]] entry {}{}: {}", c.file().string(), table, n + 1,
                                  name.empty() ? "" : fmt::format(" ('{}')", name), e.what()));
  };
  const auto range_of = [&](const CaseNode& n, const std::string& key) -> std::optional<PatchRange> {
    if (!n.has(key)) return std::nullopt;
    const auto v = n.reals(key);
    PatchRange r;
    for (std::size_t q = 0; q < 4; ++q)
      if (!(v[q] >= 0 && v[q] <= 1e8) || v[q] != std::floor(v[q]))
        n.fail(key, "entries must be cell indices (integers >= 0): [lo0, hi0, lo1, hi1]");
    r.lo = {static_cast<int>(v[0]), static_cast<int>(v[2])};
    r.hi = {static_cast<int>(v[1]), static_cast<int>(v[3])};
    return r;
  };
  const auto patches = c.tables("grid.patch");
  for (std::size_t n = 0; n < patches.size(); ++n) {
    const auto& p = patches[n];
    const std::string type = p.string("type");
    try {
      const BcKind kind = bc_kind_from_patch_type(type);
      if (kind == BcKind::connection) p.fail("type", "use [[grid.interface]] for interfaces");
    } catch (const InputError& e) {
      p.fail("type", e.what());
    }
    const auto range = range_of(p, "range");
    const int block = block_of(p, "block");
    const Face face = face_of(p, "face");
    try {
      g.add_boundary(block, face, type, p.string("name"), range);
    } catch (const InputError& e) {
      throw entry_error("grid.patch", n, p.string("name"), e);
    }
  }
  const auto interfaces = c.tables("grid.interface");
  for (std::size_t n = 0; n < interfaces.size(); ++n) {
    const auto& i = interfaces[n];
    const auto ra = range_of(i, "range_a");
    const auto rb = range_of(i, "range_b");
    const int ba = block_of(i, "block_a"), bb = block_of(i, "block_b");
    const Face fa = face_of(i, "face_a"), fb = face_of(i, "face_b");
    const std::string name = i.string("name");
    try {
      if (i.string("type") == "periodic") {
        const auto t = i.reals("translation");
        const double angle = i.real("rotation_angle");
        PeriodicTransform map = PeriodicTransform::shift(Vec3(t[0], t[1], t[2]));
        if (angle != 0.0) {
          if (map.translation.norm() > 0.0)
            i.fail("rotation_angle", "give either a translation or a rotation, not both");
          const auto ax = i.reals("rotation_axis");
          const auto o = i.reals("rotation_origin");
          if (!(Vec3(ax[0], ax[1], ax[2]).norm() > 0.0)) i.fail("rotation_axis", "must be a non-zero vector");
          map = PeriodicTransform::rotation_about(Vec3(ax[0], ax[1], ax[2]), angle * std::numbers::pi / 180.0,
                                                  Vec3(o[0], o[1], o[2]));
        }
        g.connect_periodic(ba, fa, ra, bb, fb, rb, map, name);
      } else {
        g.connect(ba, fa, ra, bb, fb, rb, name);
      }
    } catch (const InputError& e) {
      throw entry_error("grid.interface", n, name, e);
    }
  }
  try {
    g.finalize();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: [grid] (patches of {}): {}", c.file().string(),
                                 c.path("grid.file").string(), e.what()));
  }
  return g;
}

}  // namespace

FluidSteadySetup read_fluid_steady_case(const CaseFile& c) {
  FluidSteadySetup s;
  s.conditions.mach = c.real("flow.mach");
  if (!(s.conditions.mach > 0.0) || !std::isfinite(s.conditions.mach))
    c.fail("flow.mach", "must be > 0 (the solver is non-dimensionalised with M_inf)");
  s.conditions.reynolds =
      c.boolean("flow.inviscid") ? std::numeric_limits<double>::infinity() : c.real("flow.reynolds");
  s.conditions.prandtl = c.real("flow.prandtl");
  s.conditions.gamma = c.real("flow.gamma");
  s.conditions.reference_length = c.real("flow.reference_length");
  s.conditions.angle_of_attack_deg = c.real("flow.alpha");
  s.conditions.sideslip_deg = c.real("flow.beta");
  try {
    (void)make_free_stream(s.conditions);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: [flow]: {}", c.file().string(), e.what()));
  }
  s.grid = make_grid(c);
  s.spatial.set_preconditioning(c.boolean("numerics.preconditioning"));
  s.spatial.preconditioner.free_stream_fraction = c.real("numerics.preconditioning_floor");
  s.spatial.muscl.kappa = c.real("numerics.kappa");
  s.spatial.muscl.limiter_k = c.real("numerics.limiter_k");
  const std::string lim = c.string("numerics.limiter");
  s.spatial.muscl.limiter =
      lim == "none" ? Limiter::none : (lim == "first_order" ? Limiter::first_order : Limiter::van_albada);
  s.spatial.roe.entropy_fraction = c.real("numerics.entropy_fix");
  s.steady.scheme = c.string("numerics.scheme") == "rk" ? PseudoTimeScheme::rk : PseudoTimeScheme::adi;
  s.steady.cfl = c.real("numerics.cfl");
  s.steady.cfl_start = std::min(c.real("numerics.cfl_start"), s.steady.cfl);
  s.steady.cfl_ramp = static_cast<int>(c.integer("numerics.cfl_ramp"));
  s.steady.rk_stages = static_cast<int>(c.integer("numerics.rk_stages"));
  s.steady.max_iterations = static_cast<int>(c.integer("solver.max_iterations"));
  s.steady.residual_drop = c.real("solver.residual_drop");
  try {
    validate(s.steady);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: [numerics]/[solver]: {}", c.file().string(), e.what()));
  }
  s.write_vtk = c.boolean("output.vtk");
  return s;
}

std::vector<Field> output_fields(const MultiblockGrid& grid, const FlowField& q, const FreeStream& fs) {
  std::vector<Field> out;
  const double qinf = 0.5 * fs.density * fs.velocity.squaredNorm();
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    const auto& lay = blk.layout();
    Field f = blk.make_field(12);  // p, u, v, w, T, rho, Mach, Cp, wx, wy, wz, (spare: |w|)
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const std::ptrdiff_t c = lay.index(i, j, k);
          const Vec5 qc = cell_q(q.block(b), c);
          double* o = f.cell(c);
          for (int v = 0; v < 5; ++v) o[v] = qc[v];
          o[5] = density(qc, fs.gas);
          o[6] = mach_number(qc, fs.gas);
          o[7] = (qc[kP] - fs.pressure) / qinf;
          // vorticity by the gradient theorem on the cell: ω = (1/V) Σ S × u_f,
          // u_f the mean of the two cells at each face (ghosts filled).
          Vec3 w = Vec3::Zero();
          for (int d = 0; d < 3; ++d) {
            const std::ptrdiff_t s = lay.stride(d);
            const Vec3 ul = 0.5 * (velocity(cell_q(q.block(b), c - s)) + velocity(qc));
            const Vec3 uh = 0.5 * (velocity(cell_q(q.block(b), c + s)) + velocity(qc));
            w += blk.face_vectors(d)[static_cast<std::size_t>(c + s)].cross(uh) -
                 blk.face_vectors(d)[static_cast<std::size_t>(c)].cross(ul);
          }
          w /= blk.volume(i, j, k);
          o[8] = w[0];
          o[9] = w[1];
          o[10] = w[2];
          o[11] = w.norm();
        }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<std::filesystem::path> write_flow_vtk(const std::filesystem::path& vtm,
                                                  const MultiblockGrid& grid, const FlowField& q,
                                                  const FreeStream& fs) {
  const auto fields = output_fields(grid, q, fs);
  std::vector<std::vector<VtkCellArray>> arrays;
  for (const auto& f : fields)
    arrays.push_back({{"p", &f, 0, 1},
                      {"velocity", &f, 1, 3},
                      {"T", &f, 4, 1},
                      {"rho", &f, 5, 1},
                      {"Mach", &f, 6, 1},
                      {"Cp", &f, 7, 1},
                      {"vorticity", &f, 8, 3}});
  return write_vtm(vtm, grid, arrays);
}

void run_fluid_steady_case(const CaseFile& c, io::OutputDir& out) {
  FluidSteadySetup s = read_fluid_steady_case(c);
  const FreeStream fs = make_free_stream(s.conditions);
  BoundaryConditions bcs(s.grid, fs, s.spatial.preconditioner);
  for (const auto& b : c.tables("bc")) {
    const std::string name = b.string("name");
    int p = -1;
    for (int i = 0; i < static_cast<int>(s.grid.patches().size()); ++i)
      if (s.grid.patches()[static_cast<std::size_t>(i)].name == name) p = i;
    if (p < 0) b.fail("name", "no grid patch has this name");
    PatchCondition pc = bcs.patch(p);
    pc.isothermal = b.boolean("isothermal");
    pc.wall_temperature = b.real("temperature") * fs.temperature;
    pc.outflow_pressure = b.real("pressure") * fs.pressure;
    bcs.set_by_name(name, pc);
  }
  Residual residual(s.grid, fs.gas, s.spatial);
  FlowField q(s.grid, fs.primitive);
  const std::string name = c.string("case.name");
  s.steady.label = name;
  s.steady.on_failure = [&](const FlowField& good, const CellLocation& loc, int it) {
    log::error("{}: diverged near {}; writing the state of iteration {} to {}_last_good.vtm", name,
               loc.text(), it, name);
    for (const auto& f : write_flow_vtk(out.file(name + "_last_good.vtm"), s.grid, good, fs))
      (void)out.file(f.filename().string());  // register the .vts files for commit()
    out.commit();
  };
  log::info("{}: {} blocks, {} cells, M = {}, Re = {}", name, s.grid.block_count(), s.grid.cell_count(),
            s.conditions.mach, s.conditions.reynolds);
  log::info("{}: {}", name, quality_report(grid_quality(s.grid)));
  const bool has_wall = std::any_of(s.grid.patches().begin(), s.grid.patches().end(),
                                    [](const BoundaryPatch& p) { return p.type == "wall"; });
  if (has_wall && std::isfinite(s.conditions.reynolds))
    log::info("{}: {}", name,
              wall_spacing_report(
                  wall_spacing(s.grid, {}, s.conditions.reynolds, s.conditions.reference_length, fs.velocity),
                  s.conditions.reynolds));
  const SteadyResult r = solve_steady(bcs, residual, q, s.steady);
  {
    io::CsvWriter csv(out.file(name + "_residual.csv"),
                      {"iteration", "continuity", "x_momentum", "y_momentum", "z_momentum", "energy"});
    for (std::size_t i = 0; i < r.history.size(); ++i) {
      const Vec5& h = r.history[i];
      csv.row({static_cast<double>(i), h[0], h[1], h[2], h[3], h[4]});
    }
  }
  if (s.write_vtk)
    for (const auto& f : write_flow_vtk(out.file(name + ".vtm"), s.grid, q, fs))
      (void)out.file(f.filename().string());
  if (!r.converged)
    log::warn("{}: not converged after {} iterations (residual drop {:.3e})", name, r.iterations, r.drop);
  out.commit();
}

}  // namespace fsi::fluid
