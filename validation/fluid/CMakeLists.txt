# Fluid validation cases (helper: fluidval). Reference data in data/ (with a source column).
# validation_blasius: coarse + medium grid (default suite), 6 s on one core (grids below the OpenMP
# threshold run serially); validation_blasius_convergence: the four-grid study, about 3.5 min on one
# core, 160 x 128 grid 158 s (label long; FSI_WRITE_TABLES=1 rewrites blasius_convergence.md).
fsi_add_test(validation_blasius SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_blasius.cpp
             LABELS validation TIMEOUT 600 LIBS fsi_fluid)
fsi_add_test(validation_blasius_convergence SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_blasius.cpp
             LABELS validation long TIMEOUT 3600 LIBS fsi_fluid)
target_compile_definitions(validation_blasius_convergence PRIVATE FSI_BLASIUS_FULL_STUDY)
# validation_cylinder_re100: Re = 100 shedding, three grids and two dt (five runs) to t = 100 D/U,
# Richardson-extrapolated St and C_D (label long; about 2.5 hours on one core; FSI_WRITE_TABLES=1
# writes cylinder_re100_table.md). No reduced default-suite version: shedding needs t > 35 D/U
# even from the asymmetric start, and a start-up check on a coarse grid
# could not fail for a wrong St, C_D or C_L (see cylinder_re100.md).
fsi_add_test(validation_cylinder_re100 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_cylinder_re100.cpp
             LABELS validation long TIMEOUT 36000 LIBS fsi_fluid)
