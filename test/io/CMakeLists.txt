# Tests of olsa_io: loading the real scans in share/, malformed files, LAS files written by the
# tests (las_writer.h), mesh round trips, atomic writes, the kd-tree over double points. Scratch files go to the build tree (OLSA_TEST_TMP).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Also the SVG writers (pictures of triangulations and error plots) and regression tests for inputs
# the fuzzers found (fuzz/).
add_executable(test_io test_attributes.cpp test_cloud_io.cpp test_mesh_io.cpp test_svg.cpp test_cloud_regressions.cpp
  test_kd_tree.cpp test_las.cpp)
target_link_libraries(test_io PRIVATE olsa::io GTest::gtest_main)
target_compile_definitions(test_io PRIVATE
  OLSA_SHARE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../share"
  OLSA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  OLSA_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
olsa_target_warnings(test_io)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60 PROPERTIES LABELS io)
