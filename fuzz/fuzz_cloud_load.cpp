// libFuzzer target: the cloud-loading path as olsa_reconstruct uses it. The input bytes are
// written to a temporary file with each supported extension (.ply, .pcd, .xyz, .txt, .csv, .pts,
// .las; fuzz_las_read goes deeper into LAS) and loaded with io::loadPoints and io::loadCloud;
// both must agree, and either succeed with finite points or fail with a one-line message.
#include <olsa/io/cloud_io.h>

#include <pcl/console/print.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::string scratchPrefix() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/olsa_fuzz_cloud_" + std::to_string(::getpid());
}

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_cloud_load: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // PCL's reader prints its own errors
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = scratchPrefix();
  for (const char* ext : {".ply", ".pcd", ".xyz", ".txt", ".csv", ".pts", ".las"}) {
    const std::string path = prefix + ext;
    {
      std::FILE* f = std::fopen(path.c_str(), "wb");
      if (!f) return 0;
      if (size > 0) std::fwrite(data, 1, size, f);
      std::fclose(f);
    }
    std::vector<Eigen::Vector3d> points;
    olsa::io::LoadReport report;
    std::string error;
    const bool ok = olsa::io::loadPoints(path, points, &report, &error);
    if (ok) {
      check(!points.empty(), "loadPoints succeeded without points");
      for (const auto& p : points) check(p.allFinite(), "loadPoints returned a non-finite point");
      check(report.points_kept() == points.size(), "LoadReport counts disagree with the points");
    } else {
      check(points.empty(), "loadPoints failed but left points");
      check(!error.empty(), "loadPoints failed without a message");
      check(error.find('\n') == std::string::npos, "error message is not one line");
    }
    pcl::PointCloud<pcl::PointXYZ> cloud;
    std::string cloud_error;
    const bool cloud_ok = olsa::io::loadCloud(path, cloud, nullptr, &cloud_error);
    check(cloud_ok == ok, "loadCloud and loadPoints disagree");
    if (cloud_ok) check(cloud.size() == points.size(), "loadCloud and loadPoints differ in size");
    // With normals: the same points, and either no normals or one finite normal per point.
    std::vector<Eigen::Vector3d> with, normals;
    std::string normals_error;
    const bool normals_ok = olsa::io::loadPointsWithNormals(path, with, &normals, nullptr, &normals_error);
    check(normals_ok == ok, "loadPointsWithNormals and loadPoints disagree");
    if (normals_ok) {
      check(with == points, "loadPointsWithNormals returned other points");
      check(normals.empty() || normals.size() == with.size(), "normals are neither absent nor one per point");
      for (const auto& n : normals) check(n.allFinite(), "a non-finite normal");
    } else {
      check(normals.empty(), "loadPointsWithNormals failed but left normals");
    }
    std::remove(path.c_str());
  }
  return 0;
}
