// libFuzzer target: the cut-file parser (olsa::segmentation::parseCuts) on arbitrary text, then the
// cuts applied to a few points. Either parse error (std::invalid_argument naming the line) or
// unit-normal half-spaces that partition the points; anything else aborts.
#include <olsa/segmentation/half_space_cuts.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<olsa::segmentation::HalfSpace> cuts;
  try {
    cuts = olsa::segmentation::parseCuts(text);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("olsa: cut file line ", 0) != 0) std::abort();
    return 0;
  }
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 27; ++i) points.push_back({double(i % 3) - 1.0, double((i / 3) % 3) - 1.0, double(i / 9) - 1.0});
  std::size_t total = 0;
  for (const auto& cut : cuts)
    if (!(std::fabs(cut.normal.norm() - 1.0) < 1e-12) || !std::isfinite(cut.offset)) std::abort();
  for (const auto& part : olsa::segmentation::applyCuts(points, cuts)) total += part.indices.size();
  if (total != points.size()) std::abort();
  return 0;
}
