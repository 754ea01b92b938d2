# olsa_evaluation: how good is a mesh for a cloud? Exact cloud -> mesh distances (kd-tree over
# triangle centroids, geometry::closestPointOnTriangle), mesh -> cloud by area sampling, the
# vertical residuals in the projection frame (geometry::projectHeightField, the automatic plane of
# segmentation::chooseProjectionPlane), validity counts, and the cloud's scales (bounding-box
# diagonal, median nearest-neighbour spacing).
olsa_add_module(evaluation
  SOURCES
    src/cloud_scale.cpp
    src/mesh_evaluation.cpp
  PUBLIC_DEPS olsa::geometry olsa::mesh olsa::segmentation olsa::io pcl_common pcl_kdtree pcl_search)
