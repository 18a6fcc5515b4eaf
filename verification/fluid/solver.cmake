# Tests of the steady preconditioned Navier-Stokes solver (helper: fluidsolver).
fsi_add_test(test_block_tridiagonal SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_block_tridiagonal.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_manufactured_solution SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_manufactured_solution.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_residual SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_residual.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)
# MMS order study, one program per Mach number; `long` variants run 8^3..64^3.
foreach(_m IN ITEMS 05 005)
  if(_m STREQUAL "05")
    set(_mach 0.5)
  else()
    set(_mach 0.05)
  endif()
  # m05 also runs the study with van Albada's limiter (about 2 x 25 s on one core).
  fsi_add_test(test_mms_m${_m} SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mms.cpp
               LABELS verification TIMEOUT 300 LIBS fsi_fluid)
  target_compile_definitions(test_mms_m${_m} PRIVATE FSI_MMS_MACH=${_mach})
  add_test(NAME test_mms_m${_m}_long COMMAND test_mms_m${_m} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(test_mms_m${_m}_long PROPERTIES LABELS "verification;long" TIMEOUT 3600
                       ENVIRONMENT "OMP_NUM_THREADS=2;FSI_LONG_TESTS=1")
endforeach()
fsi_add_test(test_fluid_case SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_fluid_case.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_low_mach SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_low_mach.cpp
             LABELS verification TIMEOUT 120 LIBS fsi_fluid)
fsi_add_test(test_steady_solver SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_steady_solver.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_fluid)
fsi_add_test(test_boundary_conditions SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_boundary_conditions.cpp
             LABELS unit TIMEOUT 60 LIBS fsi_fluid)
