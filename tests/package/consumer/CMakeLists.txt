# A project outside wavetank that uses its installed package, as README.md's
# "Use it from CMake" shows (built and run by the package.consumer test).
cmake_minimum_required(VERSION 3.25)
# C as well: SUNDIALS' package configuration probes OpenMP for C.
project(wavetank_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# WAVETANK_VERSION: the version asked for (the test also asks for one not installed)
set(WAVETANK_VERSION 0.1 CACHE STRING "the wavetank version to find")
find_package(wavetank ${WAVETANK_VERSION} REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE wavetank::wavetank)
