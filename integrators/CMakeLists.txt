# wavetank::integrators: the integrator interface, the registry, own methods,
# SUNDIALS and GSL adapters, and the fused steppers (integrators/fused).
add_library(wavetank_integrators registry.cpp sundials_adapters.cpp sundials_support.cpp sundials_schur.cpp imex_split.cpp gsl_adapters.cpp
  local_global.cpp linear_functions.cpp trigonometric.cpp fused/fused_euler.cpp)
# the fused kernels: sqrt without errno so that it vectorizes (same IEEE values)
set_source_files_properties(fused/fused_euler.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
add_library(wavetank::integrators ALIAS wavetank_integrators)
wavetank_install_library(wavetank_integrators integrators HEADERS integrators)
# wavetank::modal (reference/CMakeLists.txt): the FFTW modal bases the
# trigonometric method applies its matrix functions through.
target_link_libraries(wavetank_integrators PUBLIC wavetank::models PRIVATE wavetank::modal)
target_link_libraries(wavetank_integrators PRIVATE
  SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsolspgmr_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared
  GSL::gsl)
# GCC 12's false -Wmaybe-uninitialized inside Eigen's eigen-solver (see reference/CMakeLists.txt)
set_source_files_properties(linear_functions.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
