# Shell validation: published nonlinear benchmarks run from the shipped case files.
fsi_add_test(validation_rollup SOURCES test_rollup.cpp LABELS validation TIMEOUT 120 LIBS fsi_structure)
# shellval: Sze (2004) cantilever under end shear; MacNeal-Harder linear benchmarks; the other Sze problems.
fsi_add_test(validation_shell_cantilever_shear SOURCES test_cantilever_shear.cpp LABELS validation TIMEOUT 120
             LIBS fsi_structure fsi_io)
fsi_add_test(validation_shell_linear SOURCES test_linear_benchmarks.cpp LABELS validation TIMEOUT 180
             LIBS fsi_structure fsi_io)
fsi_add_test(validation_shell_linear_long SOURCES test_linear_benchmarks.cpp LABELS validation long TIMEOUT 900
             LIBS fsi_structure fsi_io)
target_compile_definitions(validation_shell_linear_long PRIVATE SHELLVAL_LONG=1)
fsi_add_test(validation_shell_sze_nonlinear SOURCES test_sze_nonlinear.cpp LABELS validation TIMEOUT 900
             LIBS fsi_structure fsi_io)
fsi_add_test(validation_shell_sze_nonlinear_long SOURCES test_sze_nonlinear.cpp LABELS validation long TIMEOUT 3600
             LIBS fsi_structure fsi_io)
target_compile_definitions(validation_shell_sze_nonlinear_long PRIVATE SHELLVAL_LONG=1)
# Whole load-deflection curves of Sze (2004) 3.3 and 3.4 on mesh families (default: coarser meshes).
fsi_add_test(validation_shell_sze_curves SOURCES test_sze_curves.cpp LABELS validation TIMEOUT 300
             LIBS fsi_structure fsi_io)
fsi_add_test(validation_shell_sze_curves_long SOURCES test_sze_curves.cpp LABELS validation long TIMEOUT 3600
             LIBS fsi_structure fsi_io)
target_compile_definitions(validation_shell_sze_curves_long PRIVATE SHELLVAL_LONG=1)
