find_package(benchmark REQUIRED)

add_executable(bench_triangulation bench_triangulation.cpp)
target_link_libraries(bench_triangulation PRIVATE olsa::triangulation benchmark::benchmark_main)
# PointBuckets and LocationHints are internals (modules/triangulation/src).
target_include_directories(bench_triangulation PRIVATE ${PROJECT_SOURCE_DIR}/modules/triangulation/src)

add_executable(bench_predicates bench_predicates.cpp)
target_link_libraries(bench_predicates PRIVATE olsa::geometry benchmark::benchmark_main)

add_executable(bench_annealing bench_annealing.cpp)
target_link_libraries(bench_annealing PRIVATE olsa::annealing benchmark::benchmark_main)

# The grid + edge-collapse peer of the range-scan tables (scripts/benchmark_peer.sh); CGAL is a
# benchmark dependency only (setup.sh --bench), so the peer is built only where it is found.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(olsa_peer_grid_collapse peer_grid_collapse.cpp)
  target_link_libraries(olsa_peer_grid_collapse PRIVATE CGAL::CGAL)
  olsa_target_warnings(olsa_peer_grid_collapse)
else()
  message(STATUS "CGAL not found: olsa_peer_grid_collapse is not built (scripts/setup.sh --bench installs libcgal-dev)")
endif()

# The median nearest-neighbour spacing of a cloud, for scripts/benchmark_peer.sh.
add_executable(olsa_cloud_spacing cloud_spacing.cpp)
target_link_libraries(olsa_cloud_spacing PRIVATE olsa::io pcl_common pcl_kdtree)
olsa_target_warnings(olsa_cloud_spacing)
