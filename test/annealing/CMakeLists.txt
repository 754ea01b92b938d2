add_executable(test_annealing test_annealing.cpp test_data_domain.cpp test_schedule.cpp test_staged_fit.cpp test_time_budget.cpp test_outline.cpp test_data_islands.cpp test_surface_support.cpp)
target_link_libraries(test_annealing PRIVATE olsa::annealing GTest::gtest_main)
olsa_target_warnings(test_annealing)
gtest_discover_tests(test_annealing DISCOVERY_TIMEOUT 60)
target_include_directories(test_annealing PRIVATE ${PROJECT_SOURCE_DIR}/modules/annealing/src
  ${PROJECT_SOURCE_DIR}/modules/triangulation/src)
