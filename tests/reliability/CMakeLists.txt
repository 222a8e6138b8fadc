# Reliability: bad input never crashes, killed or concurrent runs never leave
# a mixed result, runs are deterministic, a blow-up is recorded without NaNs,
# memory stays flat, progress on a
# terminal (tests/reliability/*.py: each file's docstring says what it checks).
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(_rel ${CMAKE_CURRENT_SOURCE_DIR})
set(_bin ${PROJECT_BINARY_DIR}/experiments/bin)
# The bad-input catalogue (bad_inputs.json): every case exits 2 (never a
# signal), names the key or file, writes nothing.
add_test(NAME reliability.bad_inputs COMMAND ${Python3_EXECUTABLE} ${_rel}/bad_inputs.py run
  $<TARGET_FILE:wavetank-cli> $<TARGET_FILE:paper_scene> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)
set_tests_properties(reliability.bad_inputs PROPERTIES TIMEOUT 600 LABELS reliability)
# Its generated key cases are those of the current key table.
add_test(NAME reliability.key_cases COMMAND ${Python3_EXECUTABLE} ${_rel}/bad_inputs.py keys --check
  $<TARGET_FILE:wavetank-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(reliability.key_cases PROPERTIES LABELS reliability)
# SIGKILL/SIGTERM/SIGINT at several moments of simulate and two experiments;
# two writers of one target at several offsets.
add_test(NAME reliability.kill COMMAND ${Python3_EXECUTABLE} ${_rel}/kill_test.py
  $<TARGET_FILE:wavetank-cli> ${_bin} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kill)
set_tests_properties(reliability.kill PROPERTIES TIMEOUT 900 LABELS reliability)
foreach(check determinism memory unstable progress)
  add_test(NAME reliability.${check} COMMAND ${Python3_EXECUTABLE} ${_rel}/properties.py ${check}
    $<TARGET_FILE:wavetank-cli> ${_bin} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${check})
  set_tests_properties(reliability.${check} PROPERTIES TIMEOUT 900 LABELS reliability)
endforeach()
