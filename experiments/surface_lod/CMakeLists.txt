# surface_lod: the adaptive triangulation's savings, error and rendering cost
# on the paper's surface; Figs. 8/9 images (see README.md).
add_executable(surface_lod main.cpp)
target_link_libraries(surface_lod PRIVATE wavetank::experiment wavetank::render)
set_target_properties(surface_lod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/experiments/bin)
add_test(NAME surface_lod.quick COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:surface_lod> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${PROJECT_BINARY_DIR}/surface_lod_work
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.cmake)
