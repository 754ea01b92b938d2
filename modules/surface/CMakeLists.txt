# olsa_surface: the reconstruction pipeline on top of the optimizer. Two public faces:
#  - olsa::surface::reconstruct (PCL-free: Eigen points in double precision in, every level of
#    the stitched model out), used by the tools so that text inputs keep their digits;
#  - olsa::LinearSplineApproximation<PointInT> and olsa::ScanReconstruction<PointInT>
#    (pcl::SurfaceReconstruction, sharing olsa::ReconstructionBase), explicitly instantiated for
#    pcl::PointXYZ, pcl::PointXYZI and pcl::PointNormal.
olsa_add_module(surface
  SOURCES
    src/height_field_reconstruction.cpp
    src/float32_rounding.cpp
    src/vertex_attributes.cpp
    src/scan_pipeline.cpp
    src/reconstruction_base.cpp
    src/linear_spline_approximation.cpp
    src/scan_reconstruction.cpp
  PUBLIC_DEPS olsa::annealing olsa::segmentation olsa::stitching olsa::io Eigen3::Eigen pcl_common pcl_surface pcl_search pcl_kdtree)
