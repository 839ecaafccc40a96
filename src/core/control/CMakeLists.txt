# mm_control: The hybrid controller: mode laws, switching rules, conditions.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_control STATIC
  conditions.cpp
  controller.cpp
  e_guard.cpp
  input_bounds.cpp
  mode_laws.cpp
  q_star_fit.cpp
  switching.cpp)
target_link_libraries(mm_control PUBLIC mm_path)
