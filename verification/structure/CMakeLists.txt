# One test program per unit, mirroring src/structure.

# Local flat-shell triangle OPT-DKT.
fsi_add_test(test_opt_membrane SOURCES test_opt_membrane.cpp LABELS unit verification TIMEOUT 60
             LIBS fsi_structure)
fsi_add_test(test_dkt_plate SOURCES test_dkt_plate.cpp LABELS unit verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_opt_dkt SOURCES test_opt_dkt.cpp LABELS unit verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_shell_section SOURCES test_shell_section.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)

# Co-rotational kinematics: CR frame and CR shell wrapper.
fsi_add_test(test_cr_frame SOURCES test_cr_frame.cpp LABELS unit verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_cr_shell SOURCES test_cr_shell.cpp LABELS unit verification TIMEOUT 60 LIBS fsi_structure)

# Structural model group: assembly, solvers, loads, static solvers, static case.
fsi_add_test(test_static_solver SOURCES test_static_solver.cpp LABELS verification TIMEOUT 120 LIBS fsi_structure)
fsi_add_test(test_sparse_assembler SOURCES test_sparse_assembler.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_sparse_solver SOURCES test_sparse_solver.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_loads SOURCES test_loads.cpp LABELS unit verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_static_case SOURCES test_static_case.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)

# Dynamics group tests (HHT-α, base motion, modal analysis, CR inertia).
fsi_add_test(test_hht SOURCES test_hht.cpp LABELS verification TIMEOUT 120 LIBS fsi_structure)
fsi_add_test(test_startup_damping SOURCES test_startup_damping.cpp LABELS verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_base_motion SOURCES test_base_motion.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_modal SOURCES test_modal.cpp LABELS verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_cr_inertia SOURCES test_cr_inertia.cpp LABELS verification TIMEOUT 60 LIBS fsi_structure)

# Shell dynamics tests.
fsi_add_test(test_shell_dynamics SOURCES test_shell_dynamics.cpp LABELS verification TIMEOUT 120 LIBS fsi_structure fsi_io)
fsi_add_test(test_shell_modal SOURCES test_shell_modal.cpp LABELS verification TIMEOUT 120 LIBS fsi_structure fsi_io)
fsi_add_test(test_dynamic_case SOURCES test_dynamic_case.cpp LABELS verification TIMEOUT 120 LIBS fsi_structure fsi_io)

# Shell time stepping units (the coupling's view), harmonic fit, dynamic checkpoint.
fsi_add_test(test_shell_time_stepper SOURCES test_shell_time_stepper.cpp LABELS verification TIMEOUT 60 LIBS fsi_structure fsi_io)
fsi_add_test(test_harmonic_fit SOURCES test_harmonic_fit.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_base_excitation SOURCES test_base_excitation.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_dynamic_checkpoint SOURCES test_dynamic_checkpoint.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure fsi_io)
# Units that had no test of their own (issue 8, item 15).
fsi_add_test(test_arc_length SOURCES test_arc_length.cpp LABELS verification TIMEOUT 60 LIBS fsi_structure)
fsi_add_test(test_shell_model SOURCES test_shell_model.cpp LABELS verification TIMEOUT 60 LIBS fsi_structure fsi_io)
fsi_add_test(test_triangle_geometry SOURCES test_triangle_geometry.cpp LABELS unit TIMEOUT 60 LIBS fsi_structure)
# (target name: fluid/ has a test_boundary_conditions too)
fsi_add_test(test_structure_boundary_conditions SOURCES test_boundary_conditions.cpp LABELS verification TIMEOUT 60
             LIBS fsi_structure fsi_io)
