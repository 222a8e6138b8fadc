# wavetank::experiment: what every experiment program shares.
add_library(wavetank_experiment experiment.cpp)
add_library(wavetank::experiment ALIAS wavetank_experiment)
target_link_libraries(wavetank_experiment PUBLIC wavetank::run wavetank::reference)

# wavetank_experiment(NAME sources...): the program experiments/NAME/NAME, its
# --quick run as a ctest test (label "experiment") that checks its outputs.
# Both tests rewrite their own result of the last run: --force.
function(wavetank_experiment name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wavetank::experiment)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/experiments/bin)
  add_test(NAME experiment.${name}.quick
    COMMAND $<TARGET_FILE:${name}> --quick --force --root ${PROJECT_SOURCE_DIR}
            --out ${PROJECT_BINARY_DIR}/quick_results/${name})
  set_tests_properties(experiment.${name}.quick PROPERTIES LABELS experiment
    ENVIRONMENT "WAVETANK_SOURCE=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=passive")
  # The default (report) mode with its invariants, into the build tree: label
  # "long", which `./wavetank test` (ctest -LE long) does not run.
  add_test(NAME experiment.${name}.default
    COMMAND $<TARGET_FILE:${name}> --force --root ${PROJECT_SOURCE_DIR}
            --out ${PROJECT_BINARY_DIR}/default_results/${name})
  set_tests_properties(experiment.${name}.default PROPERTIES LABELS long RUN_SERIAL TRUE TIMEOUT 1200
    ENVIRONMENT "WAVETANK_SOURCE=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=passive")
endfunction()
