olsa_add_module(annealing
  SOURCES src/spline_model.cpp src/initial_configuration.cpp src/annealer.cpp src/parallel.cpp src/names.cpp src/quality.cpp src/time_budget.cpp src/surface_support.cpp src/data_islands.cpp src/surface_budget.cpp src/point_sample.cpp src/temperature.cpp
  PUBLIC_DEPS olsa::triangulation Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(olsa_annealing PUBLIC Threads::Threads)
# SplineModel (src/) builds on the triangulation's internal PointBuckets and LocationHints.
target_include_directories(olsa_annealing PRIVATE ${PROJECT_SOURCE_DIR}/modules/triangulation/src)
