# io tests (gmsh reader/writer, surface meshers, VTK writer).
fsi_add_test(test_gmsh_reader SOURCES test_gmsh_reader.cpp LABELS unit TIMEOUT 60 LIBS fsi_io)
fsi_add_test(test_surface_mesher SOURCES test_surface_mesher.cpp LABELS verification TIMEOUT 60 LIBS fsi_io)
fsi_add_test(test_vtk_writer SOURCES test_vtk_writer.cpp LABELS unit TIMEOUT 60 LIBS fsi_io)
fsi_add_test(test_benchmark_meshes SOURCES test_benchmark_meshes.cpp LABELS regression TIMEOUT 60 LIBS fsi_io)
fsi_add_test(test_checkpoint SOURCES test_checkpoint.cpp LABELS unit TIMEOUT 60 LIBS fsi_io)
