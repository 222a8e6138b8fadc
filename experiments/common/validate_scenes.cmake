# ctest experiments.scenes: every scene file the experiments load
# (experiments/NAME/scenes/*.toml, the shared experiments/scenes/*.toml) is
# valid on its own (`wavetank validate`), including those only the default
# mode or the benchmarks read.
file(GLOB scenes "${SRC}/experiments/*/scenes/*.toml" "${SRC}/experiments/scenes/*.toml")
list(LENGTH scenes n)
if(n LESS 10)
  message(FATAL_ERROR "only ${n} scene files found under ${SRC}/experiments")
endif()
foreach(s ${scenes})
  execute_process(COMMAND ${CLI} validate ${s} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${s}: exit ${rc}: ${err}")
  endif()
endforeach()
message(STATUS "${n} scene files valid")
