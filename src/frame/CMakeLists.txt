# mm_frame: a run drawn frame by frame (run_frames), the panel drawn into an
# off-screen frame and the camera that frames a render; render's, and the
# Python module's render() and animate(). OSMesa is its
# GL provider, and it never links SDL or libGL.
add_library(mm_frame STATIC panel_hook.cpp run_frames.cpp)
target_include_directories(mm_frame PUBLIC ${PROJECT_SOURCE_DIR}/src)
# mm_ui before mm_imgui_gl3 and libimgui: the panel is the window's panel.
target_link_libraries(mm_frame PUBLIC mm_ui mm_imgui_gl3 mm_render mm_scene mm_world mm_core PkgConfig::OSMESA)
