#include "fluid/fluid_case.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/log.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/fluid_case_input.hpp"
#include "fluid/grid_quality.hpp"
#include "fluid/vtk_structured.hpp"
#include "io/csv_writer.hpp"

namespace fsi::fluid {

void declare_fluid_steady_case(CaseSchema& s) {
  declare_fluid_input_keys(s);
  s.add(string_key("numerics.scheme", "pseudo-time scheme", "adi", {"adi", "rk"}));
  s.add(real_key("numerics.cfl", "final pseudo-time CFL", "", 5.0)).positive();
  s.add(real_key("numerics.cfl_start", "initial CFL (geometric ramp)", "", 1.0)).positive();
  s.add(integer_key("numerics.cfl_ramp", "iterations of the CFL ramp", 50)).range(0, 100000000);
  s.add(integer_key("numerics.rk_stages", "stages of the explicit scheme", 4)).range(1, 6);

  s.add(integer_key("solver.max_iterations", "pseudo-time iterations at most", 2000)).range(1, 100000000);
  s.add(real_key("solver.residual_drop", "stop when the continuity residual dropped by this factor", "",
                 1e-10))
      .open_range(0.0, 1.0);
  s.add(bool_key("output.vtk", "write <name>.vtm with the flow field", true));
}

FluidSteadySetup read_fluid_steady_case(const CaseFile& c) {
  FluidSteadySetup s;
  s.conditions = read_flow_conditions(c);
  s.grid = read_grid(c, fluid_case_bytes_per_cell(!c.boolean("flow.inviscid"), false));
  s.spatial = read_spatial_options(c);
  s.steady.scheme = c.string("numerics.scheme") == "rk" ? PseudoTimeScheme::rk : PseudoTimeScheme::adi;
  s.steady.adi_form = read_adi_form(c);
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
  apply_bc_tables(c, s.grid, fs, bcs);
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
