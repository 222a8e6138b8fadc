# The command-line program and one folder per experiment.
add_subdirectory(cli)
add_subdirectory(bench)
