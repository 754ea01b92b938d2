# olsa_io: the PCL adapters (point cloud and mesh files, SVG pictures, a kd-tree over double
# points).
# PCL is linked through its imported targets (pcl_common, pcl_io), so that the exported
# olsaTargets refers to them by name and find_dependency(PCL ...) in olsaConfig.cmake defines them
# for consumers. Imported targets' include directories are SYSTEM: PCL's warnings do not count.
olsa_add_module(io
  SOURCES
    src/cloud_io.cpp
    src/file_util.cpp
    src/kd_tree.cpp
    src/las_reader.cpp
    src/mesh_io.cpp
    src/mesh_readers.cpp
    src/ply_reader.cpp
    src/svg.cpp
  PUBLIC_DEPS olsa::geometry Eigen3::Eigen pcl_common pcl_io pcl_kdtree
  # kd_tree.cpp queries FLANN's index directly (FLANN::FLANN: PCL's own FLANN target).
  PRIVATE_DEPS FLANN::FLANN)
