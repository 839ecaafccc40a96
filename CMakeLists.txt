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

include(cmake/embed_text.cmake)

# Every dependency comes from a Debian package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# ---- mm_core: model, controller, sim, scenario (Eigen + toml++ only) ----
file(GLOB_RECURSE MM_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
mm_embed_text(${CMAKE_SOURCE_DIR}/assets/scenarios/paper_3r.toml
              kDefaultScenarioToml default_scenario_text.cpp)
add_library(mm_core STATIC ${MM_CORE_SOURCES}
            ${CMAKE_CURRENT_BINARY_DIR}/default_scenario_text.cpp)
target_include_directories(mm_core PUBLIC src)
target_link_libraries(mm_core PUBLIC Eigen3::Eigen)
target_compile_definitions(mm_core PRIVATE MMSIM_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")
if(MMSIM_BUILD_FUZZ)
  # The TOML parser compiled in (header-only: its headers, not Debian's
  # library target, which says otherwise), so that the fuzzers' coverage and
  # the sanitizers see inside it; the core carries the coverage hooks.
  get_target_property(MM_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(mm_core SYSTEM PRIVATE ${MM_TOML_INCLUDE})
  target_compile_definitions(mm_core PRIVATE TOML_HEADER_ONLY=1)
  # Coverage hooks on the input paths only (the loader and the TOML parser
  # it compiles in): on the simulation's hot loops they made the sanitizer
  # suite 2.5x slower.
  file(GLOB MM_FUZZED_SOURCES CONFIGURE_DEPENDS src/core/scenario/*.cpp)
  set_source_files_properties(${MM_FUZZED_SOURCES} TARGET_DIRECTORY mm_core
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
else()
  # Debian builds toml++ as a shared library: use it, not the header-only mode.
  target_link_libraries(mm_core PRIVATE tomlplusplus::tomlplusplus)
  target_compile_definitions(mm_core PRIVATE TOML_HEADER_ONLY=0 TOML_SHARED_LIB=1)
endif()

# ---- mmsim-headless: run (this layer needs no GL) ----
file(GLOB MM_HEADLESS_SOURCES CONFIGURE_DEPENDS headless/*.cpp)
add_executable(mmsim-headless ${MM_HEADLESS_SOURCES})
target_link_libraries(mmsim-headless PRIVATE mm_core)

# Layers above the core, each in its own file: the Box2D world, the plain
# scene, the GL renderer (+ OSMesa for mmsim-headless), the ImGui panel and
# the SDL window. Each adds its library and links what it adds to the mains.
foreach(layer world scene render ui app)
  include(cmake/${layer}.cmake OPTIONAL)
endforeach()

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
