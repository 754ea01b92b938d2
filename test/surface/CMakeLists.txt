# Tests of olsa_surface: olsa::LinearSplineApproximation on synthetic height fields (vertex count,
# orientation, extent, setIndices, NaN points, errors, point types, UTM offsets, determinism), the
# PCL-free pipeline (surface::reconstruct), and olsa::ScanReconstruction on closed objects (test/data: a
# synthetic sphere and the PCL chef model; closed, outward, close to the cloud by
# olsa::evaluation's exact distances).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(test_surface test_linear_spline_approximation.cpp test_reconstruct_one_field.cpp
  test_levels_and_error_bound.cpp test_scan_reconstruction.cpp test_float32_rounding.cpp test_vertex_attributes.cpp)
target_link_libraries(test_surface PRIVATE olsa::olsa GTest::gtest_main)
target_compile_definitions(test_surface PRIVATE OLSA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
olsa_target_warnings(test_surface)
gtest_discover_tests(test_surface TEST_PREFIX "surface." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS surface)
