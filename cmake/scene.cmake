# ---- mm_scene: the plain draw list built from the sim (no GL, no Box2D) ----
file(GLOB MM_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/scene/*.cpp)
add_library(mm_scene STATIC ${MM_SCENE_SOURCES})
target_link_libraries(mm_scene PUBLIC mm_core)
