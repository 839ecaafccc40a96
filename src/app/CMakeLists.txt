# mmsim: the interactive window (SDL2 + OpenGL 3.3 core + Dear ImGui).
# libGL is this program's GL provider; Dear ImGui's SDL2 platform backend
# comes from Debian's libimgui.a (imgui_impl_sdl.o), the GL3 backend from
# mm_imgui_gl3, which must precede libimgui on the link line so that the
# archive's own GLX-loader copy of the GL3 backend is never pulled in.
add_executable(mmsim
  app_args.cpp
  app_state.cpp
  bindings.cpp
  capture.cpp
  edit_history.cpp
  help_overlay.cpp
  imgui_layer.cpp
  ini_path.cpp
  xdg_dir.cpp
  input.cpp
  input_echo.cpp
  item_probe.cpp
  main.cpp
  malloc_tuning.cpp
  output_checks.cpp
  overwrite_dialog.cpp
  panel_actions.cpp
  panel_dock.cpp
  png_file.cpp
  run_window.cpp
  scenario_file.cpp
  session_file.cpp
  sim_clock.cpp
  view.cpp
  window.cpp)
target_include_directories(mmsim PRIVATE /usr/include/imgui/backends)
if(SDL2_INCLUDE_DIRS)
  target_include_directories(mmsim PRIVATE ${SDL2_INCLUDE_DIRS})
endif()
target_link_libraries(mmsim PRIVATE mm_cli mm_core mm_scene mm_world mm_render mm_ui mm_imgui_gl3
                      PkgConfig::IMGUI ${MM_SDL2_LIB} OpenGL::GL PNG::PNG)
# build/mmsim, as the README's commands run it.
set_target_properties(mmsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
