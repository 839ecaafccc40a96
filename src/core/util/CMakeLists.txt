# mm_util: Numbers as text, atomic file writes, progress lines, the input and I/O errors.
# Each core folder is its own library, linked to the one below it only
# (scripts/check_layers.py checks that no include runs up a layer).
add_library(mm_util STATIC
  atomic_file.cpp
  number_text.cpp
  output_dir.cpp
  progress.cpp)
target_include_directories(mm_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mm_util PUBLIC Eigen3::Eigen)
