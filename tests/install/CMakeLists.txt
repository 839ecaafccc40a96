# cmake --install into a scratch prefix, the prefix copied, and a program
# built against it with find_package(mmsim) (install_test.sh, about 30 s).
# Not in the sanitizer build (Makefile, san-configure): its libraries carry
# ASan, UBSan and libFuzzer's coverage hooks, which a program linking them
# would need on its own link line too, and what the test checks (what is
# installed where, the package, the asset lookup) is the same there as here;
# the sanitizers do cover the lookup, through the scenario tests.
if(MMSIM_BUILD_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  return()
endif()
add_test(NAME install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install PROPERTIES TIMEOUT 300)
