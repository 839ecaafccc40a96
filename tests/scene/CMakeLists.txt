mm_test(scene_test scene_test.cpp)
target_link_libraries(scene_test PRIVATE mm_scene)
