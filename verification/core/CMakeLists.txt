fsi_add_test(test_rotation SOURCES test_rotation.cpp LABELS unit TIMEOUT 60)
fsi_add_test(test_case_file SOURCES test_case_file.cpp LABELS unit TIMEOUT 60)
fsi_add_test(test_parallel_errors SOURCES test_parallel_errors.cpp LABELS unit TIMEOUT 60)
fsi_add_test(test_heap_tuning SOURCES test_heap_tuning.cpp LABELS unit TIMEOUT 60)
# Units that had no test of their own (issue 8, item 15).
fsi_add_test(test_log SOURCES test_log.cpp LABELS unit TIMEOUT 60)
fsi_add_test(test_progress SOURCES test_progress.cpp LABELS unit TIMEOUT 60)
fsi_add_test(test_memory_budget SOURCES test_memory_budget.cpp LABELS unit TIMEOUT 60)
