#pragma once
// "Write everything or leave nothing" for a tool's output files. Every path is declared first
// (plan), so that a missing directory, two outputs on one path or an output that is an input
// (protect) fail before any work; each file is then written atomically through write(); if a
// later write fails, or the transaction is destroyed without commit() (an exception, an early
// return), every file it wrote is removed.
#include <functional>
#include <string>
#include <vector>

namespace olsa::tools {

class OutputTransaction {
 public:
  OutputTransaction() = default;
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  /// Removes every file written unless commit() was called.
  ~OutputTransaction();

  /// Declares an input file, which no output may overwrite (`role` names it, e.g. "input").
  void protect(const std::string& role, const std::string& path) { inputs_.push_back({role, path}); }
  /// Declares an output file (`role` names it in messages, e.g. "output", "report", "-svg").
  /// False with a message when its directory does not exist (or is not a directory), another
  /// declared output has the same path or it is a protected input (samePath).
  bool plan(const std::string& role, const std::string& path, std::string& error);
  /// Writes a declared file with `writer(path, error)` (an atomic writer: all or nothing). On
  /// failure every file written so far is removed, the message is in `error` and false returned.
  bool write(const std::string& path, const std::function<bool(const std::string&, std::string&)>& writer,
             std::string& error);
  /// Keeps every file written.
  void commit() { committed_ = true; }
  /// Removes every file written so far (also what the destructor does without commit()).
  void rollback();

  const std::vector<std::string>& written() const { return written_; }

 private:
  struct Planned {
    std::string role, path;
  };
  std::vector<Planned> planned_, inputs_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

}  // namespace olsa::tools
