# `wavetank sweep` (app/cli/sweep*.cpp): the format, expansion, --jobs,
# shards, resume, the output rules, --slurm's script and --merge, without a
# scheduler; then the same sweep on a real one-node Slurm cluster started on
# localhost (label slurm; skipped only where slurm-wlm or munge is missing).
if(Python3_Interpreter_FOUND)
  add_test(NAME sweep.local COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.py
    $<TARGET_FILE:wavetank-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_work)
  set_tests_properties(sweep.local PROPERTIES TIMEOUT 300 LABELS sweep)
endif()
add_test(NAME sweep.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:wavetank-cli>
  ${PROJECT_SOURCE_DIR}/experiments/sweeps/dt_integrator.toml)
set_tests_properties(sweep.slurm PROPERTIES TIMEOUT 240 LABELS "slurm;sweep" SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
