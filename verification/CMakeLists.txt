# Verification suite: one test program per unit, mirroring src/.
# fsi_add_test(<name> SOURCES <files...> LABELS <unit|verification|validation|regression> [long]
#              TIMEOUT <seconds> [LIBS <targets...>])
add_library(fsi_test_support STATIC support/report.cpp)
target_include_directories(fsi_test_support PUBLIC ${PROJECT_SOURCE_DIR}/verification ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_test_support PUBLIC GTest::gtest GTest::gtest_main fsi_core PRIVATE fsi_options)
target_compile_definitions(fsi_test_support PUBLIC FSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(fsi_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    message(FATAL_ERROR "fsi_add_test(${name}): every test needs a TIMEOUT")
  endif()
  if(NOT T_LABELS)
    message(FATAL_ERROR "fsi_add_test(${name}): every test needs LABELS")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE fsi_test_support fsi_options ${T_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "OMP_NUM_THREADS=2")
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(structure)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(app)

# The quick shipped case files, run through `fsi run` into the build tree (label
# `cases`): they must stay valid input for the current schema and run to the end
# (exit code 0). Not accuracy evidence — the tests named in each case file are.
# The slower cases (Heathcote sweeps, Sze nonlinear problems) run in the
# validation tests that read the same files.
foreach(case shell/rollup shell/cantilever_shear shell/scordelis_lo shell/pinched_cylinder
             shell/hemisphere_linear shell/strip_modes shell/strip_modes_tension
             shell/cantilever_step_load fluid/bump_low_mach fluid/cylinder_quick)
  string(REPLACE "/" "_" test_name "case_${case}")
  add_test(NAME ${test_name}
           COMMAND fsi run ${PROJECT_SOURCE_DIR}/cases/${case}.toml -o ${PROJECT_BINARY_DIR}/cases_out/${case})
  set_tests_properties(${test_name} PROPERTIES LABELS "cases" TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=2")
endforeach()

# Every shipped case file, the long ones included, against its schema (`fsi check`): an
# unknown, mistyped or out-of-range key in any of them fails here, in seconds.
file(GLOB_RECURSE shipped_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
list(SORT shipped_cases)
add_test(NAME cases_schema COMMAND fsi check ${shipped_cases})
set_tests_properties(cases_schema PROPERTIES LABELS "cases" TIMEOUT 60)
# A mistyped key is refused with the file and key named (exit 2).
file(WRITE ${PROJECT_BINARY_DIR}/cases_check/bad_key.toml "[case]\ntype = \"shell_static\"\nname = \"b\"\n[mesh]\ntype = \"plate\"\nnx = 2\nny = 2\nnxx = 3\n")
add_test(NAME cases_schema_names_a_bad_key
         COMMAND sh -c "$<TARGET_FILE:fsi> check ${PROJECT_BINARY_DIR}/cases_check/bad_key.toml 2>&1 | grep -q \"mesh.nxx\" && { $<TARGET_FILE:fsi> check ${PROJECT_BINARY_DIR}/cases_check/bad_key.toml; test $? -eq 2; }")
set_tests_properties(cases_schema_names_a_bad_key PROPERTIES LABELS "cases" TIMEOUT 60)

# `--restart` on a case type without checkpoints is an input error (exit 2), not a
# silent rerun from the start.
add_test(NAME case_restart_without_checkpoints_is_refused
         COMMAND sh -c "$<TARGET_FILE:fsi> run ${PROJECT_SOURCE_DIR}/cases/shell/rollup.toml --restart -o ${PROJECT_BINARY_DIR}/cases_out/restart_refused; test $? -eq 2")
set_tests_properties(case_restart_without_checkpoints_is_refused PROPERTIES LABELS "cases" TIMEOUT 60)
# `fsi mesh wing`: the coarse wing grid as Plot3D + its [grid] section, and a level
# that does not exist (a clear message, exit 2).
add_test(NAME mesh_wing_coarse
         COMMAND fsi mesh wing --level coarse -o ${PROJECT_BINARY_DIR}/mesh_out/wing_coarse.x)
set_tests_properties(mesh_wing_coarse PROPERTIES LABELS "cases" TIMEOUT 60)
add_test(NAME mesh_wing_unknown_level COMMAND fsi mesh wing --level fine -o ${PROJECT_BINARY_DIR}/mesh_out/x.x)
set_tests_properties(mesh_wing_unknown_level PROPERTIES LABELS "cases" TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "wing grid level 'fine' does not exist; allowed: coarse, medium, seed")
