# mm_world: the Box2D world that follows the model. Box2D stays private:
# the public headers of src/world name no Box2D type.
add_library(mm_world STATIC
  body_tags.cpp
  contact_rules.cpp
  coop_world.cpp
  monitored_run.cpp
  overlap.cpp
  picking.cpp
  props_walls.cpp
  push_task.cpp
  robot_bodies.cpp
  run_world.cpp
  snapshot.cpp
  world.cpp)
target_link_libraries(mm_world PUBLIC mm_core PRIVATE box2d::box2d)
