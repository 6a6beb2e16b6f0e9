# CMake generated Testfile for 
# Source directory: /work/main
# Build directory: /work/main/build-prof
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test(mlcbs_tests "/work/main/build-prof/mlcbs_tests")
set_tests_properties(mlcbs_tests PROPERTIES  _CMAKE_TEST_BUILD_DEPENDS "/work/main/build-prof/mlcbs_tests" _BACKTRACE_TRIPLES "/work/main/CMakeLists.txt;81;add_test;/work/main/CMakeLists.txt;0;")
