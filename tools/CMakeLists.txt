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
