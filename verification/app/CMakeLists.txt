# app tests: the `fsi` executable end to end (exit codes, messages, nothing written on refusal).
fsi_add_test(test_main SOURCES test_main.cpp LABELS unit TIMEOUT 120)
add_dependencies(test_main fsi)
# Address-space cap for the child (ulimit -v, KiB): a regression to "allocate
# first" then fails fast instead of exhausting the machine. AddressSanitizer
# reserves terabytes of shadow address space, so sanitizer builds run uncapped.
if(FSI_SANITIZERS)
  set(_limit unlimited)
else()
  set(_limit 4194304)
endif()
target_compile_definitions(test_main PRIVATE FSI_EXECUTABLE="$<TARGET_FILE:fsi>" FSI_ADDRESS_LIMIT="${_limit}")
