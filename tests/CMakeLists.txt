find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per source file, mirroring src/. Each links the lowest
# layer it needs.
set(MM_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(mm_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE mm_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${MM_TESTS_DIR})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

mm_test(kinematics_test core/model/kinematics_test.cpp)
mm_test(scenario_loader_test core/scenario/scenario_loader_test.cpp)

add_library(mm_test_support STATIC support/guarantee_checker.cpp support/sampling.cpp)
target_link_libraries(mm_test_support PUBLIC mm_core)
target_include_directories(mm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mm_test(convergence_study_test core/sim/convergence_study_test.cpp)
target_link_libraries(convergence_study_test PRIVATE mm_test_support)

mm_test(simulation_test core/sim/simulation_test.cpp)
target_link_libraries(simulation_test PRIVATE mm_test_support)

mm_test(mode_laws_test core/control/mode_laws_test.cpp)

mm_test(controller_test core/control/controller_test.cpp)
mm_test(conditions_test core/control/conditions_test.cpp)

mm_test(run_command_test headless/run_command_test.cpp)
target_compile_definitions(run_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(run_command_test mmsim-headless)

mm_test(no_allocation_test core/sim/no_allocation_test.cpp)
# Exported symbols name the frames of the first-allocation backtrace.
set_target_properties(no_allocation_test PROPERTIES ENABLE_EXPORTS ON)

# The layers above the core keep their tests in their own folder.
foreach(layer world scene render ui app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
mm_test(scenario_writer_test core/scenario/scenario_writer_test.cpp)

mm_test(soak_test core/sim/soak_test.cpp)
target_link_libraries(soak_test PRIVATE mm_test_support)
mm_test(toml_text_check_test core/scenario/toml_text_check_test.cpp)
target_compile_definitions(toml_text_check_test PRIVATE MMSIM_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
