#pragma once
// Private helpers of olsa_io: whole-file reading and number parsing.

#include <string>
#include <string_view>
#include <vector>

namespace olsa::io::detail {

/// Reads the whole file. On failure returns false with "<path>: <problem>" in *error.
bool readWholeFile(const std::string& path, std::string& data, std::string* error);

/// Checks that `path` is an existing, readable, non-empty regular file.
bool checkReadable(const std::string& path, std::string* error);

/// Parses all of `token` as a double (locale-independent; "nan", "inf" and a leading '+' are
/// accepted). Returns false if any character is left over.
bool parseDouble(std::string_view token, double& value);

/// The words of `line`, separated by spaces, tabs and carriage returns.
std::vector<std::string_view> splitWords(std::string_view line);

/// Sets *error (if given) to "<path>: <message>" and returns false.
bool fail(std::string* error, const std::string& path, const std::string& message);

/// `text` shortened to at most `max` characters for messages, control and non-ASCII bytes replaced by ?.
std::string excerpt(std::string_view text, std::size_t max = 40);

}  // namespace olsa::io::detail
