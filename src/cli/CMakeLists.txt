# mm_cli: the command-line argument reader of both programs, and their
# --version text.
# The version and the commit are written at every build, not at configure
# time, so that --version names the commit built even when CMake's cache is
# older than it; the .cpp only changes, and only recompiles, when the commit
# does (cmake/git_commit_script.cmake).
find_program(MM_GIT git)
set(MM_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version_commit.cpp)
add_custom_target(mm_version_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${MM_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} -DGIT=${MM_GIT} -P ${PROJECT_SOURCE_DIR}/cmake/git_commit_script.cmake
  BYPRODUCTS ${MM_VERSION_CPP}
  COMMENT "Version ${PROJECT_VERSION}: reading the git commit"
  VERBATIM)
add_library(mm_cli STATIC cli_args.cpp version.cpp ${MM_VERSION_CPP})
add_dependencies(mm_cli mm_version_commit)
target_link_libraries(mm_cli PUBLIC mm_core)
