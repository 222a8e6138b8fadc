# The Python module (pybind11 from Debian): build/…/python/wavetank/, an
# importable package (the compiled _wavetank beside the pure-Python layer),
# tested with pytest from ctest. Skipped, with a message, when pybind11 or
# the interpreter's development files are missing.
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "wavetank python module: skipped (needs pybind11-dev and python3-dev)")
  return()
endif()
pybind11_add_module(_wavetank module.cpp)
target_link_libraries(_wavetank PRIVATE wavetank::run wavetank::reference)
set(WAVETANK_PY_DIR ${PROJECT_BINARY_DIR}/python/wavetank)
set_target_properties(_wavetank PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${WAVETANK_PY_DIR})
# the pure-Python layer beside it (configure_file re-copies it whenever it changes)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/wavetank/__init__.py ${WAVETANK_PY_DIR}/__init__.py COPYONLY)
if(WAVETANK_TESTS)
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WAVETANK_CLI=$<TARGET_FILE:wavetank-cli>;WAVETANK_SOURCE=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=passive")
  if(WAVETANK_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # The interpreter is not instrumented, so the ASan runtime must be loaded
    # before it to host the instrumented module (ASan refuses to start
    # otherwise). CPython frees little at exit by design, so LeakSanitizer
    # would report the interpreter's own objects: leaks are checked by the C++
    # tests of the same code instead (the CLI subprocesses here run without it).
    # libstdc++ is preloaded with it: ASan binds its __cxa_throw interceptor
    # when it starts, and the interpreter loads libstdc++ only with the
    # module, so without it the first C++ exception (a SceneError the tests
    # expect) aborts in the interceptor ("real___cxa_throw != 0").
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
      OUTPUT_VARIABLE _asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
      OUTPUT_VARIABLE _stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    set_property(TEST python.pytest APPEND PROPERTY ENVIRONMENT
      "LD_PRELOAD=${_asan_rt}:${_stdcxx};ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
