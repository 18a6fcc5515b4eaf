# Fluid floor: one explicit source list, grouped by concern.
add_library(fsi_fluid STATIC
  # structured multi-block grids, generators and grid I/O
  structured_block.cpp
  multiblock_grid.cpp
  grid_generators.cpp
  plot3d.cpp
  vtk_structured.cpp
  wing_grid.cpp
  grid_quality.cpp
  # flow physics kernels of the preconditioned Navier-Stokes equations
  flow_conditions.cpp
  gas.cpp
  preconditioner.cpp
  roe.cpp
  reconstruction.cpp
  viscous.cpp
  # finite-volume residual and pseudo-time solvers
  manufactured_solution.cpp
  block_tridiagonal.cpp
  flow_field.cpp
  boundary_conditions.cpp
  residual.cpp
  local_time_step.cpp
  adi.cpp
  diagonal_adi.cpp
  explicit_rk.cpp
  steady_solver.cpp
  grid_motion.cpp
  gmres.cpp
  newton_krylov.cpp
  dual_time.cpp
  dual_time_newton.cpp
  dual_time_checkpoint.cpp
  # surface loads on wall patches
  surface_loads.cpp
  surface_pressure.cpp
  theodorsen.cpp
  # case driver
  fluid_case_input.cpp
  fluid_case.cpp
  unsteady_case.cpp
)
target_include_directories(fsi_fluid PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_fluid PUBLIC fsi_core fsi_io PRIVATE fsi_options)
