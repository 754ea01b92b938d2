# Layers, bottom up; an arrow points only downwards (docs/design.md draws the links):
#   core, C++17 + Eigen: geometry <- triangulation <- annealing; geometry (+ triangulation)
#     <- segmentation; geometry, mesh <- stitching
#   mesh (connectivity: disjoint sets, edge table, boundary loops) depends on nothing
#   PCL adapters: io <- surface (annealing, segmentation, stitching, io) ; evaluation (geometry, mesh, io)
add_subdirectory(geometry)
add_subdirectory(mesh)
add_subdirectory(triangulation)
add_subdirectory(annealing)
add_subdirectory(segmentation)
add_subdirectory(stitching)
add_subdirectory(io)
add_subdirectory(surface)
add_subdirectory(evaluation)

# olsa::olsa: everything public.
add_library(olsa INTERFACE)
add_library(olsa::olsa ALIAS olsa)
get_property(olsa_modules GLOBAL PROPERTY OLSA_MODULES)
target_link_libraries(olsa INTERFACE ${olsa_modules})
install(TARGETS olsa EXPORT olsaTargets)
