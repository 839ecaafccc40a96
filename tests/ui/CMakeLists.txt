mm_test(panel_edit_test panel_edit_test.cpp)
target_link_libraries(panel_edit_test PRIVATE mm_ui)
