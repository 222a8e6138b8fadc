# The installable CMake package: `cmake --install BUILD --prefix P` puts the
# headers under P/include/wavetank/<dir>/ (the source layout), the libraries
# under P/lib, and P/lib/cmake/wavetank/ with the exported, namespaced
# targets (wavetank::models, ..., the umbrella wavetank::wavetank) and the
# package configuration that finds what their interfaces need.
# find_package(wavetank) + target_link_libraries(app wavetank::wavetank): the
# "Use it from CMake" section of README.md; tests/package/ checks it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(WAVETANK_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/wavetank)

# wavetank_install_library(TARGET NAME [OWN] [HEADERS dir...]): installs
# TARGET as wavetank::NAME in the export set, and the headers (*.hpp,
# subfolders included) of each source folder DIR under include/wavetank/DIR.
# The umbrella wavetank::wavetank links every such library but those marked
# OWN (the renderer: its OSMesa is for those who ask for it). A new library
# is one such line beside its add_library; a new header in a listed folder
# is installed without any line.
function(wavetank_install_library target name)
  cmake_parse_arguments(W "OWN" "" "HEADERS" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT wavetankTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  foreach(dir IN LISTS W_HEADERS)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wavetank/${dir}
      FILES_MATCHING PATTERN "*.hpp")
  endforeach()
  if(NOT W_OWN)
    set_property(GLOBAL APPEND PROPERTY WAVETANK_UMBRELLA ${target})
  endif()
endfunction()

# The export set, the umbrella target and the configuration files; called
# once at the end of the top-level CMakeLists.txt, after every library.
function(wavetank_install_package)
  get_property(libs GLOBAL PROPERTY WAVETANK_UMBRELLA)
  add_library(wavetank_all INTERFACE)
  target_link_libraries(wavetank_all INTERFACE ${libs})
  wavetank_install_library(wavetank_all wavetank OWN)
  install(EXPORT wavetankTargets NAMESPACE wavetank:: DESTINATION ${WAVETANK_CMAKE_INSTALL_DIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wavetankConfig.cmake.in
    ${PROJECT_BINARY_DIR}/package/wavetankConfig.cmake INSTALL_DESTINATION ${WAVETANK_CMAKE_INSTALL_DIR})
  # 0.x: a minor version may change the interface, so only the same minor matches
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/wavetankConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/package/wavetankConfig.cmake
    ${PROJECT_BINARY_DIR}/package/wavetankConfigVersion.cmake DESTINATION ${WAVETANK_CMAKE_INSTALL_DIR})
endfunction()
