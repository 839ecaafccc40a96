find_package(benchmark REQUIRED)

# Per-step cost of the simulation; `make bench` runs it.
add_executable(step_bench step_bench.cpp)
target_link_libraries(step_bench PRIVATE mm_core benchmark::benchmark)

# Wall time of a short sweep on 1 and 2 threads; `make bench` runs it too.
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE mm_core benchmark::benchmark)

# Cost of a rendered and encoded 1280x720 frame (OSMesa); `make bench` runs it too.
if(TARGET mm_offscreen AND TARGET mm_scene)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE mm_offscreen mm_render mm_scene mm_core
                        benchmark::benchmark)
endif()

# Per-step cost of a cooperative run against the number of robots.
add_executable(coop_bench coop_bench.cpp)
target_link_libraries(coop_bench PRIVATE mm_core benchmark::benchmark)

# One step with the Box2D world, and Box2D's own cost; `make bench` runs it.
if(TARGET mm_world)
  add_executable(world_bench world_bench.cpp)
  target_link_libraries(world_bench PRIVATE mm_world mm_core box2d::box2d benchmark::benchmark)
endif()
