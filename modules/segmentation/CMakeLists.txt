# olsa_segmentation: splitting a cloud into height-field sub-domains: half-space cuts and the
# cut-file parser, the fold-over check, the automatic projection plane, automatic cutting, normals (kNN, PCA, oriented), surface
# patches. C++17 + Eigen.
olsa_add_module(segmentation
  SOURCES src/half_space_cuts.cpp src/height_field_check.cpp src/automatic_cuts.cpp src/normals.cpp src/patches.cpp src/plane_choice.cpp
  PUBLIC_DEPS olsa::geometry Eigen3::Eigen
  PRIVATE_DEPS olsa::mesh olsa::triangulation)
find_package(Threads REQUIRED)
target_link_libraries(olsa_segmentation PRIVATE Threads::Threads)
