# Off-screen frames: what the frame sink writes, on real rendered frames.

mm_test(frame_sink_test frame_sink_test.cpp)
target_link_libraries(frame_sink_test PRIVATE mm_offscreen mm_scene PNG::PNG)
