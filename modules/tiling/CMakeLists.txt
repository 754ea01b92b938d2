# olsa_tiling: a survey cut into a grid of tiles, each annealed with its border vertices fixed
# (decided once for both tiles of a side), merged without cracks. C++17 + Eigen; the annealing
# core, connectivity from olsa_mesh.
olsa_add_module(tiling
  SOURCES src/tile_grid.cpp src/border_polyline.cpp src/survey_borders.cpp src/survey_budget.cpp src/tiled_survey.cpp
  PUBLIC_DEPS olsa::annealing olsa::mesh Eigen3::Eigen)
