# package.consumer (CMakeLists.txt here): install, check the layout, build
# the consumer against the installed package only, run it.
# -DBIN -DSRC -DWORK -DGEN -DCC -DCXX -DLAUNCHER -DBUILD_TYPE -DINTEGRATORS
file(REMOVE_RECURSE "${WORK}")
set(PREFIX "${WORK}/prefix")
function(run_ok what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: exit ${rc}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run_ok("install" ${CMAKE_COMMAND} --install "${BIN}" --prefix "${PREFIX}")
# the source layout under include/wavetank/, the generated provenance's header, the package files
foreach(f include/wavetank/models/model.hpp include/wavetank/io/build_info.hpp
    include/wavetank/integrators/registry.hpp include/wavetank/reference/compare.hpp
    include/wavetank/app/render/image.hpp lib/cmake/wavetank/wavetankConfig.cmake
    lib/cmake/wavetank/wavetankConfigVersion.cmake lib/cmake/wavetank/wavetankTargets.cmake)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
# The consumer sees only the prefix (and the system): nothing of this build.
set(cfg -S "${SRC}/tests/package/consumer" -G "${GEN}" "-DCMAKE_PREFIX_PATH=${PREFIX}"
  "-DCMAKE_C_COMPILER=${CC}" "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}")
if(LAUNCHER)
  list(APPEND cfg "-DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER}" "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
run_ok("configure the consumer" ${CMAKE_COMMAND} ${cfg} -B "${WORK}/build")
run_ok("build the consumer" ${CMAKE_COMMAND} --build "${WORK}/build")
foreach(integrator IN LISTS INTEGRATORS)
  run_ok("consumer ${integrator}" "${WORK}/build/consumer"
    "${SRC}/experiments/scenes/pretensioned_periodic.toml" ${integrator})
  message(STATUS "${out}")
endforeach()
# a version the package does not offer is refused by its version file
execute_process(COMMAND ${CMAKE_COMMAND} ${cfg} -B "${WORK}/build_v" -DWAVETANK_VERSION=9.0
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "compatible with requested version \"9.0\"" named)
if(rc EQUAL 0 OR named EQUAL -1)
  message(FATAL_ERROR "find_package(wavetank 9.0) was not refused for its version (exit ${rc}):\n${err}")
endif()
