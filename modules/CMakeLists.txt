# Layers, bottom up; an arrow points only downwards (docs/design.md draws the links):
#   core, C++17 + Eigen: geometry <- triangulation <- annealing; geometry (+ triangulation)
#     <- segmentation; geometry, mesh <- stitching; annealing, mesh <- tiling
#   mesh (connectivity: disjoint sets, edge table, boundary loops) depends on nothing
#   PCL adapters: io <- surface (annealing, segmentation, stitching, io) ; evaluation (geometry, mesh, io)
add_subdirectory(geometry)
add_subdirectory(mesh)
add_subdirectory(triangulation)
add_subdirectory(annealing)
add_subdirectory(segmentation)
add_subdirectory(stitching)
add_subdirectory(tiling)
add_subdirectory(io)
add_subdirectory(surface)
add_subdirectory(evaluation)

# olsa::olsa: every module, and <olsa/olsa.h> (modules/olsa), which includes their public headers.
add_library(olsa INTERFACE)
add_library(olsa::olsa ALIAS olsa)
get_property(olsa_modules GLOBAL PROPERTY OLSA_MODULES)
target_link_libraries(olsa INTERFACE ${olsa_modules})
target_include_directories(olsa INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/olsa/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS olsa EXPORT olsaTargets)
install(DIRECTORY olsa/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
