# One library per floor: core and io know no solver; structure and fluid never
# include each other; coupling composes them; app is the thin command-line layer.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(structure)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(app)
