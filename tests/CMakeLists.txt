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
mm_test(tree_kinematics_test core/model/tree_kinematics_test.cpp)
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
mm_test(paper_robots_test core/sim/paper_robots_test.cpp)
target_link_libraries(paper_robots_test PRIVATE mm_test_support)
mm_test(feasible_distance_test core/model/feasible_distance_test.cpp)
mm_test(tree_input_test headless/tree_input_test.cpp)
target_compile_definitions(tree_input_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tree_input_test mmsim-headless)

# Cooperative transport (core/coop).
mm_test(pose_path_test core/coop/pose_path_test.cpp)
mm_test(coop_simulation_test core/coop/coop_simulation_test.cpp)
target_link_libraries(coop_simulation_test PRIVATE mm_test_support)
mm_test(coop_run_command_test headless/coop_run_command_test.cpp)
target_compile_definitions(coop_run_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(coop_run_command_test mmsim-headless)

# Sweeps: the sample distribution, the runner, the CSV and summary (core),
# the progress display, and the commands end to end.
mm_test(sample_draw_test core/study/sample_draw_test.cpp)
mm_test(sweep_test core/study/sweep_test.cpp)
mm_test(progress_test core/util/progress_test.cpp)
mm_test(sweep_command_test headless/sweep_command_test.cpp)
target_compile_definitions(sweep_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(sweep_command_test mmsim-headless)
