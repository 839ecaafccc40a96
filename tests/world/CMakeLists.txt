mm_test(world_test world_test.cpp)
target_link_libraries(world_test PRIVATE mm_world)
mm_test(coop_world_test coop_world_test.cpp)
target_link_libraries(coop_world_test PRIVATE mm_world)
