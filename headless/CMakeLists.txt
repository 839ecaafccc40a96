# mmsim-headless: run, render, sweep, keys, results, check. The mains only; OSMesa is its GL
# provider, and it never links SDL or libGL.
# The panel drawn into a render's frames and the camera that frames them:
# render's, and the Python module's render() (python/).
add_library(mm_headless_frame STATIC render/panel_hook.cpp)
target_include_directories(mm_headless_frame PUBLIC ${PROJECT_SOURCE_DIR})
# mm_ui before mm_imgui_gl3 and libimgui: the panel is the window's panel.
target_link_libraries(mm_headless_frame PUBLIC mm_ui mm_imgui_gl3 mm_render mm_scene mm_core PkgConfig::OSMESA)

add_executable(mmsim-headless
  check_command.cpp
  keys_command.cpp
  main.cpp
  results_command.cpp
  run_command.cpp
  sample_replay.cpp
  sweep_args.cpp
  sweep_command.cpp
  sweep_merge_command.cpp
  sweep_results_file.cpp
  render/render_command.cpp
  render/render_options.cpp)
target_include_directories(mmsim-headless PRIVATE ${PROJECT_SOURCE_DIR})
# mm_headless_frame (with mm_ui) before mm_imgui_gl3 and libimgui: render --panel draws the window's panel.
target_link_libraries(mmsim-headless PRIVATE mm_cli mm_headless_frame mm_core mm_world mm_scene mm_offscreen mm_render
                      mm_ui mm_imgui_gl3)
# build/mmsim-headless, as the README's commands run it.
set_target_properties(mmsim-headless PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
