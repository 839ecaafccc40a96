# cmake --install BUILD --prefix P (docs/library.md):
#   P/bin/mmsim, P/bin/mmsim-headless        the programs
#   P/share/mmsim/scenarios/*.toml           the scenarios, found by name at run
#                                            time relative to the programs
#                                            (src/core/io/scenario_arg.cpp)
#   P/lib/libmm_*.a                          the core's libraries
#   P/include/mmsim/core/...                 their public headers
#   P/lib/cmake/mmsim/                       the package: find_package(mmsim),
#                                            target mmsim::core
# The shaders are embedded in the programs at build time
# (src/render/CMakeLists.txt) and the font is Dear ImGui's built-in one, so
# the scenarios are the only files read at run time.
include(CMakePackageConfigHelpers)

set(MM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mmsim)
set(MM_INSTALL_SCENARIODIR ${CMAKE_INSTALL_DATADIR}/mmsim/scenarios)

install(TARGETS mmsim mmsim-headless RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenarios/ DESTINATION ${MM_INSTALL_SCENARIODIR}
        FILES_MATCHING PATTERN "*.toml")

# The core, one static library a folder as in the build (src/core/*), and
# mm_core, which links them all, exported as mmsim::core.
set(MM_CORE_LIBS mm_util mm_model mm_path mm_control mm_spec mm_sim mm_io mm_study)
foreach(lib ${MM_CORE_LIBS})
  string(REPLACE "mm_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
endforeach()
set_target_properties(mm_core PROPERTIES EXPORT_NAME core)
install(TARGETS ${MM_CORE_LIBS} mm_core EXPORT mmsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The public headers: what a program needs to load a scenario, build a run,
# step it and read each robot's mode and state (docs/library.md, "Public
# headers"), the first six, and every header they include, the rest. The
# install test (tests/install/install_test.sh) fails when one of these
# includes a header that is not in the list.
set(MM_PUBLIC_HEADERS
  # What a program includes.
  core/io/scenario_loader.hpp
  core/io/run_loader.hpp
  core/sim/run.hpp
  core/sim/simulation.hpp
  core/control/mode.hpp
  core/util/input_error.hpp
  # What those include.
  core/control/conditions.hpp
  core/control/controller.hpp
  core/control/e_guard.hpp
  core/control/e_law_hook.hpp
  core/control/mode_laws.hpp
  core/control/params.hpp
  core/control/switching.hpp
  core/model/kinematics.hpp
  core/model/robot.hpp
  core/model/state.hpp
  core/model/types.hpp
  core/path/pose_path.hpp
  core/path/reference.hpp
  core/path/reference_source.hpp
  core/sim/transport.hpp
  core/spec/robot_spec.hpp
  core/spec/run_spec.hpp
  core/spec/scenario.hpp
  core/spec/sim_params.hpp
  core/spec/transport_spec.hpp
  core/spec/world_spec.hpp)
foreach(header ${MM_PUBLIC_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mmsim/${folder})
endforeach()

install(EXPORT mmsimTargets NAMESPACE mmsim:: DESTINATION ${MM_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mmsimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/mmsimConfig.cmake
                              INSTALL_DESTINATION ${MM_INSTALL_CMAKEDIR}
                              PATH_VARS MM_INSTALL_SCENARIODIR CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mmsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mmsimConfig.cmake ${PROJECT_BINARY_DIR}/mmsimConfigVersion.cmake
        DESTINATION ${MM_INSTALL_CMAKEDIR})
