// libFuzzer target: the LAS reader. The input bytes are written to a temporary .las file and read
// with io::readLas, then loaded with io::loadPoints and with -classes 2,9 (io::LoadOptions).
// Success means one attribute per point, finite scales, points that agree with the loader's;
// failure an empty result and a one-line message; the header's count never allocates beyond the
// file.
#include <olsa/io/cloud_io.h>
#include <olsa/io/las_reader.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::string scratchPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/olsa_fuzz_las_" + std::to_string(::getpid()) + ".las";
}

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_las_read: %s\n", what);
    std::abort();
  }
}

void checkFailure(bool ok, const std::string& error, std::size_t size) {
  if (ok) return;
  check(size == 0, "failed but left points");
  check(!error.empty(), "failed without a message");
  check(error.find('\n') == std::string::npos, "error message is not one line");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = scratchPath();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  olsa::io::LasCloud cloud;
  std::string error;
  const bool ok = olsa::io::readLas(path, cloud, &error);
  checkFailure(ok, error, cloud.points.size());
  if (ok) {
    const std::size_t n = cloud.points.size();
    check(n == cloud.header.point_count, "points differ from the header's count");
    check(n * cloud.header.record_length <= size, "more point bytes than the file holds");
    check(cloud.classification.size() == n && cloud.return_number.size() == n && cloud.number_of_returns.size() == n &&
              cloud.intensity.size() == n,
          "attributes are not one per point");
    for (int k = 0; k < 3; ++k) check(std::isfinite(cloud.header.scale[k]) && cloud.header.scale[k] != 0, "bad scale accepted");
  }
  std::vector<Eigen::Vector3d> points;
  olsa::io::LoadReport report;
  std::string load_error;
  const bool load_ok = olsa::io::loadPoints(path, points, &report, &load_error);
  checkFailure(load_ok, load_error, points.size());
  if (load_ok) {
    check(ok, "the loader accepted what the reader refused");
    for (const auto& p : points) check(p.allFinite(), "a non-finite point");
    check(report.points_kept() == points.size(), "LoadReport counts disagree with the points");
  }
  olsa::io::LoadOptions options;
  options.classes = {2, 9};
  std::vector<Eigen::Vector3d> kept;
  const bool kept_ok = olsa::io::loadPointsWithNormals(path, kept, nullptr, options, &report, &load_error);
  checkFailure(kept_ok, load_error, kept.size());
  if (kept_ok) check(kept.size() <= points.size() && report.points_kept() == kept.size(), "-classes kept too many points");
  std::remove(path.c_str());
  return 0;
}
