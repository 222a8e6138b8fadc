# The command-line program and one folder per experiment.
add_subdirectory(cli)
add_subdirectory(common)
wavetank_experiment(paper_scene paper_scene/main.cpp)
wavetank_experiment(propagation propagation/main.cpp)
wavetank_experiment(superposition superposition/main.cpp)
