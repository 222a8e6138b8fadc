# wavetank::models: the physics (grid, state, spring-mass and height models,
# constraints, objects, disturbances), scenes, and the result format.
add_library(wavetank_models
  constraints.cpp forcing.cpp model.cpp spring_mass.cpp scene_io.cpp
  result.cpp result_writer.cpp npy.cpp provenance.cpp
  kernels/fast_forces.cpp kernels/node_centric.cpp kernels/fused_euler.cpp kernels/shade.cpp
  ${WAVETANK_BUILD_INFO_CPP})
# The fast kernels: sqrt without errno so that it vectorizes (results are the
# same IEEE values); SIMD width from -march (WAVETANK_NATIVE) at build time.
set_source_files_properties(kernels/fast_forces.cpp kernels/node_centric.cpp kernels/fused_euler.cpp kernels/shade.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
add_dependencies(wavetank_models wavetank_build_info)
set_source_files_properties(${WAVETANK_BUILD_INFO_CPP} PROPERTIES GENERATED TRUE)
add_library(wavetank::models ALIAS wavetank_models)
target_link_libraries(wavetank_models
  PUBLIC wavetank_flags wavetank::io Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus)
add_subdirectory(surface)
