mm_test(world_test world_test.cpp)
target_link_libraries(world_test PRIVATE mm_world)
mm_test(tree_world_test tree_world_test.cpp)
target_link_libraries(tree_world_test PRIVATE mm_world)
