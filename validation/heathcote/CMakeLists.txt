# Heathcote flexible plunging wings: the dry structural part, the 2D section and the coupled case.
# Full sweep of both case files (long), and a reduced default version (one kG, 2 short periods).
fsi_add_test(test_heathcote_dry SOURCES test_heathcote_dry.cpp LABELS validation long TIMEOUT 5400
             LIBS fsi_structure fsi_io)
fsi_add_test(test_heathcote_dry_reduced SOURCES test_heathcote_dry.cpp LABELS validation TIMEOUT 300
             LIBS fsi_structure fsi_io)
target_compile_definitions(test_heathcote_dry_reduced PRIVATE FSI_HEATHCOTE_REDUCED)
# The plunge response against the frequency-domain solution of the linearised plate
# (order 2 in dt; the shipped sweep settings reach the steady response).
fsi_add_test(test_plunge_frequency_response SOURCES test_plunge_frequency_response.cpp LABELS validation
             TIMEOUT 600 LIBS fsi_structure fsi_io)
# The 2D NACA0012 section in plunge (Euler, M 0.05) against Theodorsen's lift and Garrick's
# power: three kG on the coarse level, dt and grid refinement at kG 1.82 (label long,
# about 40 min on one core).
fsi_add_test(validation_plunge_section SOURCES test_plunge_section.cpp LABELS validation long TIMEOUT 7200
             LIBS fsi_fluid)
# Aitken vs IQN-ILS sub-iterations on the shipped coupled case reduced to the tiny wing
# (label long, about 2.5 min on one core).
fsi_add_test(validation_fsi_accelerators SOURCES test_fsi_accelerators.cpp LABELS validation long TIMEOUT 1800
             LIBS fsi_coupling)
# The rigid-wing sweep post-processor (rigid_sweep.py) on synthetic histories with known statistics.
add_test(NAME rigid_sweep_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rigid_sweep.py)
set_tests_properties(rigid_sweep_script PROPERTIES LABELS "unit" TIMEOUT 120)
add_test(NAME fsi_periods_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_fsi_periods.py)
set_tests_properties(fsi_periods_script PROPERTIES LABELS "unit" TIMEOUT 120)
# The coupled sweep post-processor (fsi_sweep.py) on synthetic runs with known statistics and trend verdicts.
add_test(NAME fsi_sweep_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_fsi_sweep.py)
set_tests_properties(fsi_sweep_script PROPERTIES LABELS "unit" TIMEOUT 120)
# The single-mode model of a start-up damping schedule against the exact free decay from rest.
add_test(NAME startup_damping_model_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_startup_damping_model.py)
set_tests_properties(startup_damping_model_script PROPERTIES LABELS "unit" TIMEOUT 60)
# Section loads along the span and their reversal (span_loads.py) on synthetic C_p files with exact answers.
add_test(NAME span_loads_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_span_loads.py)
set_tests_properties(span_loads_script PROPERTIES LABELS "unit" TIMEOUT 120)
