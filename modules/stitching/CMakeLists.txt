# olsa_stitching: shells into one model: trimming each shell to its data, seams, strips, the front
# fill and gap closing, orientation. C++17 + Eigen; connectivity from olsa_mesh.
olsa_add_module(stitching
  SOURCES src/stitching.cpp src/front_fill.cpp src/shell_trimming.cpp src/fill_flips.cpp
  PUBLIC_DEPS olsa::geometry olsa::mesh Eigen3::Eigen)
