#include "keywords.h"

#include <string>
#include <vector>

namespace py = pybind11;

namespace olsa::python {

namespace {

/// One scalar as the command line writes it: an integer (Python int or numpy integer) in decimal,
/// a float by repr (the shortest text that reads back to the same double), a string as it is.
std::string scalarText(py::handle value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (PyIndex_Check(value.ptr())) return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__")) return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
  return py::str(value);
}

/// A value's command-line text: a sequence (not a string) joined by commas.
std::string valueText(py::handle value) {
  if (py::isinstance<py::str>(value) || !py::isinstance<py::iterable>(value)) return scalarText(value);
  std::string text;
  for (const py::handle item : value) text += (text.empty() ? "" : ",") + scalarText(item);
  return text;
}

}  // namespace

void parseKeywords(tools::Options& options, const py::kwargs& kwargs, const char* function,
                   const std::set<std::string>& excluded) {
  std::vector<std::string> args = {function};
  for (const auto& [key, value] : kwargs) {
    const std::string word = key.cast<std::string>(), name = "-" + word;
    if (!options.declared(name) || excluded.count(word) != 0)
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + word + "'");
    if (value.is_none()) continue;
    if (!options.takesValue(name)) {
      if (!py::isinstance<py::bool_>(value))
        throw py::type_error(std::string(function) + "(): " + word + " takes True or False");
      if (value.cast<bool>()) args.push_back(name);
      continue;
    }
    args.push_back(name);
    args.push_back(valueText(value));
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::string error;
  if (!options.parse(static_cast<int>(argv.size()), argv.data(), error)) throw py::value_error(error);
}

}  // namespace olsa::python
