# ---- mm_world: the Box2D world that follows the model ----
# Box2D stays private: the public headers of src/world name no Box2D type.
find_package(box2d REQUIRED)
file(GLOB MM_WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/world/*.cpp)
add_library(mm_world STATIC ${MM_WORLD_SOURCES})
target_link_libraries(mm_world PUBLIC mm_core PRIVATE box2d::box2d)
