# libFuzzer targets (clang only): configure with
#   -DOLSA_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# and run them with scripts/run_fuzzers.sh (bounded time, from a copy of fuzz/corpus/<target>/).
#   fuzz_cloud_load     the input bytes as a .ply / .pcd / .xyz / .txt / .csv / .pts / .las file -> io::loadPoints,
#                       io::loadCloud
#   fuzz_triangulation  the bytes drive a seeded sequence of insert / remove / move / slide / flip /
#                       rollback on olsa::triangulation::Triangulation; isValid() after every operation
# A new target: olsa_add_fuzzer(<name> <source>) + target_link_libraries below, and seed inputs in
# fuzz/corpus/<name>/ (scripts/run_fuzzers.sh runs every target that has a corpus directory).
#   fuzz_cut_file       the bytes as a cut file -> segmentation::parseCuts, then applyCuts on 27 points
#   fuzz_stitching      the bytes choose random sphere caps, Delaunay-triangulated over their
#                       projections -> stitching::stitchShells; manifold edges, shells kept, counts
#   fuzz_las_read       the bytes as a .las file -> io::readLas, io::loadPoints, with classes 2,9
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OLSA_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

# libFuzzer plus ASan/UBSan for the fuzzers. olsa's own libraries get coverage instrumentation and
# the same sanitizers (fuzzer-no-link), so the fuzzer sees their branches; PCL is not instrumented.
set(OLSA_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
get_property(olsa_modules GLOBAL PROPERTY OLSA_MODULES)
foreach(module IN LISTS olsa_modules)
  target_compile_options(${module} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
endforeach()

function(olsa_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${OLSA_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${OLSA_FUZZ_FLAGS})
  olsa_target_warnings(${name})
endfunction()

olsa_add_fuzzer(fuzz_cloud_load fuzz_cloud_load.cpp)
target_link_libraries(fuzz_cloud_load PRIVATE olsa::io)

olsa_add_fuzzer(fuzz_las_read fuzz_las_read.cpp)
target_link_libraries(fuzz_las_read PRIVATE olsa::io)

olsa_add_fuzzer(fuzz_triangulation fuzz_triangulation.cpp)
target_link_libraries(fuzz_triangulation PRIVATE olsa::triangulation)
target_include_directories(fuzz_triangulation PRIVATE ${CMAKE_SOURCE_DIR}/test/triangulation)

olsa_add_fuzzer(fuzz_cut_file fuzz_cut_file.cpp)
target_link_libraries(fuzz_cut_file PRIVATE olsa::segmentation)

olsa_add_fuzzer(fuzz_stitching fuzz_stitching.cpp)
target_link_libraries(fuzz_stitching PRIVATE olsa::stitching olsa::triangulation)
target_include_directories(fuzz_stitching PRIVATE ${CMAKE_SOURCE_DIR}/test/stitching)
