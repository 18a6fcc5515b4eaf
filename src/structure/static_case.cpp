#include "structure/static_case.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/memory_budget.hpp"
#include "io/csv_writer.hpp"
#include "io/gmsh_reader.hpp"
#include "io/surface_mesher.hpp"
#include "io/vtk_writer.hpp"
#include "structure/arc_length.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/loads.hpp"
#include "structure/shell_model.hpp"
#include "structure/sparse_solver.hpp"
#include "structure/static_solver.hpp"

namespace fsi::structure {

void declare_load_keys(CaseSchema& s) {
  s.add(table_array_key("load", "loads at load factor 1"));
  s.add(string_key(
            "load[].type",
            "point: force on nodes; moment: moment on nodes (fixed axes); line: force per length on an edge "
            "group; pressure: per area on an element group, along the element normal; self_weight: density "
            "× thickness × value (gravity)",
            std::nullopt, {"point", "moment", "line", "pressure", "self_weight"}))
      .required();
  s.add(string_key("load[].group",
                   "mesh group (node group for point/moment, edge group for line, element group "
                   "for pressure; \"all\" = every node/element)",
                   "all"));
  s.add(real_array_key(
      "load[].value", "vector of the load: N (point), N·m (moment), N/m (line), m/s^2 (self_weight)", "", 3));
  s.add(real_key("load[].pressure", "pressure (type = \"pressure\"), positive along the element normal", "Pa",
                 std::nullopt));
  s.add(string_key("load[].distribution",
                   "point/moment: value per node, or total split equally over the nodes", "per_node",
                   {"per_node", "total"}));
  s.add(bool_key("load[].follower", "pressure follows the deformed surface (normal and area)", false));
}

void declare_mesh_keys(CaseSchema& s) {
  s.add(string_key("mesh.type", "where the triangle mesh comes from", "plate", {"plate", "gmsh"}));
  s.add(string_key("mesh.file", "gmsh 4.1 ASCII mesh (mesh.type = \"gmsh\"), relative to the case file", ""));
  s.add(real_key("mesh.lx",
                 "plate length along x (mesh.type = \"plate\"); plate lies in z = 0 from the origin", "m",
                 1.0))
      .positive();
  s.add(real_key("mesh.ly", "plate width along y (mesh.type = \"plate\")", "m", 1.0)).positive();
  s.add(integer_key("mesh.nx", "plate cells along x (two triangles each)", 8)).range(1, 100000);
  s.add(integer_key("mesh.ny", "plate cells along y", 2)).range(1, 100000);
  s.add(string_key("mesh.diagonal", "how plate cells are cut into triangles", "right",
                   {"right", "left", "cross"}));
}

void declare_static_case(CaseSchema& s) {
  declare_mesh_keys(s);
  // material
  s.add(real_key("material.E", "Young's modulus", "Pa", std::nullopt)).positive().required();
  s.add(real_key("material.nu", "Poisson ratio", "", 0.3)).open_range(-1.0, 0.5);
  s.add(real_key("material.thickness", "shell thickness", "m", std::nullopt)).positive().required();
  s.add(real_key("material.density", "mass density (self-weight)", "kg/m^3", 0.0)).non_negative();
  // boundary conditions
  s.add(table_array_key("bc", "supports and prescribed values on node/edge/element groups"));
  s.add(string_key("bc[].group", "mesh group the condition applies to (its nodes)", std::nullopt)).required();
  s.add(string_key(
      "bc[].type",
      "clamped: all 6 DOFs 0; pinned: translations 0; symmetry_x|y|z: normal translation and the two "
      "in-plane rotations 0; prescribed: the given ux..rz (reached at load factor 1)",
      "clamped", bc_type_names()));
  for (const char* d : {"ux", "uy", "uz"})
    s.add(real_key(std::string("bc[].") + d, std::string("prescribed ") + d + " (type = \"prescribed\")", "m",
                   std::nullopt));
  for (const char* d : {"rx", "ry", "rz"})
    s.add(real_key(std::string("bc[].") + d,
                   std::string("prescribed rotation ") + d + " (type = \"prescribed\")", "rad",
                   std::nullopt));
  declare_load_keys(s);
  // solver
  s.add(string_key("solver.type",
                   "linear: one linear solve; newton: load steps with Newton-Raphson; arc_length: "
                   "Crisfield cylindrical arc length (limit points, snap-through)",
                   "newton", {"linear", "newton", "arc_length"}));
  s.add(real_key("solver.load_factor", "final load factor (loads and prescribed values are multiplied by it)",
                 "", 1.0));
  s.add(integer_key("solver.steps", "newton: equal load steps; arc_length: maximum number of steps", 10))
      .range(1, 1000000);
  s.add(integer_key("solver.max_iterations", "Newton iterations per step", 25)).range(1, 10000);
  s.add(real_key("solver.tol_residual", "convergence: |r| / |λ q| (relative residual norm)", "", 1e-8))
      .positive();
  s.add(real_key("solver.tol_energy", "convergence: |δuᵀ r| / |δu₀ᵀ r₀| (relative energy norm)", "", 1e-16))
      .positive();
  s.add(integer_key("solver.max_cuts", "successive halvings of a failing step before giving up", 6))
      .range(0, 60);
  s.add(real_key("solver.arc_initial_increment", "arc_length: load-factor increment of the first step", "",
                 0.05))
      .positive();
  s.add(integer_key("solver.arc_desired_iterations", "arc_length: iterations per step the arc length aims at",
                    5))
      .range(1, 1000);
  s.add(real_key("solver.arc_max_growth", "arc_length: largest growth factor of the arc length per step", "",
                 2.0))
      .range(1.0, 100.0);
  // output
  s.add(integer_key("output.vtk_every", "write a .vtu every N converged steps (0: only the first and last)",
                    1))
      .range(0, 1000000);
  s.add(table_array_key("output.point", "points whose displacement goes to <name>_history.csv"));
  s.add(string_key("output.point[].name", "column prefix in the history file", std::nullopt)).required();
  s.add(string_key("output.point[].group", "mean displacement of this group's nodes", ""));
  s.add(
      real_array_key("output.point[].coordinates", "the node nearest to these initial coordinates", "m", 3));
}

namespace {

Vec3 vec3(const CaseNode& n, const std::string& key, const std::string& why) {
  n.require(key, why);
  const auto v = n.reals(key);
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace

void add_case_loads(const CaseFile& c, LoadSet& loads, double mass_per_area) {
  const std::string where = c.file().string();
  for (const auto& node : c.tables("load")) {
    const std::string type = node.string("type");
    const std::string group = node.string("group");
    const auto dist = node.string("distribution") == "total" ? Distribution::total : Distribution::per_node;
    const std::string need = fmt::format("for a load of type \"{}\"", type);
    try {
      if (type == "point") {
        loads.add_point_force(group, vec3(node, "value", need), dist);
      } else if (type == "moment") {
        loads.add_point_moment(group, vec3(node, "value", need), dist);
      } else if (type == "line") {
        loads.add_line_load(group, vec3(node, "value", need));
      } else if (type == "pressure") {
        node.require("pressure", need);
        loads.add_pressure(group, node.real("pressure"), node.boolean("follower"));
      } else if (type == "self_weight") {
        if (mass_per_area == 0.0) node.fail("type", "self_weight needs material.density > 0");
        loads.add_self_weight(vec3(node, "value", need));
      }
    } catch (const InputError& e) {
      const std::string m = e.what();
      if (m.find(where) == 0) throw;
      throw InputError(fmt::format("{} {}: {}", where, node.display_path("group"), m));
    }
  }
}

io::TriMesh build_case_mesh(const CaseFile& c) {
  if (c.string("mesh.type") == "gmsh") {
    c.require("mesh.file", "when mesh.type = \"gmsh\"");
    const auto file = c.path("mesh.file");
    if (c.string("mesh.file").empty()) c.fail("mesh.file", "is empty; give the gmsh mesh file");
    if (!std::filesystem::exists(file))
      c.fail("mesh.file", fmt::format("mesh file '{}' does not exist", file.string()));
    return io::read_gmsh(file);
  }
  io::PlateParams p;
  p.lx = c.real("mesh.lx");
  p.ly = c.real("mesh.ly");
  p.nx = static_cast<int>(c.integer("mesh.nx"));
  p.ny = static_cast<int>(c.integer("mesh.ny"));
  p.diagonal = io::parse_diagonal(c.string("mesh.diagonal"));
  // Lower bound of the memory a plate case needs, per node: 6 dofs coupled to
  // itself and 6 neighbours (7 x 36 stiffness entries of 8 + 4 bytes in a
  // compressed-column matrix), at least as much again in the sparse factor,
  // plus the mesh (coordinates, two triangles, tag).
  constexpr std::uint64_t kBytesPerNode = 2 * 7 * 36 * (8 + 4) + 24 + 2 * 12 + 4;
  const std::uint64_t nodes = checked_product(
      {static_cast<std::uint64_t>(p.nx) + 1, static_cast<std::uint64_t>(p.ny) + 1}, "[mesh] node count");
  require_memory(
      checked_product({nodes, kBytesPerNode}, "[mesh] memory"),
      fmt::format("{}: [mesh] plate {} x {} ({} nodes x at least {} bytes for the stiffness matrix and "
                  "its factor)",
                  c.file().string(), p.nx, p.ny, nodes, kBytesPerNode));
  io::TriMesh m = io::make_plate(p);
  m.source = fmt::format("{} [mesh] plate {}x{}", c.file().string(), p.nx, p.ny);
  return m;
}

std::vector<OutputPoint> read_output_points(const CaseFile& c, const ShellModel& model,
                                            const std::string& where) {
  std::vector<OutputPoint> points;
  for (const auto& node : c.tables("output.point")) {
    OutputPoint hp;
    hp.name = node.string("name");
    const bool by_group = !node.string("group").empty();
    if (by_group == node.has("coordinates"))
      node.fail("name", "give exactly one of 'group' or 'coordinates' for an output point");
    if (by_group) {
      try {
        hp.nodes = model.nodes_of_group(node.string("group"));
      } catch (const InputError& e) {
        throw InputError(fmt::format("{} {}: {}", where, node.display_path("group"), e.what()));
      }
    } else {
      const auto v = node.reals("coordinates");
      const Vec3 p(v[0], v[1], v[2]);
      int best = 0;
      double d = std::numeric_limits<double>::infinity();
      for (int i = 0; i < model.num_nodes(); ++i)
        if ((model.mesh().nodes[i] - p).norm() < d) {
          d = (model.mesh().nodes[i] - p).norm();
          best = i;
        }
      hp.nodes = {best};
      log::info("output point '{}': node {} at distance {:.3g} from the given coordinates", hp.name, best + 1,
                d);
    }
    points.push_back(std::move(hp));
  }
  return points;
}

StaticCaseSummary run_static_case(const CaseFile& c, io::OutputDir& out) {
  const std::string name = c.string("case.name");
  // ---------------- build and check everything; nothing is written yet ----------------
  io::TriMesh mesh = build_case_mesh(c);
  const std::string where = c.file().string();
  auto section = std::make_shared<IsotropicSection>(c.real("material.E"), c.real("material.nu"),
                                                    c.real("material.thickness"), c.real("material.density"),
                                                    where + " [material]");
  ShellModel model(std::move(mesh), section);

  const auto bcs = c.tables("bc");
  if (bcs.empty())
    throw InputError(
        fmt::format("{}: no [[bc]] given; a static model needs supports (e.g. [[bc]] group = \"xmin\", "
                    "type = \"clamped\")",
                    where));
  for (const auto& node : bcs) {
    BoundaryCondition bc;
    bc.group = node.string("group");
    bc.type = parse_bc_type(node.string("type"));
    bc.where = fmt::format("{} {}", where, node.display_path("").substr(0, node.display_path("").size() - 1));
    const char* names[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    for (int d = 0; d < 6; ++d)
      if (node.has(names[d])) {
        if (bc.type != BcType::prescribed)
          node.fail(names[d],
                    fmt::format("a value is only allowed with type = \"prescribed\" (type is \"{}\")",
                                to_string(bc.type)));
        bc.values[d] = node.real(names[d]);
      }
    apply(bc, model);
  }
  model.finalize();

  LoadSet loads(model);
  add_case_loads(c, loads, section->mass_per_area());
  if (loads.empty() && !model.has_nonzero_prescribed())
    throw InputError(
        fmt::format("{}: nothing loads the model: give a [[load]] or a prescribed [[bc]] value", where));

  const std::string solver_type = c.string("solver.type");
  if (solver_type == "arc_length" && model.has_nonzero_prescribed())
    c.fail("solver.type", "arc_length does not support prescribed non-zero [[bc]] values; use newton");

  const std::vector<OutputPoint> points = read_output_points(c, model, where);

  // Constrained enough? Factorise the tangent at rest (the linear stiffness).
  {
    VecX f;
    model.assemble_internal(f, true);
    SparseSolver probe(SparseSolver::Kind::lu, where + ": stiffness at rest");
    try {
      probe.factorize(model.assembler().matrix());
    } catch (const NumericalError& e) {
      throw InputError(
          fmt::format("{}: the model is not constrained enough: its stiffness matrix is singular, so "
                      "a rigid-body motion or mechanism is free; add or extend [[bc]] supports ({})",
                      where, e.what()));
    }
  }

  NewtonOptions no;
  no.steps = static_cast<int>(c.integer("solver.steps"));
  no.final_load_factor = c.real("solver.load_factor");
  no.max_iterations = static_cast<int>(c.integer("solver.max_iterations"));
  no.tol_residual = c.real("solver.tol_residual");
  no.tol_energy = c.real("solver.tol_energy");
  no.max_cuts = static_cast<int>(c.integer("solver.max_cuts"));
  if (no.final_load_factor == 0.0) c.fail("solver.load_factor", "must not be 0");
  validate(no);
  ArcLengthOptions ao;
  ao.final_load_factor = no.final_load_factor;
  ao.max_steps = no.steps;
  ao.max_iterations = no.max_iterations;
  ao.tol_residual = no.tol_residual;
  ao.tol_energy = no.tol_energy;
  ao.max_cuts = no.max_cuts;
  ao.initial_increment = c.real("solver.arc_initial_increment");
  ao.desired_iterations = static_cast<int>(c.integer("solver.arc_desired_iterations"));
  ao.max_growth = c.real("solver.arc_max_growth");
  validate(ao);
  if (solver_type == "linear" && no.final_load_factor != 1.0)
    c.fail("solver.load_factor", "the linear solver runs at load factor 1 only");

  // ---------------- output ----------------
  StaticCaseSummary summary;
  const long vtk_every = c.integer("output.vtk_every");
  io::PvdWriter pvd(out.file(name + ".pvd"));
  summary.files.push_back(name + ".pvd");
  std::vector<std::string> columns{"step", "load_factor", "iterations"};
  for (const auto& p : points)
    for (const char* comp : {"ux", "uy", "uz"}) columns.push_back(p.name + "_" + comp);
  io::CsvWriter history(out.file(name + "_history.csv"), columns);
  summary.files.push_back(name + "_history.csv");

  auto write_vtk = [&](int step, double lambda) {
    std::vector<Vec3> disp(model.num_nodes()), rot(model.num_nodes());
    for (int i = 0; i < model.num_nodes(); ++i) {
      disp[i] = model.displacement(i);
      rot[i] = model.rotation_vector(i);
    }
    std::vector<Vec3> nf(model.num_elements()), mf(model.num_elements());
    for (int e = 0; e < model.num_elements(); ++e) {
      const StressResultants r = model.resultants(e);
      nf[e] = r.membrane;
      mf[e] = r.bending;
    }
    const std::string file = fmt::format("{}_step_{:04d}.vtu", name, step);
    io::write_vtu(
        out.file(file), model.positions(), model.mesh().triangles,
        {io::VtkArray::vector("displacement", disp), io::VtkArray::vector("rotation_vector", rot)},
        {io::VtkArray::vector("membrane_force_NxxNyyNxy", nf), io::VtkArray::vector("moment_MxxMyyMxy", mf)});
    pvd.add(lambda, file);
    summary.files.push_back(file);
  };
  auto write_history = [&](int step, double lambda, int iterations) {
    std::vector<double> row{static_cast<double>(step), lambda, static_cast<double>(iterations)};
    for (const auto& p : points) {
      Vec3 u = Vec3::Zero();
      for (int n : p.nodes) u += model.displacement(n);
      u /= static_cast<double>(p.nodes.size());
      row.insert(row.end(), {u.x(), u.y(), u.z()});
    }
    history.row(row);
  };
  write_vtk(0, 0.0);
  write_history(0, 0.0, 0);

  ShellStaticSystem system(model, loads);
  int last_written = 0;
  double last_lambda = 0;
  int last_step = 0;
  const auto on_step = [&](const StepRecord& st) {
    write_history(st.step, st.load_factor, static_cast<int>(st.iterations.size()) - 1);
    last_lambda = st.load_factor;
    last_step = st.step;
    if (vtk_every > 0 && st.step % vtk_every == 0) {
      write_vtk(st.step, st.load_factor);
      last_written = st.step;
    }
  };
  StaticResult res;
  if (solver_type == "linear")
    res = solve_linear(system, on_step);
  else if (solver_type == "newton")
    res = solve_newton(system, no, on_step);
  else
    res = solve_arc_length(system, ao, on_step);
  if (last_written != last_step) write_vtk(last_step, last_lambda);

  summary.load_factor = res.load_factor;
  summary.steps = static_cast<int>(res.steps.size());
  summary.iterations = res.total_iterations;
  log::info("shell_static '{}': λ = {:.6g} in {} steps, {} iterations", name, res.load_factor, summary.steps,
            summary.iterations);
  return summary;
}

}  // namespace fsi::structure
