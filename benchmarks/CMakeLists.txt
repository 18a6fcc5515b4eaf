# Google Benchmark programs: build/release/bench/<name>; see README "Benchmarks".
function(fsi_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark benchmark::benchmark_main fsi_options fsi_core ${B_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

fsi_add_benchmark(bench_rotation SOURCES bench_rotation.cpp)

# structure floor
fsi_add_benchmark(bench_cr_shell SOURCES bench_cr_shell.cpp LIBS fsi_structure)
fsi_add_benchmark(bench_model SOURCES bench_model.cpp LIBS fsi_structure)
fsi_add_benchmark(bench_shell_dynamics SOURCES bench_shell_dynamics.cpp LIBS fsi_structure fsi_io)
# fluid floor: residual, ADI update, pseudo-time iteration
fsi_add_benchmark(bench_fluid SOURCES bench_fluid.cpp LIBS fsi_fluid)
# fluid floor: whole steady cases (bump, flat plate) to a 1e-8 residual drop, block vs diagonal ADI
fsi_add_benchmark(bench_fluid_cases SOURCES bench_fluid_cases.cpp LIBS fsi_fluid)
# fluid floor: dual time stepping on a deforming grid (step, grid-motion refresh)
fsi_add_benchmark(bench_dual_time SOURCES bench_dual_time.cpp LIBS fsi_fluid)
# fluid floor: GMRES's orthogonalisation per Arnoldi step, against Eigen's Householder GMRES
fsi_add_benchmark(bench_gmres SOURCES bench_gmres.cpp LIBS fsi_fluid)
# coupling floor: RBF grid deformation vs volume nodes and centres
fsi_add_benchmark(bench_mesh_deformation SOURCES bench_mesh_deformation.cpp LIBS fsi_coupling)

# Smoke test of every program (label `regression`): the quick set of each runs
# for one iteration (min time 0), so a benchmark that no longer builds, crashes
# or throws is found by ctest. No timing is asserted. The timeout is a hang guard: the
# 64³ dual-time set took over 120 s (measured) while two long runs shared the two
# cores, so 600 s.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/quick.txt _quick REGEX "^[a-z]")
set(_covered "")
foreach(_line IN LISTS _quick)
  string(REGEX MATCH "^([a-z_0-9]+) +(.+)$" _m "${_line}")
  set(_prog ${CMAKE_MATCH_1})
  add_test(NAME ${_prog}_runs COMMAND ${_prog} --benchmark_min_time=0 "--benchmark_filter=${CMAKE_MATCH_2}")
  # Google Benchmark exits 0 when the filter matches nothing: fail on its message instead,
  # so that a renamed benchmark cannot leave its smoke test passing with nothing run.
  set_tests_properties(${_prog}_runs PROPERTIES LABELS "regression" TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=2"
                       FAIL_REGULAR_EXPRESSION "Failed to match any benchmarks")
  list(APPEND _covered ${_prog})
endforeach()
get_property(_all DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(_t IN LISTS _all)
  if(_t MATCHES "^bench_" AND NOT _t IN_LIST _covered)
    message(FATAL_ERROR "benchmarks/quick.txt has no line for ${_t}")
  endif()
endforeach()
