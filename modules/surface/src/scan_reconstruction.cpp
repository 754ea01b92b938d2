// Explicit instantiations of olsa::ScanReconstruction (PCL's precompiled point types).
#include <olsa/surface/impl/scan_reconstruction.hpp>

template class olsa::ScanReconstruction<pcl::PointXYZ>;
template class olsa::ScanReconstruction<pcl::PointXYZI>;
template class olsa::ScanReconstruction<pcl::PointNormal>;
template class olsa::ScanReconstruction<pcl::PointXYZRGB>;
template class olsa::ScanReconstruction<pcl::PointXYZRGBNormal>;
