# Coupling floor: interface maps, RBF interpolation and grid deformation, and
# the accelerators of the implicit coupling; above structure/ and fluid/, which
# it composes, and independent of both for the interface units.
add_library(fsi_coupling STATIC
  # interpolation between unmatched meshes and the wing interface
  rbf_interpolation.cpp
  interface_map.cpp
  mesh_deformation.cpp
  # accelerators of the interface fixed point
  acceleration.cpp
  iqn_ils.cpp
  # the implicitly coupled time step (seed Algorithm 1)
  coupled_step.cpp
  shell_participant.cpp
  fluid_participant.cpp
  body_frame.cpp
  dimensional_fluid.cpp
  timed_participant.cpp
  # the fsi_plunge case
  plunge_case_input.cpp
  plunge_checkpoint.cpp
  plunge_case.cpp
)
target_include_directories(fsi_coupling PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_coupling PUBLIC fsi_core fsi_structure fsi_fluid PRIVATE fsi_options)
