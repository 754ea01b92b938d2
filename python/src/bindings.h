#pragma once
// The two functions of the Python module olsa, on numpy arrays.
#include "arrays.h"

#include <pybind11/pybind11.h>

namespace olsa::python {

/// olsa.reconstruct(points, vertices=None, **options) -> (vertices, triangles, report): the
/// pipeline of olsa_reconstruct (surface::reconstruct) with that tool's options and report.
pybind11::tuple reconstruct(const DoubleArray& points, const pybind11::object& vertices, const pybind11::kwargs& options);

/// olsa.evaluate(points, vertices, triangles, **options) -> report: olsa_evaluate's figures.
pybind11::dict evaluate(const DoubleArray& points, const pybind11::array& vertices, const pybind11::array& triangles,
                        const pybind11::kwargs& options);

}  // namespace olsa::python
