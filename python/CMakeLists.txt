# The Python module: build/python/mmsim/ holds the package (mmsim/*.py) and
# the extension mmsim._core, so PYTHONPATH=build/python finds it
# (docs/python.md). `make python` builds this target alone.
pybind11_add_module(mmsim_python MODULE
  module.cpp
  render_bindings.cpp
  run_bindings.cpp
  scenario_bindings.cpp
  simulation_bindings.cpp
  sweep_bindings.cpp)
target_include_directories(mmsim_python PRIVATE ${PROJECT_SOURCE_DIR})
# mm_frame (the panel, with mm_ui) before mm_imgui_gl3 and libimgui.
target_link_libraries(mmsim_python PRIVATE mm_frame mm_core mm_world mm_scene mm_offscreen mm_render mm_ui
                      mm_imgui_gl3)
set(MM_PY_PACKAGE ${PROJECT_BINARY_DIR}/python/mmsim)
set_target_properties(mmsim_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${MM_PY_PACKAGE})

# The package's Python files, copied next to the extension.
set(MM_PY_SOURCES __init__.py)
set(MM_PY_COPIES)
foreach(file ${MM_PY_SOURCES})
  add_custom_command(OUTPUT ${MM_PY_PACKAGE}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/mmsim/${file} ${MM_PY_PACKAGE}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mmsim/${file})
  list(APPEND MM_PY_COPIES ${MM_PY_PACKAGE}/${file})
endforeach()
add_custom_target(mmsim_python_files ALL DEPENDS ${MM_PY_COPIES})
# The build tree's package finds the source tree's scenarios through this
# file (mmsim/__init__.py); cmake --install leaves it out.
file(WRITE ${MM_PY_PACKAGE}/_build_paths.py
     "# Written by python/CMakeLists.txt for the build tree only.\nSCENARIO_DIR = \"${PROJECT_SOURCE_DIR}/assets/scenarios\"\n")
add_custom_target(python DEPENDS mmsim_python mmsim_python_files)

# cmake --install: where Debian's python3 looks for the prefix given then
# (cmake --install build --prefix P): P/lib/python3/dist-packages for /usr,
# P/lib/python3.N/dist-packages for any other (on Debian's sys.path for
# /usr/local). MMSIM_PYTHON_INSTALL_DIR, relative to the prefix, overrides it.
set(MMSIM_PYTHON_INSTALL_DIR "" CACHE STRING "Where cmake --install puts the mmsim package (relative to the prefix)")
set(MM_PY_VERSIONED lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
install(CODE "
  set(mm_dir \"${MMSIM_PYTHON_INSTALL_DIR}\")
  if(mm_dir STREQUAL \"\")
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(mm_dir lib/python3/dist-packages)
    else()
      set(mm_dir ${MM_PY_VERSIONED})
    endif()
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${mm_dir}/mmsim\" TYPE FILE
       FILES \"$<TARGET_FILE:mmsim_python>\" ${MM_PY_COPIES})
")
