#pragma once
// Case-file input shared by the fluid case types (fluid_steady, fluid_unsteady):
// the keys of [flow], [grid], [[bc]] and the spatial [numerics] are declared once
// here and read into the solver's objects, with the checks and messages of
// core/case_file (exit 2, naming file, key and value).
//   [flow]     mach, reynolds, inviscid, prandtl, gamma, reference_length, alpha, beta (deg)
//   [grid]     generator = box | bump_channel | flat_plate | cylinder | wing | plot3d, with sizes
//              (wing: level); plot3d: file plus [[grid.patch]] (block, face, type, name,
//              optional index range) and [[grid.interface]] (block_a, face_a, block_b, face_b,
//              ranges; type interface | periodic with a translation or a rotation)
//   [[bc]]     per patch name: isothermal, temperature, pressure (outflow)
//   [numerics] preconditioning, preconditioning_floor, kappa, limiter, limiter_k, entropy_fix

#include <cstdint>

#include <string>
#include "core/case_file.hpp"
#include "core/case_schema.hpp"

#include "fluid/boundary_conditions.hpp"
#include "fluid/dual_time.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/multiblock_grid.hpp"
#include "fluid/residual.hpp"

namespace fsi::fluid {

/// [flow], [grid], [[bc]] and the spatial-discretisation keys of [numerics].
/// `bc_table` names the [[bc]] array (fsi_plunge: "fluid_bc", its [[bc]] being the shell's).
void declare_fluid_input_keys(CaseSchema& schema, const std::string& bc_table = "bc");

/// [flow] → conditions (validated through make_free_stream; InputError naming the file).
FlowConditions read_flow_conditions(const CaseFile& c);
/// Heap bytes per cell (ghost layers included) of a fluid case: grid metrics,
/// residual work arrays, solver states (and the dual-time states when `unsteady`)
/// and output, from the data structures that hold them. For the memory check
/// before a grid is built.
std::uint64_t fluid_case_bytes_per_cell(bool viscous, bool unsteady);
/// Heap bytes the newton_krylov inner solver adds to that (dual_time_newton.cpp), held
/// from its first Newton step on: `fields` per cell, ghosts included (three work fields),
/// and `factors` per real cell (the ADI preconditioner's line factors, 3 × 75 entries in
/// double or float, and its D, 25 doubles); and `transient` per real cell during each GMRES solve (the basis
/// of krylov_vectors + 1 vectors and about 12 more solution-sized work vectors, gmres.cpp).
struct NewtonKrylovBytes {
  std::uint64_t fields = 0;
  std::uint64_t factors = 0;
  std::uint64_t transient = 0;
  /// Per cell, ghosts included, counting the real-cell parts per cell: an upper bound.
  std::uint64_t per_cell() const { return fields + factors + transient; }
};
NewtonKrylovBytes newton_krylov_bytes_per_cell(int krylov_vectors, bool single_precision_factors);
/// fluid_case_bytes_per_cell from the case: [flow] inviscid and, when `unsteady`, the
/// [inner] solver (newton_krylov: NewtonKrylovBytes::per_cell, with its krylov_vectors
/// and preconditioner_single_precision).
std::uint64_t fluid_case_bytes_per_cell(const CaseFile& c, bool unsteady);
/// [grid] → a finalized grid (InputError naming the key). A generated grid is
/// refused before it is built if it needs more than the available memory at
/// `bytes_per_cell` (fluid_case_bytes_per_cell).
MultiblockGrid read_grid(const CaseFile& c, std::uint64_t bytes_per_cell);
/// [numerics] preconditioning, MUSCL and Roe settings.
SpatialOptions read_spatial_options(const CaseFile& c);
/// numerics.adi (block | diagonal).
AdiForm read_adi_form(const CaseFile& c);
/// [inner] keys of the dual-time inner iterations (fluid_unsteady, fsi_plunge):
/// max_iterations, relative_tolerance, absolute_tolerance, cfl, cfl_start, cfl_ramp,
/// solver, krylov_vectors, krylov_tolerance, coarse_correction, rounding_floor, pseudo_time_length,
/// bdf1_first_step, fail_on_unconverged.
void declare_inner_keys(CaseSchema& schema);
/// Those keys with the physical step Δt (validated: InputError naming the file).
DualTimeOptions read_dual_time_options(const CaseFile& c, double dt, const std::string& label);
/// Applies the [[bc]] tables to the patches they name (InputError for an unknown name).
void apply_bc_tables(const CaseFile& c, const MultiblockGrid& grid, const FreeStream& fs,
                     BoundaryConditions& bcs, const std::string& bc_table = "bc");

}  // namespace fsi::fluid
