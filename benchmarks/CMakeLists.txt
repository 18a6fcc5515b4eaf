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
# fluid floor: dual time stepping on a deforming grid (step, grid-motion refresh)
fsi_add_benchmark(bench_dual_time SOURCES bench_dual_time.cpp LIBS fsi_fluid)
# coupling floor: RBF grid deformation vs volume nodes and centres
fsi_add_benchmark(bench_mesh_deformation SOURCES bench_mesh_deformation.cpp LIBS fsi_coupling)
