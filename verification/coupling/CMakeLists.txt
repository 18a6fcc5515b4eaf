# One test program per unit, mirroring src/coupling.
fsi_add_test(test_rbf_interpolation SOURCES test_rbf_interpolation.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_acceleration SOURCES test_acceleration.cpp LABELS unit TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_iqn_ils SOURCES test_iqn_ils.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_interface_map SOURCES test_interface_map.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_mesh_deformation SOURCES test_mesh_deformation.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_coupled_step SOURCES test_coupled_step.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_shell_participant SOURCES test_shell_participant.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_fluid_participant SOURCES test_fluid_participant.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_coupled_plate_box SOURCES test_coupled_plate_box.cpp LABELS verification TIMEOUT 300 LIBS fsi_coupling)
fsi_add_test(test_body_frame SOURCES test_body_frame.cpp LABELS verification TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_dimensional_fluid SOURCES test_dimensional_fluid.cpp LABELS unit TIMEOUT 60 LIBS fsi_coupling)
fsi_add_test(test_plunge_case SOURCES test_plunge_case.cpp LABELS verification TIMEOUT 600 LIBS fsi_coupling)
