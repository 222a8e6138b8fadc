# The command-line program and one folder per experiment.
add_subdirectory(render)
add_subdirectory(view)
add_subdirectory(cli)
add_subdirectory(common)
wavetank_experiment(paper_scene paper_scene/main.cpp)
wavetank_experiment(stability stability/main.cpp)
add_subdirectory(surface_lod)
