cmake_minimum_required(VERSION 3.25)
project(mmsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MMSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MMSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The libFuzzer targets (fuzz/), on the same mm_core: clang only. The
# sanitizer build turns this on, so one build serves the sanitizer suite and
# the fuzzers (Makefile, test-asan and fuzz-ci).
option(MMSIM_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MMSIM_BUILD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MMSIM_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

include(GNUInstallDirs)
include(cmake/embed_text.cmake)

# Every dependency comes from a Debian package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(box2d REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(SDL2 REQUIRED)
find_package(OpenGL REQUIRED)
if(TARGET SDL2::SDL2)
  set(MM_SDL2_LIB SDL2::SDL2)
else()
  set(MM_SDL2_LIB ${SDL2_LIBRARIES})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

# src/: the core's libraries, then the world, scene, renderer, panel,
# argument reader and offscreen layers, and the window (src/CMakeLists.txt);
# headless/: the mmsim-headless program.
add_subdirectory(src)
add_subdirectory(headless)
# cmake --install: the programs, the scenarios, the core library with its
# public headers and the CMake package mmsim (docs/library.md).
include(cmake/install.cmake)

if(MMSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MMSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MMSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
