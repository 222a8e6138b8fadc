# The command-line program and one folder per experiment.
add_subdirectory(render)
add_subdirectory(view)
add_subdirectory(cli)
add_subdirectory(surface_lod)
