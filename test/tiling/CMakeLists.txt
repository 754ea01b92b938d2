add_executable(test_tiling test_border_polyline.cpp test_tiled_survey.cpp test_survey_budget.cpp)
target_link_libraries(test_tiling PRIVATE olsa::tiling GTest::gtest_main)
olsa_target_warnings(test_tiling)
gtest_discover_tests(test_tiling TEST_PREFIX "tiling." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS tiling)
