#pragma once
// A small strict command-line parser for the olsa tools.
//
// pcl::console::parse_argument silently ignores unknown options and malformed values; the tools
// must reject both. Options are declared up front (flags, or options taking one value); anything
// else starting with '-' is an error, as is a repeated option, a missing value, or a value that
// does not parse. Arguments that do not start with '-' are positional.

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace olsa::tools {

class Options {
 public:
  /// `name` includes the dash ("-ascii"). `help` should state the default.
  void flag(const std::string& name, const std::string& help) { add(name, "", help, false); }
  void value(const std::string& name, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, true);
  }

  /// Parses argv[1..]. On failure returns false with a one-line message in `error`.
  bool parse(int argc, const char* const* argv, std::string& error) {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg.size() < 2 || arg[0] != '-' || isNumber(arg)) {
        positional_.push_back(arg);
        continue;
      }
      const auto it = specs_.find(arg);
      if (it == specs_.end()) {
        error = "unknown option '" + arg + "' (see -h)";
        return false;
      }
      if (given_.count(arg)) {
        error = "option " + arg + " given twice";
        return false;
      }
      if (it->second.takes_value) {
        if (i + 1 >= argc) {
          error = "option " + arg + " needs a value " + it->second.metavar;
          return false;
        }
        // A declared option name is never a value: `-report -quiet` misses the report's path
        // (negative numbers such as `-plane -1,0,0,5` are still values).
        if (specs_.count(argv[i + 1])) {
          error = "option " + arg + " needs a value " + it->second.metavar + ", got the option " + argv[i + 1];
          return false;
        }
        given_[arg] = argv[++i];
      } else {
        given_[arg] = "";
      }
    }
    return true;
  }

  bool declared(const std::string& name) const { return specs_.count(name) != 0; }
  /// A declared option that takes a value (else a flag).
  bool takesValue(const std::string& name) const { return specs_.at(name).takes_value; }
  bool has(const std::string& name) const { return given_.count(name) != 0; }
  const std::string& valueOf(const std::string& name) const { return given_.at(name); }
  const std::vector<std::string>& positional() const { return positional_; }

  /// The option list for -h, one option a line.
  std::string help() const {
    std::ostringstream out;
    for (const auto& name : order_) {
      const Spec& s = specs_.at(name);
      std::string left = "  " + name + (s.takes_value ? " " + s.metavar : "");
      if (left.size() < 22) left.resize(22, ' ');
      out << left << " " << s.help << "\n";
    }
    return out.str();
  }

  /// Parses all of `text` as a finite double.
  /// A whole number of type Int (an optional leading '+'; nothing else around it).
  template <typename Int>
  static bool parseInteger(std::string_view text, Int& out) {
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return false;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), out);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
  }

  static bool parseDouble(std::string_view text, double& out) {
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return false;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), out);
    return result.ec == std::errc() && result.ptr == text.data() + text.size() && std::isfinite(out);
  }

  /// Parses exactly `count` comma-separated finite doubles ("a,b,c,d").
  static bool parseDoubleList(const std::string& text, std::size_t count, std::vector<double>& out) {
    out.clear();
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = text.find(',', start);
      const std::string_view item = std::string_view(text).substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double value = 0;
      if (!parseDouble(item, value)) return false;
      out.push_back(value);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return out.size() == count;
  }

 private:
  struct Spec {
    std::string metavar;
    std::string help;
    bool takes_value = false;
  };

  void add(const std::string& name, const std::string& metavar, const std::string& help, bool takes_value) {
    specs_[name] = Spec{metavar, help, takes_value};
    order_.push_back(name);
  }

  // "-5" or "-.5e3" is a (positional) number, not an option.
  static bool isNumber(const std::string& arg) {
    double v = 0;
    return parseDouble(arg, v);
  }

  std::map<std::string, Spec> specs_;
  std::vector<std::string> order_;
  std::map<std::string, std::string> given_;
  std::vector<std::string> positional_;
};

}  // namespace olsa::tools
