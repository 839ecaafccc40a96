# A program of someone else's on the installed library (docs/library.md):
#   cmake -S tests/install/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(mmsim_consumer LANGUAGES CXX)
find_package(mmsim 0.1 REQUIRED)
message(STATUS "mmsim ${mmsim_VERSION}, scenarios in ${mmsim_SCENARIO_DIR}")
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mmsim::core)
