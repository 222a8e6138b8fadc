# wavetank::reference: exact and spectral references (FFTW), dispersion
# relations, water-wave physics, result comparison.
add_library(wavetank_reference
  fftw_plan.cpp modal_basis.cpp linear_reference.cpp dispersion.cpp
  record.cpp compare.cpp stability_bound.cpp water_waves.cpp ocean.cpp cauchy_poisson.cpp)
add_library(wavetank::reference ALIAS wavetank_reference)
target_link_libraries(wavetank_reference
  PUBLIC wavetank::models wavetank::io wavetank::run
  PRIVATE PkgConfig::FFTW3 GSL::gsl)
# GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512
# intrinsics header when Eigen's dense eigen-solver is built with -march=native.
set_source_files_properties(modal_basis.cpp stability_bound.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
