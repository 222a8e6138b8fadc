# wavetank::reference: exact and spectral references (FFTW), dispersion
# relations, water-wave physics, result comparison.
# wavetank::modal: the modal bases (FFTW transforms, the eigen route) and the
# dispersion relations, on models alone: below the integrators (the
# trigonometric method applies its matrix functions through them) and below
# the references, which sit above the driver. models <- modal <- integrators
# <- run <- reference: no cycle.
add_library(wavetank_modal fftw_plan.cpp modal_basis.cpp eigen_basis.cpp dispersion.cpp)
add_library(wavetank::modal ALIAS wavetank_modal)
wavetank_install_library(wavetank_modal modal)
target_link_libraries(wavetank_modal PUBLIC wavetank::models PRIVATE PkgConfig::FFTW3)
add_library(wavetank_reference
  linear_reference.cpp record.cpp compare.cpp stability_bound.cpp detector_lag.cpp water_waves.cpp
  ocean.cpp cauchy_poisson.cpp model_advice.cpp dam_break.cpp maccamy_fuchs.cpp)
add_library(wavetank::reference ALIAS wavetank_reference)
wavetank_install_library(wavetank_reference reference HEADERS reference)
target_link_libraries(wavetank_reference
  PUBLIC wavetank::models wavetank::modal wavetank::io wavetank::run
  PRIVATE PkgConfig::FFTW3 GSL::gsl)
# GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512
# intrinsics header when Eigen's dense eigen-solver is built with -march=native.
set_source_files_properties(modal_basis.cpp eigen_basis.cpp stability_bound.cpp detector_lag.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
