# wavetank::surface: what turns a state into something drawn or exported:
# vertex normals and diffuse shading (with the float SIMD pass in kernels/),
# the view-dependent adaptive triangulation and its checks, PLY and glTF
# (.glb) mesh export.
add_library(wavetank_surface camera.cpp adaptive_mesh.cpp mesh_check.cpp shading.cpp ply.cpp gltf.cpp
  kernels/fast_shade.cpp)
set_source_files_properties(kernels/fast_shade.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
add_library(wavetank::surface ALIAS wavetank_surface)
wavetank_install_library(wavetank_surface surface HEADERS surface)
target_link_libraries(wavetank_surface PUBLIC wavetank::models PRIVATE nlohmann_json::nlohmann_json)
