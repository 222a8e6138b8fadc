# wavetank::models: the physics only (grid, state, spring-mass and height
# models, the wave-equation and iWave height fields, constraints, objects,
# disturbances, the scene they are built from)
# and their SIMD force kernels (models/kernels).
add_library(wavetank_models
  constraints.cpp forcing.cpp keys.cpp model.cpp registry.cpp second_order_model.cpp spring_mass.cpp water.cpp
  wave_equation.cpp iwave.cpp iwave_operator.cpp iwave_spectral.cpp fftw_api.cpp shallow_water.cpp shallow_water_sweep.cpp
  shallow_water_fast.cpp
  kernels/fast_forces.cpp kernels/node_centric.cpp)
# The fast kernels: sqrt without errno so that it vectorizes (results are the
# same IEEE values); SIMD width from -march (WAVETANK_NATIVE) at build time.
set_source_files_properties(kernels/fast_forces.cpp kernels/node_centric.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
# The fast shallow-water pass also without trapping math: its selects evaluate
# every case on every lane (a dry face's 1 / 0 among them, then dropped), which
# GCC would otherwise keep as branches; the values are the same IEEE ones
# (the build enables no FP trap; tests/models/shallow_water_fast_test.cpp).
set_source_files_properties(shallow_water_fast.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
add_library(wavetank::models ALIAS wavetank_models)
wavetank_install_library(wavetank_models models HEADERS models)
target_link_libraries(wavetank_models
  PUBLIC wavetank_flags Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE PkgConfig::FFTW3)
