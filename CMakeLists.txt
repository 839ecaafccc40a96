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

# The Python module (python/, docs/python.md), for Debian's own python3:
# another python3 may come first on PATH, so the interpreter is named.
# MMSIM_PYTHON=AUTO (the default) builds it whenever pybind11 and numpy are
# there for that interpreter, decided again at each configure, so a build
# made before they were installed picks it up; ON insists, OFF leaves it out.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 the module is built and tested for")
set(MMSIM_PYTHON AUTO CACHE STRING "Build the Python module (pybind11, numpy): AUTO, ON or OFF")
set_property(CACHE MMSIM_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(MMSIM_PYTHON STREQUAL "AUTO")
  set(MM_PYTHON OFF)
  if(EXISTS ${Python_EXECUTABLE})
    execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE MM_NUMPY_STATUS
                    OUTPUT_QUIET ERROR_QUIET)
    # FindPython first: pybind11 then takes its interpreter instead of
    # searching PATH for one.
    find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
    if(Python_FOUND)
      find_package(pybind11 CONFIG QUIET)
    endif()
    if(Python_FOUND AND pybind11_FOUND AND MM_NUMPY_STATUS EQUAL 0)
      set(MM_PYTHON ON)
    endif()
  endif()
  message(STATUS "mmsim: Python module ${MM_PYTHON} (MMSIM_PYTHON=AUTO: pybind11 and numpy for ${Python_EXECUTABLE})")
elseif(MMSIM_PYTHON)
  set(MM_PYTHON ON)
else()
  set(MM_PYTHON OFF)
endif()
if(MM_PYTHON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  # The module is a shared object made of the same static libraries as the
  # programs, so they are compiled as position-independent code. Without
  # semantic interposition the code is the same as the default -fPIE's
  # (bench/step_bench measures a step either way, docs/python.md "Cost").
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# src/: the core's libraries, then the world, scene, renderer, panel,
# argument reader and offscreen layers, and the window (src/CMakeLists.txt);
# headless/: the mmsim-headless program; python/: the Python module.
add_subdirectory(src)
add_subdirectory(headless)
if(MM_PYTHON)
  add_subdirectory(python)
endif()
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
