# ---- mm_render: the OpenGL 3.3 core renderer of a scene::Scene ----
# A static library that links no GL library: the GL entry points come from
# each program's own provider (libOSMesa for mmsim-headless, libGL for the
# window). Text uses Dear ImGui's font atlas only (no ImGui context, no
# ImGui GL backend), so libimgui is linked privately.
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::IMGUI)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# shaders/NAME.EXT -> extern const char SYMBOL[] (render/shader_sources.hpp).
set(MM_SHADER_SOURCES)
foreach(entry shape.vert=kShapeVertSource shape.frag=kShapeFragSource
              text.vert=kTextVertSource text.frag=kTextFragSource)
  string(REPLACE "=" ";" pair ${entry})
  list(GET pair 0 shader_file)
  list(GET pair 1 shader_symbol)
  string(REPLACE "." "_" shader_stem ${shader_file})
  mm_embed_text(${CMAKE_SOURCE_DIR}/shaders/${shader_file} ${shader_symbol}
                shader_${shader_stem}.cpp)
  list(APPEND MM_SHADER_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/shader_${shader_stem}.cpp)
endforeach()

file(GLOB MM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/*.cpp)
add_library(mm_render STATIC ${MM_RENDER_SOURCES} ${MM_SHADER_SOURCES})
target_link_libraries(mm_render PUBLIC mm_core PRIVATE PkgConfig::IMGUI PNG::PNG)
if(TARGET mm_scene)
  target_link_libraries(mm_render PUBLIC mm_scene)
endif()

# ---- mm_offscreen: OSMesa context, PNG frames, video pipe, plot ----
# Shared by mmsim-headless and the render tests; OSMesa is the GL provider.
add_library(mm_offscreen STATIC
  ${CMAKE_SOURCE_DIR}/headless/render/finished_frames.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/frame_sink.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/osmesa_context.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/output_dir.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/plot.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/resume.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/video_pipe.cpp)
target_include_directories(mm_offscreen PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mm_offscreen PUBLIC mm_render PkgConfig::OSMESA PNG::PNG Threads::Threads)

# ---- mmsim-headless render (headless/render is not globbed into the main) ----
target_sources(mmsim-headless PRIVATE
  ${CMAKE_SOURCE_DIR}/headless/render/render_command.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/panel_hook.cpp
  ${CMAKE_SOURCE_DIR}/headless/render/render_options.cpp)
target_link_libraries(mmsim-headless PRIVATE mm_offscreen mm_render PkgConfig::OSMESA PNG::PNG
                      Threads::Threads)
foreach(layer_lib mm_scene mm_world)
  if(TARGET ${layer_lib})
    target_link_libraries(mmsim-headless PRIVATE ${layer_lib})
  endif()
endforeach()
