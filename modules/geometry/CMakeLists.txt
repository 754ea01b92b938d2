# olsa_geometry: exact predicates, point-triangle distance, projection frames and re-centring,
# principal axes. C++17 + Eigen.
olsa_add_module(geometry
  SOURCES src/predicates.cpp src/projection.cpp src/principal_axes.cpp
  PUBLIC_DEPS Eigen3::Eigen)
# The inline filters' error bounds assume every product and sum is rounded on its own: no fused
# multiply-add contraction (GCC contracts by default on FMA targets), never -ffast-math. PUBLIC,
# because the filters are inlined into every caller.
target_compile_options(olsa_geometry PUBLIC -ffp-contract=off)
