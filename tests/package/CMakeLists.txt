# The installed package from outside (consumer.cmake): this build installed
# into a scratch prefix under the build tree, the consumer project
# (consumer/) configured against it with find_package(wavetank), built with
# the same compilers and launcher, and run with two integrators: the
# symplectic velocity_verlet and an explicit SUNDIALS ARKODE method, so that
# both the project's own and a library adapter's link dependencies resolve.
add_test(NAME package.consumer COMMAND ${CMAKE_COMMAND}
  -DBIN=${PROJECT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
  -DGEN=${CMAKE_GENERATOR} -DCC=${CMAKE_C_COMPILER} -DCXX=${CMAKE_CXX_COMPILER}
  "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
  "-DINTEGRATORS=velocity_verlet;arkode_erk_bogacki_shampine_fixed"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")
