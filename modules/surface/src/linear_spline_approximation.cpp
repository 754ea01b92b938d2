// Explicit instantiations of olsa::LinearSplineApproximation (PCL's precompiled point types).
#include <olsa/surface/impl/linear_spline_approximation.hpp>

template class olsa::LinearSplineApproximation<pcl::PointXYZ>;
template class olsa::LinearSplineApproximation<pcl::PointXYZI>;
template class olsa::LinearSplineApproximation<pcl::PointNormal>;
template class olsa::LinearSplineApproximation<pcl::PointXYZRGB>;
template class olsa::LinearSplineApproximation<pcl::PointXYZRGBNormal>;
