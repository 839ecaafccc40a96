# mm_sim: Simulation of one robot, the run of N robots, monitors, trace and summary.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_sim STATIC
  integrator.cpp
  robot_monitor.cpp
  run.cpp
  run_monitor.cpp
  settle_detector.cpp
  stepper.cpp
  simulation.cpp
  result_fields.cpp
  summary_format.cpp
  trace_writer.cpp
  transport.cpp)
target_link_libraries(mm_sim PUBLIC mm_spec)
