# Tests of olsa_evaluation: the exact point-triangle distance (every Voronoi region, degenerate
# triangles, dense sampling), the kd-tree search against brute force (random soups, a reconstructed
# bunny), hand-built meshes with known answers, pcl_compute_hausdorff-style relations, and the
# cloud scales (median spacing, diagonal) with the two-sided figure on grids.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(test_evaluation test_point_triangle_distance.cpp test_mesh_evaluation.cpp test_cloud_scale.cpp)
# The reconstruction makes meshes to evaluate: a test dependency, not one of the library.
target_link_libraries(test_evaluation PRIVATE olsa::evaluation olsa::surface olsa::geometry GTest::gtest_main pcl_search pcl_kdtree)
target_compile_definitions(test_evaluation PRIVATE OLSA_SHARE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../share"
  OLSA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
olsa_target_warnings(test_evaluation)
gtest_discover_tests(test_evaluation TEST_PREFIX "evaluation." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS evaluation)
