olsa_add_module(topology
  SOURCES src/half_space_cuts.cpp src/height_field_check.cpp src/automatic_cuts.cpp src/front_fill.cpp src/normals.cpp src/patches.cpp src/shell_trimming.cpp src/stitching.cpp
  PUBLIC_DEPS olsa::annealing olsa::mesh Eigen3::Eigen)
