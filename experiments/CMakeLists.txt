# One folder per experiment.
add_subdirectory(common)
wavetank_experiment(paper_scene paper_scene/main.cpp)
wavetank_experiment(stability stability/main.cpp)
wavetank_experiment(work_precision work_precision/main.cpp work_precision/problems.cpp work_precision/sweep.cpp)
target_link_libraries(work_precision PRIVATE wavetank::reference)
add_subdirectory(surface_lod)
wavetank_experiment(reflection reflection/main.cpp reflection/image_method.cpp reflection/island_wake.cpp)
wavetank_experiment(dispersion dispersion/main.cpp dispersion/water_fit.cpp dispersion/water_match.cpp
  dispersion/circular.cpp)
target_link_libraries(dispersion PRIVATE GSL::gsl)
add_subdirectory(bench)
wavetank_experiment(propagation propagation/main.cpp)
wavetank_experiment(superposition superposition/main.cpp)
# timing: Google Benchmark binary timing_bench (per step and per part of a
# step, every model and a representative set of integrators) and the
# experiment program that runs it and wavetank_bench and tidies their JSON.
add_executable(timing_bench timing/timing_bench.cpp)
target_link_libraries(timing_bench PRIVATE wavetank::run benchmark::benchmark)
wavetank_experiment(timing timing/main.cpp)
target_compile_definitions(timing PRIVATE WAVETANK_TIMING_BENCH="$<TARGET_FILE:timing_bench>"
  WAVETANK_KERNEL_BENCH="$<TARGET_FILE:wavetank_bench>")
add_dependencies(timing timing_bench wavetank_bench)
wavetank_experiment(reduced_models reduced_models/main.cpp)
target_link_libraries(reduced_models PRIVATE wavetank::reference)
