find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per source file, mirroring src/. Each links the lowest
# layer it needs.
# The tests of the core (sources under tests/core/) carry the ctest label
# "core" and are built by the target core-tests: CI's sanitizer stage on a
# slow machine runs those only (.ci/run, docs/testing.md).
set(MM_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_target(core-tests)
function(mm_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE mm_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${MM_TESTS_DIR})
  if(source MATCHES "^core/")
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
    add_dependencies(core-tests ${name})
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

mm_test(kinematics_test core/model/kinematics_test.cpp)
mm_test(tree_kinematics_test core/model/tree_kinematics_test.cpp)
mm_test(scenario_loader_test core/io/scenario_loader_test.cpp)
mm_test(scenario_arg_test core/io/scenario_arg_test.cpp)
mm_test(scenario_keys_test core/io/scenario_keys_test.cpp)

add_library(mm_test_support STATIC support/edge_draw.cpp support/guarantee_checker.cpp support/sampling.cpp)
target_link_libraries(mm_test_support PUBLIC mm_core)
target_include_directories(mm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mm_test(convergence_study_test core/sim/convergence_study_test.cpp)
target_link_libraries(convergence_study_test PRIVATE mm_test_support)

mm_test(simulation_test core/sim/simulation_test.cpp)
mm_test(robot_monitor_test core/sim/robot_monitor_test.cpp)
mm_test(result_fields_test core/sim/result_fields_test.cpp)
mm_test(condition_fixes_test core/spec/condition_fixes_test.cpp)
target_link_libraries(condition_fixes_test PRIVATE mm_test_support)
target_link_libraries(simulation_test PRIVATE mm_test_support)

mm_test(path_following_test core/sim/path_following_test.cpp)
target_link_libraries(path_following_test PRIVATE mm_test_support)

mm_test(mode_laws_test core/control/mode_laws_test.cpp)
target_link_libraries(mode_laws_test PRIVATE mm_test_support)

mm_test(controller_test core/control/controller_test.cpp)
mm_test(conditions_test core/control/conditions_test.cpp)
mm_test(switching_test core/control/switching_test.cpp)
mm_test(e_guard_test core/control/e_guard_test.cpp)
mm_test(parameter_edge_test core/control/parameter_edge_test.cpp)
target_link_libraries(parameter_edge_test PRIVATE mm_test_support)

mm_test(run_command_test headless/run_command_test.cpp)
target_compile_definitions(run_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(run_command_test mmsim-headless)

mm_test(path_tracking_test headless/path_tracking_test.cpp)
target_compile_definitions(path_tracking_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(path_tracking_test mmsim-headless)

mm_test(no_allocation_test core/sim/no_allocation_test.cpp)
# Exported symbols name the frames of the first-allocation backtrace.
set_target_properties(no_allocation_test PROPERTIES ENABLE_EXPORTS ON)

# No include runs up a layer, and the check catches one that does.
add_test(NAME layers COMMAND ${MM_TESTS_DIR}/layers/layers_test.sh ${PROJECT_SOURCE_DIR})

# The layers above the core keep their tests in their own folder.
foreach(layer world scene render offscreen ui app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
mm_test(scenario_writer_test core/io/scenario_writer_test.cpp)
mm_test(param_table_test core/spec/param_table_test.cpp)
mm_test(paper_robots_test core/sim/paper_robots_test.cpp)
target_link_libraries(paper_robots_test PRIVATE mm_test_support)
mm_test(feasible_distance_test core/model/feasible_distance_test.cpp)
mm_test(tree_input_test headless/tree_input_test.cpp)
target_compile_definitions(tree_input_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tree_input_test mmsim-headless)

# Cooperative transport (sim/run.hpp, io/coop_loader.hpp).
mm_test(pose_path_test core/path/pose_path_test.cpp)
mm_test(run_test core/sim/run_test.cpp)
target_link_libraries(run_test PRIVATE mm_test_support)
mm_test(coop_run_command_test headless/coop_run_command_test.cpp)
target_compile_definitions(coop_run_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(coop_run_command_test mmsim-headless)

# Sweeps: the sample distribution, the runner, the CSV and summary (core),
# the progress display, and the commands end to end.
mm_test(sample_draw_test core/study/sample_draw_test.cpp)
mm_test(sweep_test core/study/sweep_test.cpp)
mm_test(paired_compare_test core/study/paired_compare_test.cpp)
mm_test(settle_detector_test core/sim/settle_detector_test.cpp)
mm_test(progress_test core/util/progress_test.cpp)
mm_test(number_text_test core/util/number_text_test.cpp)
mm_test(check_command_test headless/check_command_test.cpp)
target_compile_definitions(check_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(check_command_test mmsim-headless)
mm_test(results_command_test headless/results_command_test.cpp)
target_compile_definitions(results_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(results_command_test mmsim-headless)
mm_test(keys_command_test headless/keys_command_test.cpp)
target_compile_definitions(keys_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>" MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(keys_command_test mmsim-headless)

# The docs (tests/docs/check_docs.py): every relative link and image of
# README.md and docs/ resolves, and every command of their sh blocks exits as
# documented, run by the built mmsim-headless in a temporary directory.
find_program(MM_SYSTEM_PYTHON /usr/bin/python3 NO_DEFAULT_PATH)
if(NOT MM_SYSTEM_PYTHON)
  set(MM_SYSTEM_PYTHON /usr/bin/python3)
endif()
add_test(NAME docs.links COMMAND ${MM_SYSTEM_PYTHON} ${MM_TESTS_DIR}/docs/check_docs.py links ${PROJECT_SOURCE_DIR})
add_test(NAME docs.commands COMMAND ${MM_SYSTEM_PYTHON} ${MM_TESTS_DIR}/docs/check_docs.py commands
         ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mmsim-headless>)
set_tests_properties(docs.commands PROPERTIES TIMEOUT 300)
# The C++ examples of docs/adding-a-key.md compile (tests/docs/compile_examples.py).
add_test(NAME docs.examples COMMAND ${MM_SYSTEM_PYTHON} ${MM_TESTS_DIR}/docs/compile_examples.py ${PROJECT_SOURCE_DIR}
         ${CMAKE_CXX_COMPILER} "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
         ${PROJECT_SOURCE_DIR}/docs/adding-a-key.md)

mm_test(help_test headless/help_test.cpp)
target_compile_definitions(help_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(help_test mmsim-headless)

mm_test(scenario_arg_cli_test headless/scenario_arg_cli_test.cpp)
target_compile_definitions(scenario_arg_cli_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(scenario_arg_cli_test mmsim-headless)

mm_test(sweep_command_test headless/sweep_command_test.cpp)
target_compile_definitions(sweep_command_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(sweep_command_test mmsim-headless)
# The same sweep sharded as a Slurm array and under GNU parallel.
add_subdirectory(cluster)

# Every scenario under assets/scenarios runs to convergence and renders: two
# ctest tests per file, named after it. The binary lists the directory when
# it runs; the glob here only names the tests, and CONFIGURE_DEPENDS makes
# the next build re-run CMake when a scenario file is added or removed.
add_executable(every_scenario_test headless/every_scenario_test.cpp)
target_link_libraries(every_scenario_test PRIVATE GTest::gtest_main PNG::PNG)
target_include_directories(every_scenario_test PRIVATE ${MM_TESTS_DIR})
target_compile_definitions(every_scenario_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>"
  MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(every_scenario_test mmsim-headless)
file(GLOB MM_SCENARIO_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/scenarios/*.toml)
foreach(file ${MM_SCENARIO_FILES})
  get_filename_component(stem ${file} NAME_WE)
  string(MAKE_C_IDENTIFIER "${stem}" id)  # as the test's name generator spells it
  foreach(kind run render)
    set(case RunsToConvergenceWithinItsDuration)
    if(kind STREQUAL render)
      set(case FirstRenderedFrameShowsTheRobot)
    endif()
    add_test(NAME every_scenario_test.${kind}.${stem}
             COMMAND every_scenario_test --gtest_filter=AssetScenarios/EveryScenario.${case}/${id})
    # A filter that matches nothing passes in gtest: count that as a failure.
    set_tests_properties(every_scenario_test.${kind}.${stem} PROPERTIES
                         FAIL_REGULAR_EXPRESSION "PASSED  \\] 0 tests")
  endforeach()
endforeach()
add_test(NAME every_scenario_test.listing COMMAND every_scenario_test --gtest_filter=EveryScenarioListing.*)

mm_test(soak_test core/sim/soak_test.cpp)
target_link_libraries(soak_test PRIVATE mm_test_support)
mm_test(toml_text_check_test core/io/toml_text_check_test.cpp)
target_compile_definitions(toml_text_check_test PRIVATE MMSIM_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

mm_test(version_test headless/version_test.cpp)
target_compile_definitions(version_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>"
  MMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MMSIM_VERSION="${PROJECT_VERSION}")
add_dependencies(version_test mmsim-headless)
# The build-time commit script on a scratch git repository (cmake/git_commit_script.cmake).
add_test(NAME git_commit_script
         COMMAND ${MM_TESTS_DIR}/cmake/git_commit_test.sh ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR}/cmake/git_commit_script.cmake)
set_tests_properties(git_commit_script PROPERTIES TIMEOUT 60)
# cmake --install, a copied prefix, and a program built on find_package(mmsim).
add_subdirectory(install)
# The Python module's pytest suite (python/, docs/python.md).
if(MM_PYTHON)
  add_subdirectory(python)
endif()
