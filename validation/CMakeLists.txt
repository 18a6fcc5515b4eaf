# Validation cases: physical problems against published reference data
# (data files with a source column live next to each case).
add_subdirectory(shell)
add_subdirectory(fluid)
add_subdirectory(heathcote)
