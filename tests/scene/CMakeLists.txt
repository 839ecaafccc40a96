mm_test(scene_test scene_test.cpp)
target_link_libraries(scene_test PRIVATE mm_scene)
mm_test(tree_scene_test tree_scene_test.cpp)
target_link_libraries(tree_scene_test PRIVATE mm_scene)
