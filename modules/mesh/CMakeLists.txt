# olsa_mesh: connectivity of triangle meshes (plain C++17, no PCL): disjoint sets, the edge table
# (boundary, non-manifold and inconsistently oriented edges, non-manifold vertices), boundary loops.
olsa_add_module(mesh
  SOURCES src/disjoint_sets.cpp src/edge_table.cpp src/boundary_loops.cpp)
