# app tests: the `fsi` executable end to end (exit codes, messages, nothing written on refusal).
fsi_add_test(test_main SOURCES test_main.cpp LABELS unit TIMEOUT 120)
add_dependencies(test_main fsi)
target_compile_definitions(test_main PRIVATE FSI_EXECUTABLE="$<TARGET_FILE:fsi>")
