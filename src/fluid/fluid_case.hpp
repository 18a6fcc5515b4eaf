#pragma once
// The "fluid_steady" case: a steady preconditioned Navier-Stokes solution on a
// structured multi-block grid (seed §2.1), from a case file. Keys: [flow], [grid],
// [[bc]] and the spatial [numerics] shared with fluid_unsteady (fluid_case_input.hpp),
// and its own
//   [numerics] scheme, cfl, cfl_start, cfl_ramp, rk_stages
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
