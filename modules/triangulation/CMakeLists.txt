olsa_add_module(triangulation
  SOURCES src/triangulation.cpp src/build.cpp src/slide.cpp src/validity.cpp src/point_buckets.cpp
  PUBLIC_DEPS olsa::geometry)
# PointBuckets and LocationHints are internals of the core (src/): the optimizer includes them
# through a private include path (modules/annealing), the tests and benchmarks through theirs.
