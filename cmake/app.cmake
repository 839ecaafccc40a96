# ---- mmsim: the interactive window (SDL2 + OpenGL 3.3 core + Dear ImGui) ----
# libGL is this program's GL provider; Dear ImGui's SDL2 platform backend
# comes from Debian's libimgui.a (imgui_impl_sdl.o), the GL3 backend from
# mm_imgui_gl3, which must precede libimgui on the link line so that the
# archive's own GLX-loader copy of the GL3 backend is never pulled in.
find_package(SDL2 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(PNG REQUIRED)
if(NOT TARGET PkgConfig::IMGUI)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

file(GLOB MM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
# The argument reader is shared with mmsim-headless, and so is render's
# check of an output directory (for --record; it needs no GL).
add_executable(mmsim ${MM_APP_SOURCES} ${CMAKE_SOURCE_DIR}/headless/cli_args.cpp
               ${CMAKE_SOURCE_DIR}/headless/render/output_dir.cpp)
target_include_directories(mmsim PRIVATE ${CMAKE_SOURCE_DIR} /usr/include/imgui/backends)
if(TARGET SDL2::SDL2)
  set(MM_SDL2_LIB SDL2::SDL2)
else()
  set(MM_SDL2_LIB ${SDL2_LIBRARIES})
  target_include_directories(mmsim PRIVATE ${SDL2_INCLUDE_DIRS})
endif()
target_link_libraries(mmsim PRIVATE mm_core mm_scene mm_world mm_render mm_ui mm_imgui_gl3
                      PkgConfig::IMGUI ${MM_SDL2_LIB} OpenGL::GL PNG::PNG)
