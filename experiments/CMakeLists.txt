# The command-line program and one folder per experiment.
add_subdirectory(render)
add_subdirectory(cli)
