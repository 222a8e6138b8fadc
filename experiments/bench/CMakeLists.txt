# wavetank_kernel_icount: a fixed number of calls of each kernel entry point,
# to count instructions under callgrind (before / after a change; README.md).
add_executable(wavetank_kernel_icount kernel_icount.cpp)
target_link_libraries(wavetank_kernel_icount PRIVATE wavetank::integrators wavetank::io OpenMP::OpenMP_CXX)

# The Google Benchmark programs (skipped without it).
if(NOT benchmark_FOUND)
  return()
endif()
# wavetank_bench: per-step cost of the spring-mass step (textbook baseline,
# clear reference, fast kernels) against grid size, with the machine's
# streaming bandwidth and in-cache arithmetic rate in the same run.
add_executable(wavetank_bench wavetank_bench.cpp bench_common.cpp fast_inv_error_bench.cpp machine_limits.cpp textbook.cpp
  height_fields_bench.cpp shallow_water_bench.cpp)
target_link_libraries(wavetank_bench PRIVATE wavetank::integrators wavetank::surface wavetank::io benchmark::benchmark OpenMP::OpenMP_CXX)
set_source_files_properties(machine_limits.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

# wavetank_swe_bench: the shallow-water model's right-hand side, clear pass
# and fast pass, float and double, against grid size (the same rows are in
# wavetank_bench, for the timing experiment's one kernel run).
add_executable(wavetank_swe_bench shallow_water_bench.cpp)
target_compile_definitions(wavetank_swe_bench PRIVATE WAVETANK_SWE_BENCH_MAIN)
target_link_libraries(wavetank_swe_bench PRIVATE wavetank::models wavetank::io benchmark::benchmark OpenMP::OpenMP_CXX)
