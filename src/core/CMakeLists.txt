# The core: model, control, sim, io and study, with the folders between
# them, from the bottom up. It knows nothing of Box2D, GL, SDL or ImGui.
foreach(layer util model path control spec sim io study)
  add_subdirectory(${layer})
endforeach()
# Everything of the core, for programs and tests.
add_library(mm_core INTERFACE)
target_link_libraries(mm_core INTERFACE mm_study)
