# The renderer: drawing order without GL, pixels through OSMesa, PNG round
# trips, and `mmsim-headless render` end to end.

mm_test(shape_instances_test shape_instances_test.cpp)
target_link_libraries(shape_instances_test PRIVATE mm_render)

mm_test(gl_renderer_test gl_renderer_test.cpp)
target_link_libraries(gl_renderer_test PRIVATE mm_offscreen GTest::gmock)

mm_test(png_writer_test png_writer_test.cpp)
target_link_libraries(png_writer_test PRIVATE mm_offscreen)

mm_test(render_command_test render_command_test.cpp)
target_link_libraries(render_command_test PRIVATE PNG::PNG)
target_compile_definitions(render_command_test PRIVATE MMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(render_command_test mmsim-headless)

mm_test(coop_render_test coop_render_test.cpp)
target_link_libraries(coop_render_test PRIVATE PNG::PNG)
target_compile_definitions(coop_render_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(coop_render_test mmsim-headless)

mm_test(render_faults_test render_faults_test.cpp)
target_link_libraries(render_faults_test PRIVATE PNG::PNG)
target_compile_definitions(render_faults_test PRIVATE
  MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(render_faults_test mmsim-headless)

mm_test(font_test font_test.cpp)
target_link_libraries(font_test PRIVATE mm_render)
