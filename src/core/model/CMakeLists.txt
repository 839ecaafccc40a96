# mm_model: The robot: types, joints, kinematics (Eigen).
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_model STATIC
  kinematics.cpp
  robot.cpp
  types.cpp)
target_link_libraries(mm_model PUBLIC mm_util)
