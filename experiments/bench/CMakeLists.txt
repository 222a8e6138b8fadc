# wavetank_bench: per-step cost of the spring-mass step (textbook baseline,
# clear reference, fast kernels) against grid size, with the machine's
# streaming bandwidth and in-cache arithmetic rate in the same run.
add_executable(wavetank_bench wavetank_bench.cpp machine_limits.cpp textbook.cpp)
target_link_libraries(wavetank_bench PRIVATE wavetank::integrators wavetank::surface wavetank::io benchmark::benchmark OpenMP::OpenMP_CXX)
set_source_files_properties(machine_limits.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
