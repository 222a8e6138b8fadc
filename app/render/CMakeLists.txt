# wavetank_render: off-screen OpenGL (Mesa OSMesa, software) rendering of the
# surface to PNG. wavetank_image: the PNG codec alone (no GL; libpng), shared
# with the live viewer, which links the system libGL instead of OSMesa.
# Installed as wavetank::image (in the umbrella) and wavetank::render (not:
# linking it brings OSMesa).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(wavetank_image png.cpp)
add_library(wavetank::image ALIAS wavetank_image)
target_link_libraries(wavetank_image PUBLIC wavetank_flags PRIVATE PNG::PNG)
wavetank_install_library(wavetank_image image HEADERS app/render)
add_library(wavetank_render offscreen.cpp gl_draw.cpp)
add_library(wavetank::render ALIAS wavetank_render)
target_link_libraries(wavetank_render PUBLIC wavetank::surface wavetank_image PkgConfig::OSMESA)
wavetank_install_library(wavetank_render render OWN)
