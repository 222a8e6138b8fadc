# wavetank_render: off-screen OpenGL (Mesa OSMesa, software) rendering of the
# surface to PNG. wavetank_image: the PNG codec alone (no GL; libpng), shared
# with the live viewer, which links the system libGL instead of OSMesa.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(wavetank_image png.cpp)
target_link_libraries(wavetank_image PUBLIC wavetank_flags PRIVATE PNG::PNG)
add_library(wavetank_render offscreen.cpp gl_draw.cpp)
add_library(wavetank::render ALIAS wavetank_render)
target_link_libraries(wavetank_render PUBLIC wavetank::surface wavetank_image PkgConfig::OSMESA)
