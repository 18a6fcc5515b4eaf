#pragma once
// The "fluid_steady" case: a steady preconditioned Navier-Stokes solution on a
// structured multi-block grid (seed §2.1), from a case file. Keys:
//   [flow]     mach, reynolds, prandtl, gamma, reference_length, alpha, beta (deg)
//   [grid]     generator = box | bump_channel | flat_plate | plot3d, with sizes;
//              plot3d: file plus [[grid.patch]] (block, face, type, name) and
//              [[grid.interface]] (block_a, face_a, block_b, face_b)
//   [[bc]]     per patch name: isothermal, temperature, pressure (outflow)
//   [numerics] preconditioning, kappa, limiter, entropy_fix, scheme, cfl, cfl_start, cfl_ramp, rk_stages
//   [solver]   max_iterations, residual_drop
//   [output]   vtk
// Outputs: <name>.vtm + <name>_<b>.vts (p, velocity, T, rho, Mach, Cp, vorticity) and
// <name>_residual.csv; a diverging run writes <name>_last_good.vtm before failing.

#include <cstdint>

#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/flow_field.hpp"
#include "fluid/multiblock_grid.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"
#include "io/output_dir.hpp"

namespace fsi::fluid {

/// Heap bytes per cell (ghost layers included) of a steady fluid case: grid
/// metrics, residual work arrays, solver states and output, from the data
/// structures that hold them. For the memory check before a grid is built.
std::uint64_t steady_case_bytes_per_cell(bool viscous);

void declare_fluid_steady_case(CaseSchema& schema);

/// Everything the case file defines, validated (InputError on any problem).
struct FluidSteadySetup {
  FlowConditions conditions;
  MultiblockGrid grid;
  SpatialOptions spatial;
  SteadyOptions steady;
  bool write_vtk = true;
};
FluidSteadySetup read_fluid_steady_case(const CaseFile& c);

/// Runs the case and writes its outputs into `out` (committed on success; on
/// divergence the last good state is written and committed, then the error rethrown).
void run_fluid_steady_case(const CaseFile& c, io::OutputDir& out);

/// Cell arrays for output: p, velocity (3), T, rho, Mach, Cp, vorticity (3) per block.
std::vector<Field> output_fields(const MultiblockGrid& grid, const FlowField& q, const FreeStream& fs);
/// Writes `vtm` (+ .vts per block) with the arrays of output_fields; returns the .vts paths.
std::vector<std::filesystem::path> write_flow_vtk(const std::filesystem::path& vtm,
                                                  const MultiblockGrid& grid, const FlowField& q,
                                                  const FreeStream& fs);

}  // namespace fsi::fluid
