# The Python module's tests (pytest, for the interpreter the module is built
# for): each file is one ctest test, so that ctest -j runs them side by side.
# Quick (seconds each); they compare the module with mmsim-headless.

# The suite's guarantee checker as a module, for test_e_law.py.
pybind11_add_module(mmsim_checker MODULE checker_module.cpp)
target_link_libraries(mmsim_checker PRIVATE mm_test_support mm_core)
target_include_directories(mmsim_checker PRIVATE ${PROJECT_SOURCE_DIR} ${MM_TESTS_DIR})
set_target_properties(mmsim_checker PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

foreach(name run simulation e_law errors render sweep docs install plot pip)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 180
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;MMSIM_HEADLESS=$<TARGET_FILE:mmsim-headless>;MMSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MMSIM_BUILD_DIR=${PROJECT_BINARY_DIR}")
endforeach()
