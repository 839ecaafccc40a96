# mm_study: Sweeps: sampled runs and their results.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_study STATIC
  sample_draw.cpp
  paired_compare.cpp
  sample_run.cpp
  sweep_csv.cpp
  sweep_runner.cpp
  sweep_spec.cpp
  sweep_summary.cpp
  vary.cpp)
# The sweep runner's worker threads (sweep_runner.cpp; Threads is found at
# the top level).
target_link_libraries(mm_study PUBLIC mm_io Threads::Threads)
