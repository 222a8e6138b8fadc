# The application: the command-line program behind ./wavetank, the live
# viewer and the off-screen renderer.
add_subdirectory(render)
add_subdirectory(view)
add_subdirectory(cli)
