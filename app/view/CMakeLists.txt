# The live viewer behind `wavetank view`: GLFW window + the system libGL
# (not OSMesa), sharing gl_draw.cpp with the off-screen renderer.
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
add_library(wavetank_view view.cpp overlay.cpp ${PROJECT_SOURCE_DIR}/app/render/gl_draw.cpp)
target_link_libraries(wavetank_view PUBLIC wavetank::run wavetank::surface wavetank_image glfw OpenGL::GL)
