# mm_io: Scenario files: TOML reading with every rule checked, --set, writing.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
mm_embed_text(${PROJECT_SOURCE_DIR}/assets/scenarios/paper_3r.toml
              kDefaultScenarioToml default_scenario_text.cpp)
add_library(mm_io STATIC
  closest_key.cpp
  coop_loader.cpp
  coop_read_object.cpp
  read_constraints.cpp
  read_controller.cpp
  read_ee.cpp
  read_joints.cpp
  read_platform.cpp
  read_push.cpp
  read_reference.cpp
  read_sim.cpp
  read_text_file.cpp
  read_world.cpp
  run_loader.cpp
  scenario_keys.cpp
  scenario_arg.cpp
  scenario_loader.cpp
  scenario_writer.cpp
  toml_overrides.cpp
  toml_path.cpp
  toml_reader.cpp
  toml_text_check.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scenario_text.cpp)
target_link_libraries(mm_io PUBLIC mm_sim)
# Where a bare scenario name is looked up (scenario_arg.cpp): an installed
# program's data folder, relative to its bin folder; the source tree's
# assets, for executables inside this build tree only.
file(RELATIVE_PATH MM_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/mmsim)
target_compile_definitions(mm_io PRIVATE MMSIM_INSTALL_DATA_FROM_BIN="${MM_DATA_FROM_BIN}"
                           MMSIM_BUILD_DIR="${PROJECT_BINARY_DIR}" MMSIM_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
if(MMSIM_BUILD_FUZZ)
  # The TOML parser compiled in (header-only: its headers, not Debian's
  # library target, which says otherwise), so that the fuzzers' coverage and
  # the sanitizers see inside it; the loader carries the coverage hooks.
  # Only the input paths get them: on the simulation's hot loops they made
  # the sanitizer suite 2.5x slower.
  get_target_property(MM_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(mm_io SYSTEM PRIVATE ${MM_TOML_INCLUDE})
  target_compile_definitions(mm_io PRIVATE TOML_HEADER_ONLY=1)
  target_compile_options(mm_io PRIVATE -fsanitize=fuzzer-no-link)
else()
  # Debian builds toml++ as a shared library: use it, not the header-only mode.
  target_link_libraries(mm_io PRIVATE tomlplusplus::tomlplusplus)
  target_compile_definitions(mm_io PRIVATE TOML_HEADER_ONLY=0 TOML_SHARED_LIB=1)
endif()
