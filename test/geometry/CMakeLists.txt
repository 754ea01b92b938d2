find_package(Boost REQUIRED)  # header-only Boost.Multiprecision: the exact rational reference

add_executable(test_geometry test_predicates.cpp test_projection.cpp test_principal_axes.cpp)
target_link_libraries(test_geometry PRIVATE olsa::geometry GTest::gtest_main Boost::headers)
olsa_target_warnings(test_geometry)
gtest_discover_tests(test_geometry DISCOVERY_TIMEOUT 60)
target_compile_options(test_geometry PRIVATE -Wno-maybe-uninitialized)  # false positive inside Boost.Multiprecision (GCC 12)
