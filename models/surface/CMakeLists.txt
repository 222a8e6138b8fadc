# wavetank::surface: view-dependent adaptive triangulation of the surface,
# its checks, per-vertex diffuse shading and PLY mesh export.
add_library(wavetank_surface camera.cpp adaptive_mesh.cpp mesh_check.cpp shading.cpp ply.cpp)
add_library(wavetank::surface ALIAS wavetank_surface)
target_link_libraries(wavetank_surface PUBLIC wavetank_flags)
