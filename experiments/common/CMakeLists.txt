# wavetank::experiment: what every experiment program shares (CLI11 only in
# experiment.cpp, GSL's line fit only in fit.cpp).
add_library(wavetank_experiment experiment.cpp fit.cpp)
add_library(wavetank::experiment ALIAS wavetank_experiment)
target_link_libraries(wavetank_experiment PUBLIC wavetank::run wavetank::reference PRIVATE CLI11::CLI11 GSL::gsl)

# wavetank_experiment(NAME SOURCES s... [LIBS l...] [QUICK_CHECK script.cmake]):
# the program experiments/bin/NAME from experiments/NAME/s..., its --quick run
# as a ctest test (label "experiment"; with QUICK_CHECK, that CMake script
# run with -DEXE -DSRC -DWORK runs and checks it). The tests run from the
# build tree without --root or WAVETANK_SOURCE: the programs find their
# scenes in the source tree they were built from. Both tests rewrite their
# own result of the last run: --force.
function(wavetank_experiment name)
  cmake_parse_arguments(E "" "QUICK_CHECK" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM E_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/experiments/${name}/)
  add_executable(${name} ${E_SOURCES})
  target_link_libraries(${name} PRIVATE wavetank::experiment ${E_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/experiments/bin)
  if(E_QUICK_CHECK)
    add_test(NAME experiment.${name}.quick COMMAND ${CMAKE_COMMAND}
      -DEXE=$<TARGET_FILE:${name}> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}/quick_results
      -P ${PROJECT_SOURCE_DIR}/experiments/${name}/${E_QUICK_CHECK})
  else()
    add_test(NAME experiment.${name}.quick
      COMMAND $<TARGET_FILE:${name}> --quick --force --out ${PROJECT_BINARY_DIR}/quick_results/${name})
  endif()
  set_tests_properties(experiment.${name}.quick PROPERTIES LABELS experiment ENVIRONMENT "OMP_WAIT_POLICY=passive")
  # The default (report) mode with its invariants, into the build tree: label
  # "long", which `./wavetank test` (ctest -LE long) does not run.
  add_test(NAME experiment.${name}.default
    COMMAND $<TARGET_FILE:${name}> --force --out ${PROJECT_BINARY_DIR}/default_results/${name})
  set_tests_properties(experiment.${name}.default PROPERTIES LABELS long RUN_SERIAL TRUE TIMEOUT 1200
    ENVIRONMENT "OMP_WAIT_POLICY=passive")
endfunction()
