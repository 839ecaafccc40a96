# libFuzzer targets for the scenario input paths, on the core's own mm_core
# (the top-level CMakeLists.txt, MMSIM_BUILD_FUZZ=ON, clang, with the
# sanitizer flags of `make test-asan`):
#
#   fuzz_scenario_loader   TOML text -> Scenario (parse, read, validate)
#   fuzz_set_overrides     --set KEY=VALUE lines applied to the paper scenario
foreach(target fuzz_scenario_loader fuzz_set_overrides)
  add_executable(${target} ${target}.cpp scenario_invariants.cpp)
  target_link_libraries(${target} PRIVATE mm_core)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
