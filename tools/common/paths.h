#pragma once
// Small path helpers for the tools' up-front output checks.
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace olsa::tools {

/// The directory part of `path` ("." when there is none).
inline std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

inline bool isDirectory(const std::string& dir) {
  struct stat st {};
  return ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

/// Whether `a` and `b` name one file: the same text, or (both existing) the same file by another
/// spelling or link.
inline bool samePath(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code error;
  return std::filesystem::exists(a, error) && std::filesystem::exists(b, error) && std::filesystem::equivalent(a, b, error);
}

}  // namespace olsa::tools
