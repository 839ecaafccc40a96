# mm_util: Numbers as text, atomic file writes, progress lines, the input and I/O errors.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_util STATIC
  atomic_file.cpp
  number_text.cpp
  output_dir.cpp
  progress.cpp)
# Headers are included as "core/FOLDER/NAME.hpp": from src/ in the build
# tree, from include/mmsim/ once installed (cmake/install.cmake).
target_include_directories(mm_util PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mmsim>)
# The headers are C++20; a program that includes them compiles as C++20 too.
target_compile_features(mm_util PUBLIC cxx_std_20)
target_link_libraries(mm_util PUBLIC Eigen3::Eigen)
