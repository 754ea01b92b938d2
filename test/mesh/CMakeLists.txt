# Tests of olsa_mesh: disjoint sets, the edge table and its counting rule, boundary loops.
add_executable(test_mesh test_disjoint_sets.cpp test_edge_table.cpp test_boundary_loops.cpp)
target_link_libraries(test_mesh PRIVATE olsa::mesh GTest::gtest_main)
olsa_target_warnings(test_mesh)
gtest_discover_tests(test_mesh TEST_PREFIX "mesh." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mesh)
