#include "file_util.h"

#include <sys/stat.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>

namespace olsa::io::detail {

bool fail(std::string* error, const std::string& path, const std::string& message) {
  if (error) *error = path + ": " + message;
  return false;
}

bool readWholeFile(const std::string& path, std::string& data, std::string* error) {
  data.clear();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return fail(error, path, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return fail(error, path, "is a directory, not a file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return fail(error, path, std::string("cannot open: ") + std::strerror(errno));
  char buffer[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get());
    data.append(buffer, n);
    if (n < sizeof buffer) {
      if (std::ferror(file.get())) return fail(error, path, std::string("read error: ") + std::strerror(errno));
      break;
    }
  }
  if (data.empty()) return fail(error, path, "file is empty");
  return true;
}

bool checkReadable(const std::string& path, std::string* error) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return fail(error, path, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return fail(error, path, "is a directory, not a file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return fail(error, path, std::string("cannot open: ") + std::strerror(errno));
  if (std::fgetc(file.get()) == EOF) return fail(error, path, "file is empty");
  return true;
}

bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string excerpt(std::string_view text, std::size_t max) {
  std::string out;
  for (const char c : text.substr(0, max)) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(u < 0x20 || u >= 0x7f ? '?' : c);  // ASCII only: a valid one-line message
  }
  if (text.size() > max) out += "...";
  return out;
}

}  // namespace olsa::io::detail
