# One test program per unit, mirroring src/fluid.

# Tests of the structured grid units.
fsi_add_test(test_structured_block SOURCES test_structured_block.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_multiblock_grid SOURCES test_multiblock_grid.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_grid_generators SOURCES test_grid_generators.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_plot3d SOURCES test_plot3d.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_vtk_structured SOURCES test_vtk_structured.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_wing_grid SOURCES test_wing_grid.cpp
             LABELS verification TIMEOUT 120 LIBS fsi_fluid)
# Medium and seed levels (about 0.2 and 0.4 M cells).
add_test(NAME test_wing_grid_long COMMAND test_wing_grid WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(test_wing_grid_long PROPERTIES LABELS "verification;long" TIMEOUT 1800
                     ENVIRONMENT "OMP_NUM_THREADS=2;FSI_LONG_TESTS=1")
fsi_add_test(test_grid_quality SOURCES test_grid_quality.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)

# Tests of the flow physics kernels.
fsi_add_test(test_gas SOURCES test_gas.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_preconditioner SOURCES test_preconditioner.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_roe SOURCES test_roe.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_reconstruction SOURCES test_reconstruction.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_viscous SOURCES test_viscous.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)

# Tests of the steady preconditioned Navier-Stokes solver.
fsi_add_test(test_block_tridiagonal SOURCES test_block_tridiagonal.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_manufactured_solution SOURCES test_manufactured_solution.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_residual SOURCES test_residual.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)
# MMS order study, one program per Mach number; `long` variants run 8^3..64^3.
foreach(_m IN ITEMS 05 005)
  if(_m STREQUAL "05")
    set(_mach 0.5)
  else()
    set(_mach 0.05)
  endif()
  # m05 also runs the study with van Albada's limiter (about 2 x 25 s on one core).
  fsi_add_test(test_mms_m${_m} SOURCES test_mms.cpp
               LABELS verification TIMEOUT 300 LIBS fsi_fluid)
  target_compile_definitions(test_mms_m${_m} PRIVATE FSI_MMS_MACH=${_mach})
  add_test(NAME test_mms_m${_m}_long COMMAND test_mms_m${_m} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(test_mms_m${_m}_long PROPERTIES LABELS "verification;long" TIMEOUT 3600
                       ENVIRONMENT "OMP_NUM_THREADS=2;FSI_LONG_TESTS=1")
endforeach()
fsi_add_test(test_fluid_case_input SOURCES test_fluid_case_input.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_fluid_case SOURCES test_fluid_case.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_low_mach SOURCES test_low_mach.cpp
             LABELS verification TIMEOUT 120 LIBS fsi_fluid)
fsi_add_test(test_steady_solver SOURCES test_steady_solver.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_boundary_conditions SOURCES test_boundary_conditions.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_surface_loads SOURCES test_surface_loads.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_surface_pressure SOURCES test_surface_pressure.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)

# Tests of the unsteady solver on moving and deforming grids. test_dual_time_order runs ~90 s alone
# (the M 0.05 and M 0.005 Newton-Krylov order studies on 32² are most of it); its timeout allows a
# loaded machine.
fsi_add_test(test_grid_motion SOURCES test_grid_motion.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_theodorsen SOURCES test_theodorsen.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_gmres SOURCES test_gmres.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_newton_krylov SOURCES test_newton_krylov.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_dual_time SOURCES test_dual_time.cpp
             LABELS verification TIMEOUT 120 LIBS fsi_fluid)
fsi_add_test(test_dual_time_moving_wall SOURCES test_dual_time_moving_wall.cpp
             LABELS verification TIMEOUT 120 LIBS fsi_fluid)
fsi_add_test(test_dual_time_order SOURCES test_dual_time_order.cpp
             LABELS verification TIMEOUT 600 LIBS fsi_fluid)
fsi_add_test(test_adi SOURCES test_adi.cpp LABELS verification TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_diagonal_adi SOURCES test_diagonal_adi.cpp LABELS verification TIMEOUT 120 LIBS fsi_fluid)
fsi_add_test(test_local_time_step SOURCES test_local_time_step.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_unsteady_case SOURCES test_unsteady_case.cpp
             LABELS verification TIMEOUT 120 LIBS fsi_fluid)
# Units that had no test of their own (issue 8, item 15).
fsi_add_test(test_explicit_rk SOURCES test_explicit_rk.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_flow_conditions SOURCES test_flow_conditions.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_flow_field SOURCES test_flow_field.cpp LABELS unit TIMEOUT 60 LIBS fsi_fluid)
