add_library(fsi_core STATIC
  case_file.cpp
  case_schema.cpp
  heap_tuning.cpp
  log.cpp
  memory_budget.cpp
  progress.cpp
  rotation.cpp
)
target_include_directories(fsi_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE fsi_options tomlplusplus::tomlplusplus)
target_link_libraries(fsi_core PUBLIC OpenMP::OpenMP_CXX)
