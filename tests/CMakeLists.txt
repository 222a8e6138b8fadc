# GoogleTest suites mirroring the source tree; every test goes through ctest.
include(GoogleTest)
function(wavetank_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wavetank::integrators GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "WAVETANK_SOURCE=${PROJECT_SOURCE_DIR}")
endfunction()

wavetank_test(models_test
  models/spring_mass_test.cpp
  models/scene_test.cpp
  models/model_physics_test.cpp)

# The command-line program end to end: bad input exits 2 and writes nothing.
add_test(NAME cli.bad_input COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
add_test(NAME cli.simulate_paper COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:wavetank-cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_sim
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate.cmake)

# Integrators: orders, tolerances, conservation, constraints, failures, agreement.
wavetank_test(integrators_test
  integrators/convergence_test.cpp
  integrators/conservation_test.cpp
  integrators/registry_test.cpp
  integrators/cross_library_test.cpp)
