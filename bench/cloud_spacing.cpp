// olsa_cloud_spacing: the median nearest-neighbour spacing of a point cloud (exact 3D nearest
// neighbour of every point, a duplicate point counting as distance 0) and its bounding-box
// diagonal, for the benchmark tables that give distances in spacings.
//
// Usage: olsa_cloud_spacing cloud.{pcd,ply,xyz,txt}
// Prints: points N / diagonal D / median_spacing S (one per line, in the cloud's units).

#include <olsa/io/cloud_io.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: olsa_cloud_spacing cloud.{pcd,ply,xyz,txt}\n");
    return 2;
  }
  std::vector<Eigen::Vector3d> points;
  std::string error;
  if (!olsa::io::loadPoints(argv[1], points, nullptr, &error)) {
    std::fprintf(stderr, "olsa_cloud_spacing: %s\n", error.c_str());
    return 1;
  }
  if (points.size() < 2) {
    std::fprintf(stderr, "olsa_cloud_spacing: %s has %zu points, a spacing needs two\n", argv[1], points.size());
    return 1;
  }
  // The bounding box, and the points re-centred on it so that float32 keeps georeferenced digits.
  Eigen::Vector3d low = points[0], high = points[0];
  for (const Eigen::Vector3d& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector3d centre = 0.5 * (low + high);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3f q = (p - centre).cast<float>();
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<double> nearest(points.size());
  std::vector<int> indices(2);
  std::vector<float> squared(2);
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    // Two neighbours: the point itself and its nearest other point.
    tree.nearestKSearch((*cloud)[i], 2, indices, squared);
    const int other = indices[0] == static_cast<int>(i) ? indices[1] : indices[0];
    nearest[i] = (points[static_cast<std::size_t>(other)] - points[i]).norm();
  }
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  std::printf("points %zu\ndiagonal %.9g\nmedian_spacing %.9g\n", points.size(), (high - low).norm(),
              nearest[nearest.size() / 2]);
  return 0;
}
