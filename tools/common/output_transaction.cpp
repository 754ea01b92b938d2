#include "output_transaction.h"

#include "paths.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>

namespace olsa::tools {

OutputTransaction::~OutputTransaction() {
  if (!committed_) rollback();
}

bool OutputTransaction::plan(const std::string& role, const std::string& path, std::string& error) {
  const std::string dir = directoryOf(path);
  if (!isDirectory(dir)) {
    struct stat st {};
    const char* problem = ::stat(dir.c_str(), &st) == 0 ? "is not a directory" : "does not exist";
    error = path + ": " + role + " directory '" + dir + "' " + problem;
    return false;
  }
  for (const Planned& p : inputs_)
    if (samePath(p.path, path)) {
      error = path + ": the " + role + " file is the " + p.role + " file" + (p.path == path ? "" : " (" + p.path + ")") +
              "; writing it would destroy the " + p.role + ": choose another path";
      return false;
    }
  for (const Planned& p : planned_)
    if (p.path == path) {
      error = path + ": " + role + " must differ from the other output files (it is the " + p.role + ")";
      return false;
    }
  planned_.push_back({role, path});
  return true;
}

bool OutputTransaction::write(const std::string& path, const std::function<bool(const std::string&, std::string&)>& writer,
                              std::string& error) {
  const bool known = std::any_of(planned_.begin(), planned_.end(), [&](const Planned& p) { return p.path == path; });
  if (!known) {
    error = path + ": internal error: an output file that was not planned";
    rollback();
    return false;
  }
  if (!writer(path, error)) {
    rollback();
    return false;
  }
  written_.push_back(path);
  return true;
}

void OutputTransaction::rollback() {
  for (const std::string& path : written_) std::remove(path.c_str());
  written_.clear();
}

}  // namespace olsa::tools
