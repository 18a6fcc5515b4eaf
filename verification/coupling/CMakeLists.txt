# One test program per unit, mirroring src/coupling.
fsi_add_test(test_rbf_interpolation SOURCES test_rbf_interpolation.cpp
             LABELS verification TIMEOUT 60 LIBS fsi_coupling)
