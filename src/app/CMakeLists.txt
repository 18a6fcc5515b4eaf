add_executable(fsi
  main.cpp
  case_registry.cpp
  describe.cpp
  verify.cpp
  structure_cases.cpp
  dynamic_cases.cpp
  fluid_cases.cpp
  coupled_cases.cpp
  mesh_command.cpp
)
target_link_libraries(fsi PRIVATE fsi_core fsi_io fsi_structure CLI11::CLI11 tomlplusplus::tomlplusplus fsi_options)
target_link_libraries(fsi PRIVATE fsi_fluid fsi_coupling)
target_compile_definitions(fsi PRIVATE FSI_BUILD_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(fsi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
