# mm_render: the OpenGL 3.3 core renderer of a scene::Scene. It links no GL
# library: the GL entry points come from each program's own provider
# (libOSMesa for mmsim-headless, libGL for the window). Text uses Dear
# ImGui's font atlas only (no ImGui context, no ImGui GL backend), so
# libimgui is linked privately.

# shaders/NAME.EXT -> extern const char SYMBOL[] (render/shader_sources.hpp).
set(MM_SHADER_SOURCES)
foreach(entry shape.vert=kShapeVertSource shape.frag=kShapeFragSource
              text.vert=kTextVertSource text.frag=kTextFragSource
              line.vert=kLineVertSource line.frag=kLineFragSource)
  string(REPLACE "=" ";" pair ${entry})
  list(GET pair 0 shader_file)
  list(GET pair 1 shader_symbol)
  string(REPLACE "." "_" shader_stem ${shader_file})
  mm_embed_text(${PROJECT_SOURCE_DIR}/shaders/${shader_file} ${shader_symbol}
                shader_${shader_stem}.cpp)
  list(APPEND MM_SHADER_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/shader_${shader_stem}.cpp)
endforeach()

add_library(mm_render STATIC
  font.cpp
  frames_manifest.cpp
  gl_renderer.cpp
  instanced_quads.cpp
  overlay_quads.cpp
  png_encoder.cpp
  run_deflate.cpp
  shader_program.cpp
  shape_instances.cpp
  ${MM_SHADER_SOURCES})
target_link_libraries(mm_render PUBLIC mm_scene mm_core PRIVATE PkgConfig::IMGUI PNG::PNG ZLIB::ZLIB)
