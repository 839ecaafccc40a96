# mm_path: References: set-points and paths by arc length, object pose paths.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_path STATIC
  pose_path.cpp
  reference.cpp)
target_link_libraries(mm_path PUBLIC mm_model)
