# The live viewer behind `wavetank view`: GLFW window + the system libGL
# (not OSMesa), sharing gl_draw.cpp with the off-screen renderer; its
# overlay through Dear ImGui (Debian's libimgui-dev: the library, its GLFW
# and OpenGL 2 backends, found by pkg-config).
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(wavetank_view view.cpp overlay.cpp ${PROJECT_SOURCE_DIR}/app/render/gl_draw.cpp)
# imgui first: the static libimgui.a's backends call GLFW and GL
target_link_libraries(wavetank_view PRIVATE PkgConfig::IMGUI
                      PUBLIC wavetank::run wavetank::surface wavetank_image glfw OpenGL::GL)
