# The window (mmsim): logic tests with GoogleTest, and end-to-end tests
# under a private Xvfb display driven by xdotool (scripts; each prints a
# result line and exits non-zero on failure). They need xvfb, xdotool,
# imagemagick and python3 (scripts/install-deps.sh test).
if(NOT TARGET mmsim)
  return()
endif()

mm_test(app_logic_test app_logic_test.cpp ${CMAKE_SOURCE_DIR}/src/app/sim_clock.cpp
        ${CMAKE_SOURCE_DIR}/src/app/app_args.cpp ${CMAKE_SOURCE_DIR}/src/app/bindings.cpp
        ${CMAKE_SOURCE_DIR}/src/app/scenario_file.cpp ${CMAKE_SOURCE_DIR}/src/app/edit_history.cpp)
target_link_libraries(app_logic_test PRIVATE mm_cli mm_scene)
target_include_directories(app_logic_test PRIVATE ${CMAKE_SOURCE_DIR})
# The key codes of the bindings table (SDL_keycode.h); nothing of SDL runs.
target_link_libraries(app_logic_test PRIVATE ${MM_SDL2_LIB})
if(SDL2_INCLUDE_DIRS)
  target_include_directories(app_logic_test PRIVATE ${SDL2_INCLUDE_DIRS})
endif()

set(MM_APP_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME app.no_display COMMAND ${MM_APP_TESTS}/no_display_test.sh $<TARGET_FILE:mmsim>)
add_test(NAME app.drag_target
         COMMAND ${MM_APP_TESTS}/drag_target_test.sh $<TARGET_FILE:mmsim> ${MM_APP_TESTS}/data/drag_target.toml)
add_test(NAME app.panel_threshold COMMAND ${MM_APP_TESTS}/panel_threshold_test.sh $<TARGET_FILE:mmsim>)
# Real-time runs of 14 and 2 simulated seconds, plus start-up; at 2 frames
# per second (make test-app-slow) the sim gets 0.1 s per frame, 5x slower.
set_tests_properties(app.drag_target app.panel_threshold PROPERTIES TIMEOUT 300)
set_tests_properties(app.no_display PROPERTIES TIMEOUT 30)
add_test(NAME app.version
         COMMAND ${MM_APP_TESTS}/version_test.sh $<TARGET_FILE:mmsim> $<TARGET_FILE:mmsim-headless> ${PROJECT_VERSION})
set_tests_properties(app.version PROPERTIES TIMEOUT 30)
add_test(NAME app.output_paths COMMAND ${MM_APP_TESTS}/output_paths_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.output_paths PROPERTIES TIMEOUT 60)
add_test(NAME app.record COMMAND ${MM_APP_TESTS}/record_test.sh $<TARGET_FILE:mmsim>)
add_test(NAME app.coop_window
         COMMAND ${MM_APP_TESTS}/coop_window_test.sh $<TARGET_FILE:mmsim> $<TARGET_FILE:mmsim-headless>)
add_test(NAME app.coop_keys COMMAND ${MM_APP_TESTS}/coop_keys_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.coop_window app.coop_keys PROPERTIES TIMEOUT 90)
add_test(NAME app.edit_rules COMMAND ${MM_APP_TESTS}/edit_rules_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.edit_rules PROPERTIES TIMEOUT 240)
add_test(NAME app.scrub_field COMMAND ${MM_APP_TESTS}/scrub_field_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.scrub_field PROPERTIES TIMEOUT 120)
add_test(NAME app.drag_limit COMMAND ${MM_APP_TESTS}/drag_limit_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.drag_limit PROPERTIES TIMEOUT 240)
add_test(NAME app.save_picker COMMAND ${MM_APP_TESTS}/save_picker_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.save_picker PROPERTIES TIMEOUT 240)
add_test(NAME app.sim_edit COMMAND ${MM_APP_TESTS}/sim_edit_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.sim_edit PROPERTIES TIMEOUT 240)
add_test(NAME app.plot_hover COMMAND ${MM_APP_TESTS}/plot_hover_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.plot_hover PROPERTIES TIMEOUT 120)
add_test(NAME app.undo COMMAND ${MM_APP_TESTS}/undo_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.undo PROPERTIES TIMEOUT 240)
add_test(NAME app.panel_layout COMMAND ${MM_APP_TESTS}/panel_layout_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.panel_layout PROPERTIES TIMEOUT 180)
add_test(NAME app.session_restore COMMAND ${MM_APP_TESTS}/session_restore_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.session_restore PROPERTIES TIMEOUT 240)
add_test(NAME app.end_pause COMMAND ${MM_APP_TESTS}/end_pause_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.end_pause PROPERTIES TIMEOUT 180)
add_test(NAME app.coop_edit COMMAND ${MM_APP_TESTS}/coop_edit_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.coop_edit PROPERTIES TIMEOUT 240)
add_test(NAME app.coop_options COMMAND ${MM_APP_TESTS}/coop_options_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.coop_options PROPERTIES TIMEOUT 30)
add_test(NAME app.push COMMAND ${MM_APP_TESTS}/push_window_test.sh $<TARGET_FILE:mmsim>
         ${CMAKE_SOURCE_DIR}/assets/scenarios/obstacle_push.toml)
set_tests_properties(app.push PROPERTIES TIMEOUT 60)
add_test(NAME app.dump_params
         COMMAND ${MM_APP_TESTS}/dump_params_test.sh $<TARGET_FILE:mmsim> $<TARGET_FILE:mmsim-headless>)
set_tests_properties(app.dump_params PROPERTIES TIMEOUT 150)
add_test(NAME app.own_robot COMMAND ${MM_APP_TESTS}/own_robot_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.own_robot PROPERTIES TIMEOUT 240)
add_test(NAME app.help_overlay COMMAND ${MM_APP_TESTS}/help_overlay_test.sh $<TARGET_FILE:mmsim>)
set_tests_properties(app.help_overlay PROPERTIES TIMEOUT 120)
# Drag and drop needs an XDND source; xdotool has none, so a small one is
# built here (Xlib comes with SDL2's development package).
find_package(X11)
if(TARGET X11::X11)
  add_executable(xdnd_drop xdnd_drop.cpp)
  target_link_libraries(xdnd_drop PRIVATE X11::X11)
  add_test(NAME app.drop_file
           COMMAND ${MM_APP_TESTS}/drop_file_test.sh $<TARGET_FILE:mmsim> $<TARGET_FILE:xdnd_drop>)
  set_tests_properties(app.drop_file PROPERTIES TIMEOUT 120)
endif()
