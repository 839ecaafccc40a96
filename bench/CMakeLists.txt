find_package(benchmark REQUIRED)

# Per-step cost of the simulation; `make bench` runs it.
add_executable(step_bench step_bench.cpp)
target_link_libraries(step_bench PRIVATE mm_core benchmark::benchmark)
