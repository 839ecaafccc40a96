# mm_cli: the command-line argument reader of both programs.
add_library(mm_cli STATIC cli_args.cpp)
target_link_libraries(mm_cli PUBLIC mm_core)
