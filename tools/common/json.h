#pragma once
// A minimal JSON object writer for the tools' reports: one flat object of numbers, strings,
// booleans and number arrays, keys in insertion order. Doubles are printed with %.17g (they
// round-trip); non-finite doubles become null.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace olsa::tools {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value) { return raw(key, number(value)); }
  JsonObject& add(const std::string& key, std::int64_t value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, std::uint64_t value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, int value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonObject& add(const std::string& key, const std::string& value) { return raw(key, quote(value)); }
  JsonObject& add(const std::string& key, const char* value) { return raw(key, quote(value)); }
  JsonObject& add(const std::string& key, const std::vector<double>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + number(values[i]);
    return raw(key, text + "]");
  }

  JsonObject& add(const std::string& key, const std::vector<std::string>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + quote(values[i]);
    return raw(key, text + "]");
  }

  /// The object, one key a line, with a trailing newline.
  std::string str() const { return "{\n" + body_ + "\n}\n"; }

  static std::string number(double value) {
    if (!std::isfinite(value)) return "null";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
  }

  static std::string quote(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            out += buffer;
          } else {
            out += c;
          }
      }
    }
    return out + "\"";
  }

 /// A value already in JSON (a nested object or array).
  JsonObject& raw(const std::string& key, const std::string& value) {
    if (!body_.empty()) body_ += ",\n";
    body_ += "  " + quote(key) + ": " + value;
    return *this;
  }

 private:
  std::string body_;
};

}  // namespace olsa::tools
