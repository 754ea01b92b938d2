find_package(benchmark REQUIRED)

add_executable(bench_triangulation bench_triangulation.cpp)
target_link_libraries(bench_triangulation PRIVATE olsa::triangulation benchmark::benchmark_main)
# PointBuckets and LocationHints are internals (modules/triangulation/src).
target_include_directories(bench_triangulation PRIVATE ${PROJECT_SOURCE_DIR}/modules/triangulation/src)

add_executable(bench_predicates bench_predicates.cpp)
target_link_libraries(bench_predicates PRIVATE olsa::geometry benchmark::benchmark_main)

add_executable(bench_annealing bench_annealing.cpp)
target_link_libraries(bench_annealing PRIVATE olsa::annealing benchmark::benchmark_main)
