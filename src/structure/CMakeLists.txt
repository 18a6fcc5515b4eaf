# Structure floor: one explicit source list, grouped by concern.
add_library(fsi_structure STATIC
  # local flat-shell triangle OPT-DKT: OPT membrane + DKT plate
  shell_section.cpp
  triangle_geometry.cpp
  opt_membrane.cpp
  dkt_plate.cpp
  opt_dkt.cpp
  # co-rotational kinematics (seed eqs. 6-13): element frame and the CR wrapper
  cr_frame.cpp
  cr_shell.cpp
  # model, assembly, sparse solvers, supports, loads, static solvers and case
  sparse_assembler.cpp
  sparse_solver.cpp
  shell_model.cpp
  boundary_conditions.cpp
  loads.cpp
  static_solver.cpp
  arc_length.cpp
  static_case.cpp
  # dynamics: HHT-alpha, prescribed base motion, modal analysis, CR inertia
  hht.cpp
  startup_damping.cpp
  base_motion.cpp
  modal.cpp
  cr_inertia.cpp
  # the shell as a dynamic problem; shell_dynamic / shell_modal cases
  shell_dynamics.cpp
  shell_time_stepper.cpp
  base_excitation.cpp
  harmonic_fit.cpp
  dynamic_checkpoint.cpp
  shell_case_input.cpp
  dynamic_case.cpp
)
target_include_directories(fsi_structure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fsi_structure PUBLIC fsi_core fsi_io suitesparse Spectra::Spectra PRIVATE fsi_options)
