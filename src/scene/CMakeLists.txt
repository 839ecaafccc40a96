# mm_scene: the plain draw list built from a run (no GL, no Box2D; it reads
# the world only through the plain-data core/spec/world_snapshot.hpp).
add_library(mm_scene STATIC
  camera_fit.cpp
  coop_scene.cpp
  grid.cpp
  history.cpp
  manipulability.cpp
  markers.cpp
  notation.cpp
  switching_plots.cpp
  overlay.cpp
  robot_shapes.cpp
  run_scene.cpp
  scene_builder.cpp
  world_shapes.cpp)
target_link_libraries(mm_scene PUBLIC mm_core)
