# wavetank::run: the one driver (scene + model + integrator -> result).
add_library(wavetank_run schedule.cpp observers.cpp driver.cpp check.cpp meta.cpp sweep_plan.cpp modified_energy.cpp)
add_library(wavetank::run ALIAS wavetank_run)
wavetank_install_library(wavetank_run run HEADERS run)
target_link_libraries(wavetank_run PUBLIC wavetank::integrators wavetank::io)
