# mmsim-headless: run, render, sweep, keys, results, check. The mains only; OSMesa is its GL
# provider, and it never links SDL or libGL.

add_executable(mmsim-headless
  check_command.cpp
  keys_command.cpp
  main.cpp
  results_command.cpp
  results_file_reader.cpp
  run_command.cpp
  sample_replay.cpp
  sweep_args.cpp
  sweep_command.cpp
  sweep_compare_command.cpp
  sweep_merge_command.cpp
  sweep_results_file.cpp
  render_command.cpp
  render_options.cpp)
target_include_directories(mmsim-headless PRIVATE ${PROJECT_SOURCE_DIR})
# mm_frame (with mm_ui) before mm_imgui_gl3 and libimgui: render --panel draws the window's panel.
target_link_libraries(mmsim-headless PRIVATE mm_cli mm_frame mm_core mm_world mm_scene mm_offscreen mm_render
                      mm_ui mm_imgui_gl3)
# build/mmsim-headless, as the README's commands run it.
set_target_properties(mmsim-headless PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
