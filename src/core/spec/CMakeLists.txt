# mm_spec: Plain-data specs of a run (robot, scenario, world, transport) and the parameter table.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_spec STATIC
  condition_fixes.cpp
  param_table.cpp
  run_spec.cpp)
target_link_libraries(mm_spec PUBLIC mm_control)
