# Command-line tools (PCL style: -h prints every default, stages timed with TicToc).
# olsa_tools_common: what the tools share beyond the header-only helpers: olsa_reconstruct's option
# table and parsing, its report builder (with the distances of the mesh written, from olsa::evaluation),
# olsa_evaluate's option parsing and report, and the output transaction (all files or none). Position
# independent: the Python extension (python/) links it too.
add_library(olsa_tools_common STATIC
  common/evaluate_report.cpp
  common/output_transaction.cpp
  common/reconstruct_settings.cpp
  common/report.cpp)
target_include_directories(olsa_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
set_target_properties(olsa_tools_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(olsa_tools_common PUBLIC olsa::surface olsa::evaluation olsa::io pcl_common)
olsa_target_warnings(olsa_tools_common)

add_executable(olsa_triangulate olsa_triangulate.cpp)
target_link_libraries(olsa_triangulate PRIVATE olsa_tools_common olsa::io olsa::surface olsa::triangulation pcl_common)
olsa_target_warnings(olsa_triangulate)
install(TARGETS olsa_triangulate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(olsa_reconstruct olsa_reconstruct.cpp)
target_link_libraries(olsa_reconstruct PRIVATE olsa_tools_common olsa::surface olsa::evaluation olsa::io pcl_common pcl_io)
olsa_target_warnings(olsa_reconstruct)
install(TARGETS olsa_reconstruct RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(olsa_evaluate olsa_evaluate.cpp)
target_link_libraries(olsa_evaluate PRIVATE olsa_tools_common olsa::evaluation olsa::io pcl_common)
olsa_target_warnings(olsa_evaluate)
install(TARGETS olsa_evaluate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# olsa_tiles shares a survey's tiles among threads; olsa_tiles_mpi, the same source, among the
# ranks of an MPI job too (built when CMake finds MPI: Debian's libopenmpi-dev).
add_executable(olsa_tiles olsa_tiles.cpp common/tile_ranks_local.cpp)
target_link_libraries(olsa_tiles PRIVATE olsa_tools_common olsa::tiling olsa::io pcl_common)
olsa_target_warnings(olsa_tiles)
install(TARGETS olsa_tiles RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

option(OLSA_WITH_MPI "Build olsa_tiles_mpi when MPI is found" ON)
if(OLSA_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_executable(olsa_tiles_mpi olsa_tiles.cpp common/tile_ranks_mpi.cpp)
    target_link_libraries(olsa_tiles_mpi PRIVATE olsa_tools_common olsa::tiling olsa::io pcl_common MPI::MPI_CXX)
    olsa_target_warnings(olsa_tiles_mpi)
    install(TARGETS olsa_tiles_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  else()
    message(STATUS "olsa: MPI not found, olsa_tiles_mpi is not built (install libopenmpi-dev)")
  endif()
endif()
