# ctest experiments.command_line: the command line every experiment shares
# (experiments/common/experiment.hpp), on one experiment program EXE (NAME):
# --help shows the options and their defaults (exit 0); a bad flag exits 2;
# run from outside the repository with no --root and no WAVETANK_SOURCE it
# finds its scenes (the source tree it was built from); --set reaches every
# scene it loads and is recorded in meta.json; a bad --set key or a --root
# without scenes is a scene error with exit 2 (never an abort) that leaves
# nothing behind.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/cwd")
set(RUN ${CMAKE_COMMAND} -E env --unset=WAVETANK_SOURCE OMP_WAIT_POLICY=passive ${EXE})

function(expect what want_rc)
  if(NOT rc EQUAL want_rc)
    message(FATAL_ERROR "${what}: exit ${rc}, expected ${want_rc}\n${out}\n${err}")
  endif()
endfunction()
function(nothing_left dir)
  file(GLOB left "${dir}" "${dir}.partial*" "${dir}.wavetank-lock")
  if(left)
    message(FATAL_ERROR "left behind: ${left}")
  endif()
endfunction()

execute_process(COMMAND ${RUN} --help WORKING_DIRECTORY "${WORK}/cwd" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("--help" 0)
foreach(want "--quick" "--out" "REPO/results/${NAME}" "--force" "--root" "${SRC}" "--set" "KEY=VALUE")
  string(FIND "${out}" "${want}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "--help does not show '${want}':\n${out}")
  endif()
endforeach()

execute_process(COMMAND ${RUN} --quick --no-such-flag --out "${WORK}/flag" WORKING_DIRECTORY "${WORK}/cwd"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("a bad flag" 2)
nothing_left("${WORK}/flag")

execute_process(COMMAND ${RUN} --quick --set description=set_on_the_command_line --out "${WORK}/ok" WORKING_DIRECTORY "${WORK}/cwd"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("--quick from outside the repository, no --root, no WAVETANK_SOURCE" 0)
file(READ "${WORK}/ok/meta.json" meta)
string(JSON set0 GET "${meta}" set 0)
string(JSON nfiles LENGTH "${meta}" scene_files)
if(NOT set0 STREQUAL "description=set_on_the_command_line" OR nfiles LESS 1)
  message(FATAL_ERROR "meta.json: set[0] = '${set0}', ${nfiles} scene files")
endif()
if(EXISTS "${WORK}/ok/fig4_fixed_shore/meta.json")  # paper_scene: the scene of a case reached
  file(READ "${WORK}/ok/fig4_fixed_shore/meta.json" meta)
  string(JSON desc GET "${meta}" scene description)
  if(NOT desc STREQUAL "set_on_the_command_line")
    message(FATAL_ERROR "--set did not reach the scene: description '${desc}'")
  endif()
endif()

execute_process(COMMAND ${RUN} --quick --set model.no_such_key=1 --out "${WORK}/badkey" WORKING_DIRECTORY "${WORK}/cwd"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("--set with an unknown key" 2)
string(FIND "${err}" "scene error: model.no_such_key" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "--set with an unknown key: message '${err}'")
endif()
nothing_left("${WORK}/badkey")

execute_process(COMMAND ${RUN} --quick --set model.gamma --out "${WORK}/badset" WORKING_DIRECTORY "${WORK}/cwd"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("--set without =" 2)
nothing_left("${WORK}/badset")

execute_process(COMMAND ${RUN} --quick --root "${WORK}/cwd" --out "${WORK}/noroot" WORKING_DIRECTORY "${WORK}/cwd"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("--root without scenes" 2)
string(FIND "${err}" "scene error:" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "--root without scenes: message '${err}'")
endif()
nothing_left("${WORK}/noroot")
