#pragma once
// Python keyword arguments as the command line of a tool: `vertices=400, cuts="auto", force=True`
// becomes `-vertices 400 -cuts auto -force`, parsed by the tool's own option table, so a binding
// accepts, checks and names every value exactly as the tool does.
#include "options.h"

#include <pybind11/pybind11.h>

#include <set>
#include <string>

namespace olsa::python {

/// Parses `kwargs` into `options` (declared already). `function` names the caller in a TypeError
/// for a keyword the table lacks or `excluded` holds (files, printing); a value the table refuses
/// raises ValueError with the tool's message. A flag takes True or False (False: not given); None
/// is not given; a number is written as Python writes it (a float round-trips exactly); a list,
/// tuple or array is its items joined by commas (levels, plane).
void parseKeywords(tools::Options& options, const pybind11::kwargs& kwargs, const char* function,
                   const std::set<std::string>& excluded);

}  // namespace olsa::python
