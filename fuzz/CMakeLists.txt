# libFuzzer targets for the scenario input paths, built with clang under
# AddressSanitizer and UndefinedBehaviorSanitizer:
#
#   fuzz_scenario_loader   TOML text -> Scenario (parse, read, validate)
#   fuzz_set_overrides     --set KEY=VALUE lines applied to the paper scenario
#
# A separate project (cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++)
# so that the main build keeps its compiler and flags. toml++ is used in its
# header-only mode here, so that the TOML parser is instrumented too.
cmake_minimum_required(VERSION 3.25)
project(mmsim_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

get_filename_component(MM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
include(${MM_ROOT}/cmake/embed_text.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)

set(MM_SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)

# The core, compiled with coverage instrumentation for the fuzzer.
file(GLOB_RECURSE MM_CORE_SOURCES CONFIGURE_DEPENDS ${MM_ROOT}/src/core/*.cpp)
mm_embed_text(${MM_ROOT}/assets/scenarios/paper_3r.toml kDefaultScenarioToml
              default_scenario_text.cpp)
add_library(mm_core_fuzz STATIC ${MM_CORE_SOURCES}
            ${CMAKE_CURRENT_BINARY_DIR}/default_scenario_text.cpp)
target_include_directories(mm_core_fuzz PUBLIC ${MM_ROOT}/src ${MM_ROOT})
get_target_property(MM_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(mm_core_fuzz PUBLIC ${MM_TOML_INCLUDE})
target_link_libraries(mm_core_fuzz PUBLIC Eigen3::Eigen)
target_compile_definitions(mm_core_fuzz PUBLIC TOML_HEADER_ONLY=1
  MMSIM_ASSET_DIR="${MM_ROOT}/assets")
target_compile_options(mm_core_fuzz PUBLIC ${MM_SAN} -fsanitize=fuzzer-no-link)
target_link_options(mm_core_fuzz PUBLIC ${MM_SAN})

foreach(target fuzz_scenario_loader fuzz_set_overrides)
  add_executable(${target} ${target}.cpp scenario_invariants.cpp)
  target_link_libraries(${target} PRIVATE mm_core_fuzz)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
