# The checks the CLI's CMake scripts share (included by bad_input.cmake,
# simulate.cmake, shallow_water.cmake, reference.cmake; CLI, SRC and WORK are
# their -D arguments).

# Runs the CLI with ARGN; fails unless it exits 0.
function(run_ok)
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}: ${err}")
  endif()
endfunction()

# Runs the CLI with ARGN; fails unless it exits 2 with a message containing `expect`.
function(expect_reject label expect)
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${label}: exit ${rc}, expected 2 (${err})")
  endif()
  string(FIND "${err}" "${expect}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "${label}: message '${err}' does not name '${expect}'")
  endif()
endfunction()

# Fails when anything of an output at `path` is there: the path itself, a
# partial directory or temporary file of it, or its lock.
function(expect_nothing_written label path)
  file(GLOB left "${path}" "${path}.partial*" "${path}.wavetank-lock")
  if(left)
    message(FATAL_ERROR "${label}: left output behind: ${left}")
  endif()
endfunction()

# Fails unless the result directory `dir` holds every file of ARGN.
function(expect_files dir)
  foreach(f ${ARGN})
    if(NOT EXISTS "${dir}/${f}")
      message(FATAL_ERROR "${dir} lacks ${f}")
    endif()
  endforeach()
endfunction()
