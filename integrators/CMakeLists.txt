# wavetank::integrators: the integrator interface, the registry, own methods,
# SUNDIALS and GSL adapters, and the fused steppers (integrators/fused).
add_library(wavetank_integrators registry.cpp sundials_adapters.cpp gsl_adapters.cpp fused/fused_euler.cpp)
# the fused kernels: sqrt without errno so that it vectorizes (same IEEE values)
set_source_files_properties(fused/fused_euler.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
add_library(wavetank::integrators ALIAS wavetank_integrators)
target_link_libraries(wavetank_integrators PUBLIC wavetank::models)
target_link_libraries(wavetank_integrators PRIVATE
  SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsolspgmr_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
  GSL::gsl)
