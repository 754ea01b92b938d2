// Writes a text cloud "x y z [class]" as a LAS file (test/io/las_writer.h: scale 0.01, the offset
// at the data's minimum, the fourth column as the class), for the tool tests that compare the
// meshes of both inputs. Options make the file wrong on purpose.
//   las_from_text IN.txt OUT.las [-format F] [-minor M] [-header_size N] [-declare N] [-laz]
//                 [-class C OUT.txt]   (also: the input's lines of class C, byte for byte, into OUT.txt)
#include "las_writer.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The lines of `text` whose fourth field is `wanted`.
std::string linesOfClass(const std::string& text, const std::string& wanted) {
  std::string kept;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    for (int k = 0; k < 4 && fields >> field; ++k)
      if (k == 3 && field == wanted) kept += line + "\n";
  }
  return kept;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: las_from_text IN.txt OUT.las [-format F] [-minor M] [-header_size N] [-declare N] [-laz] "
                         "[-class C OUT.txt]\n");
    return 2;
  }
  olsa::io::testing::LasSpec spec;
  std::string class_value, class_output;
  bool laz = false;
  for (int i = 3; i < argc; ++i) {
    const std::string option = argv[i];
    const bool has_value = i + 1 < argc;
    if (option == "-laz") laz = true;
    else if (option == "-format" && has_value) spec.format = std::atoi(argv[++i]);
    else if (option == "-minor" && has_value) spec.minor = std::atoi(argv[++i]);
    else if (option == "-header_size" && has_value) spec.header_size = static_cast<std::uint16_t>(std::atoi(argv[++i]));
    else if (option == "-declare" && has_value) spec.declared_points = std::atoll(argv[++i]);
    else if (option == "-class" && i + 2 < argc) {
      class_value = argv[++i];
      class_output = argv[++i];
    } else {
      std::fprintf(stderr, "las_from_text: bad option %s\n", option.c_str());
      return 2;
    }
  }
  spec.legacy_count = spec.format < 6;
  const std::string text = readAll(argv[1]);
  std::string las, problem;
  if (!olsa::io::testing::lasFromText(text, spec, las, problem)) {
    std::fprintf(stderr, "las_from_text: %s: %s\n", argv[1], problem.c_str());
    return 1;
  }
  if (laz) las[104] = static_cast<char>(las[104] | 0x80);
  std::ofstream(argv[2], std::ios::binary | std::ios::trunc) << las;
  if (!class_output.empty()) std::ofstream(class_output, std::ios::binary | std::ios::trunc) << linesOfClass(text, class_value);
  return 0;
}
