# One folder per experiment; the list is experiments.json (also read by
# run_report.py and checked against README.md's table).
add_subdirectory(common)
add_subdirectory(bench)
# timing_bench: Google Benchmark binary (per step and per part of a step,
# every model and a representative set of integrators) that the timing
# experiment runs beside wavetank_bench, tidying their JSON.
# Without Google Benchmark (the top-level CMakeLists.txt says so) neither
# exists, nor the timing experiment that runs them.
if(benchmark_FOUND)
  add_executable(timing_bench timing/timing_bench.cpp)
  target_link_libraries(timing_bench PRIVATE wavetank::run benchmark::benchmark)
endif()

file(READ ${CMAKE_CURRENT_SOURCE_DIR}/experiments.json _wt_list)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments.json)
string(JSON _wt_n LENGTH "${_wt_list}" experiments)
math(EXPR _wt_last "${_wt_n} - 1")
foreach(_wt_i RANGE ${_wt_last})
  string(JSON _wt_e GET "${_wt_list}" experiments ${_wt_i})
  string(JSON _wt_name GET "${_wt_e}" name)
  if(_wt_name STREQUAL "timing" AND NOT benchmark_FOUND)
    continue()
  endif()
  set(_wt_args)
  foreach(_wt_field sources libs)
    string(JSON _wt_k ERROR_VARIABLE _wt_err LENGTH "${_wt_e}" ${_wt_field})
    if(NOT _wt_err AND _wt_k GREATER 0)
      string(TOUPPER ${_wt_field} _wt_kw)
      list(APPEND _wt_args ${_wt_kw})
      math(EXPR _wt_kl "${_wt_k} - 1")
      foreach(_wt_j RANGE ${_wt_kl})
        string(JSON _wt_v GET "${_wt_e}" ${_wt_field} ${_wt_j})
        list(APPEND _wt_args ${_wt_v})
      endforeach()
    endif()
  endforeach()
  string(JSON _wt_qc ERROR_VARIABLE _wt_err GET "${_wt_e}" quick_check)
  if(NOT _wt_err)
    list(APPEND _wt_args QUICK_CHECK ${_wt_qc})
  endif()
  wavetank_experiment(${_wt_name} ${_wt_args})
endforeach()

# timing runs the two benchmark binaries.
if(benchmark_FOUND)
  target_compile_definitions(timing PRIVATE WAVETANK_TIMING_BENCH="$<TARGET_FILE:timing_bench>"
    WAVETANK_KERNEL_BENCH="$<TARGET_FILE:wavetank_bench>")
  add_dependencies(timing timing_bench wavetank_bench)
endif()

# The shared command line end to end, on paper_scene (the quickest): --help,
# bad flags, scenes found from outside the repository, --set, scene errors.
add_test(NAME experiments.command_line COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:paper_scene> -DNAME=paper_scene
  -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}/command_line_work
  -P ${CMAKE_CURRENT_SOURCE_DIR}/common/cli_check.cmake)
set_tests_properties(experiments.command_line PROPERTIES LABELS experiment)
add_test(NAME experiments.scenes COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/common/validate_scenes.cmake)

# README.md's experiment table holds exactly the names and questions of experiments.json.
if(Python3_Interpreter_FOUND)
  add_test(NAME experiments.readme_table COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_table.py ${PROJECT_SOURCE_DIR})
endif()
# No measured number typed into a README: each is held by a results/*/report.json
# or is an input of the method (tests/docs/readme_numbers.py says which count).
if(Python3_Interpreter_FOUND)
  add_test(NAME docs.readme_numbers COMMAND ${Python3_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/tests/docs/readme_numbers.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:wavetank-cli>)
endif()
