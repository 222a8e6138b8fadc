# wavetank::integrators: the integrator interface, the registry, own methods,
# SUNDIALS and GSL adapters, and the run driver.
add_library(wavetank_integrators registry.cpp run.cpp)
add_library(wavetank::integrators ALIAS wavetank_integrators)
target_link_libraries(wavetank_integrators PUBLIC wavetank::models)
target_sources(wavetank_integrators PRIVATE sundials_adapters.cpp)
target_link_libraries(wavetank_integrators PRIVATE
  SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsolspgmr_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
target_sources(wavetank_integrators PRIVATE gsl_adapters.cpp)
target_link_libraries(wavetank_integrators PRIVATE GSL::gsl)
