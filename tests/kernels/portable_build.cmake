# The fast kernels' AVX2 code path (the build machine has AVX-512, so the
# native build never compiles it): a nested Release build of the kernel tests
# for x86-64-v3 (AVX2 + FMA), run here. Skipped when this CPU lacks AVX2/FMA.
# -DSRC (source tree) -DWORK (scratch build folder) -DGEN (CMake generator)
file(READ /proc/cpuinfo cpu)
if(NOT cpu MATCHES " avx2" OR NOT cpu MATCHES " fma")
  message("PORTABLE_TEST_SKIPPED: this CPU has no AVX2/FMA")
  return()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC} -B ${WORK} -G ${GEN} -DCMAKE_BUILD_TYPE=Release
                        -DWAVETANK_NATIVE=OFF -DCMAKE_CXX_FLAGS=-march=x86-64-v3
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the x86-64-v3 build failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} -j2 --target kernels_test kernels_approx_test
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the x86-64-v3 kernel tests failed:\n${out}")
endif()
foreach(t kernels_test kernels_approx_test)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env WAVETANK_SOURCE=${SRC} ${WORK}/tests/${t}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${t} (x86-64-v3, AVX2) failed:\n${out}")
  endif()
  string(REGEX MATCH "[0-9]+ tests? from [0-9]+ test suites? ran" ran "${out}")
  message("${t} (x86-64-v3, AVX2): ${ran}, all passed")
endforeach()
