# wavetank: a numerical wave tank around the spring-mass water surface of
# Markhichev & Soupikov (Intel, ~2000). See README.md and docs/.
cmake_minimum_required(VERSION 3.25)
# C is enabled because SUNDIALS' CMake config probes OpenMP for C.
project(wavetank VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also go into the Python module and the installed package's
# consumers: position-independent code throughout.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(WAVETANK_NATIVE "Build for this machine's CPU (-march=native)" ON)
# BUILD_TESTING=OFF (CTest's switch) also turns the test suite off.
if(DEFINED BUILD_TESTING AND NOT BUILD_TESTING)
  set(_wt_tests_default OFF)
else()
  set(_wt_tests_default ON)
endif()
option(WAVETANK_TESTS "Build the test suite (needs GoogleTest)" ${_wt_tests_default})
option(WAVETANK_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset; ./wavetank test --sanitize)" OFF)
option(WAVETANK_FUZZ "libFuzzer targets of the readers, ctest -L fuzz (clang only; the fuzz preset)" OFF)
set(WAVETANK_FUZZ_SECONDS 60 CACHE STRING "how long each ctest fuzz run lasts")

# ---- sanitizers: every target of the project, the tests too ------------------
# float-cast-overflow is not in GCC's default -fsanitize=undefined set.
# LeakSanitizer's one known report (inside libOSMesa) is suppressed by
# cmake/lsan.supp, which ./wavetank test --sanitize passes in LSAN_OPTIONS.
if(WAVETANK_SANITIZE OR WAVETANK_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fsanitize=float-cast-overflow -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WAVETANK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WAVETANK_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---- dependencies (Debian 12 packages; see the wavetank script) -------------
find_package(Eigen3 3.4 REQUIRED CONFIG)
# (the installed package's configuration finds the same components)
set(WAVETANK_SUNDIALS_COMPONENTS cvode arkode nvecserial sunlinsolspgmr sunlinsoldense sunmatrixdense
  sunmatrixsparse sunlinsolklu)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS ${WAVETANK_SUNDIALS_COMPONENTS})
find_package(GSL 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3 fftw3f)
# Google Benchmark only for the benchmark programs (experiments/bench,
# timing_bench and the timing experiment, skipped without it); GoogleTest
# only for the test suite. Neither is needed to build and install the library.
find_package(benchmark 1.7 CONFIG)
if(NOT benchmark_FOUND)
  message(STATUS "wavetank benchmarks and the timing experiment: skipped (needs libbenchmark-dev)")
endif()
if(WAVETANK_TESTS)
  find_package(GTest 1.12)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "WAVETANK_TESTS needs GoogleTest (libgtest-dev, libgmock-dev); -DWAVETANK_TESTS=OFF builds without the tests")
  endif()
endif()
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(PNG 1.6 REQUIRED)
# Debian's python3 serves Debian's numpy, matplotlib and pybind11: prefer it
# to another python3 earlier on PATH.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter OPTIONAL_COMPONENTS Development.Module)

# ---- warnings and flags for our own targets --------------------------------
# Installed as wavetank::flags: a consumer of the package gets the include
# folders (P/include for <wavetank/models/model.hpp>, P/include/wavetank for
# the headers' own "models/model.hpp"), -ffp-contract=off and -march=native,
# whose vector width sets Eigen's alignment and so must match the libraries;
# the warnings are ours alone.
include(cmake/package.cmake)
add_library(wavetank_flags INTERFACE)
set(_wt_warnings -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
# Reproducible arithmetic in the clear reference code: no silent FMA
# contraction; the fast kernels use FMA explicitly where they want it.
set(_wt_public_flags -ffp-contract=off)
if(WAVETANK_NATIVE)
  list(APPEND _wt_public_flags -march=native)
endif()
target_compile_options(wavetank_flags INTERFACE "$<BUILD_INTERFACE:${_wt_warnings}>" ${_wt_public_flags})
target_include_directories(wavetank_flags INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/wavetank>)
if(WAVETANK_SANITIZE OR WAVETANK_FUZZ)
  # instrumented libraries: a consumer of this build's package links the sanitizer runtimes
  target_link_options(wavetank_flags INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
wavetank_install_library(wavetank_flags flags)

# ---- build provenance (git revision etc.), regenerated when it changes ------
set(WAVETANK_BUILD_INFO_CPP ${PROJECT_BINARY_DIR}/generated/build_info.cpp)
string(JOIN " " _wt_flags_str ${_wt_warnings} ${_wt_public_flags})
add_custom_target(wavetank_build_info
  COMMAND ${CMAKE_COMMAND}
    -DOUT=${WAVETANK_BUILD_INFO_CPP}
    -DSRC=${PROJECT_SOURCE_DIR}
    "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    "-DFLAGS=${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} ${_wt_flags_str}"
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DSUNDIALS_V=${SUNDIALS_VERSION}
    -DGSL_V=${GSL_VERSION}
    -DFFTW_V=${FFTW3_fftw3_VERSION}
    -DEIGEN_V=${Eigen3_VERSION}
    -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${WAVETANK_BUILD_INFO_CPP}
  COMMENT "build provenance")

enable_testing()
add_subdirectory(models)
add_subdirectory(io)
add_subdirectory(integrators)
add_subdirectory(run)
add_subdirectory(reference)
add_subdirectory(surface)
add_subdirectory(app)
add_subdirectory(experiments)
add_subdirectory(python)
if(WAVETANK_TESTS)
  add_subdirectory(tests)
endif()
wavetank_install_package()
