mm_test(world_test world_test.cpp)
target_link_libraries(world_test PRIVATE mm_world)

mm_test(push_task_test push_task_test.cpp)
target_link_libraries(push_task_test PRIVATE mm_world mm_test_support)
target_compile_definitions(push_task_test PRIVATE MMSIM_HEADLESS_BIN="$<TARGET_FILE:mmsim-headless>")
add_dependencies(push_task_test mmsim-headless)
