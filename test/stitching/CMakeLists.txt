add_executable(test_stitching test_stitching.cpp test_front_fill.cpp test_fill_flips.cpp)
target_link_libraries(test_stitching PRIVATE olsa::stitching olsa::triangulation GTest::gtest_main)
olsa_target_warnings(test_stitching)
gtest_discover_tests(test_stitching TEST_PREFIX "stitching." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stitching)
