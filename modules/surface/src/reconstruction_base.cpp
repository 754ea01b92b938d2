// Explicit instantiations of olsa::ReconstructionBase (PCL's precompiled point types).
#include <olsa/surface/impl/reconstruction_base.hpp>

template class olsa::ReconstructionBase<pcl::PointXYZ>;
template class olsa::ReconstructionBase<pcl::PointXYZI>;
template class olsa::ReconstructionBase<pcl::PointNormal>;
template class olsa::ReconstructionBase<pcl::PointXYZRGB>;
template class olsa::ReconstructionBase<pcl::PointXYZRGBNormal>;
