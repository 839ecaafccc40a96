# The Dear ImGui panel (mm_ui) and Dear ImGui's OpenGL 3 backend built with a
# custom loader (mm_imgui_gl3): Debian's libimgui.a has a copy of the backend
# that loads GL through libGL/GLX, which fails under OSMesa. Neither links a
# GL library; each program links its own GL provider.
set(MM_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(mm_imgui_gl3 STATIC ${MM_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_link_libraries(mm_imgui_gl3 PUBLIC PkgConfig::IMGUI)
target_include_directories(mm_imgui_gl3 PUBLIC /usr/include/imgui/backends)
target_compile_definitions(mm_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(mm_imgui_gl3 PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/imgui_gl_loader.h -w)

add_library(mm_ui STATIC
  mode_badge.cpp
  panel.cpp
  panel_plots.cpp
  panel_sections.cpp
  panel_widgets.cpp
  panel_edit.cpp
  plot_axes.cpp
  plot_buffer.cpp
  run_controls.cpp
  text_wrap.cpp)
target_link_libraries(mm_ui PUBLIC mm_scene mm_core PkgConfig::IMGUI)
