#pragma once
// numpy arrays in and out of the bindings: (N, 3) float64 points read in place, meshes out as
// (V, 3) float64 vertices and (T, 3) int32 triangles.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::python {

/// A C-contiguous float64 array is taken as it is (no copy); anything else numpy converts once.
using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// Raises ValueError unless `a` has the shape (N, 3); `what` names it.
void requireRowsOfThree(const pybind11::array& a, const char* what);

/// The finite rows of an (N, 3) array in order, as the tools' loader keeps them; `skipped` counts
/// the others. Raises ValueError when none is finite, with the loader's message.
std::vector<Eigen::Vector3d> finitePoints(const DoubleArray& points, std::size_t& skipped);

/// Every row of an (N, 3) array (the caller checked the shape).
std::vector<Eigen::Vector3d> rows(const DoubleArray& a);

/// Triangles from an (T, 3) integer array; an index outside int32 becomes -1, which the
/// evaluation refuses as out of range.
std::vector<std::array<std::int32_t, 3>> triangleRows(const pybind11::array& a);

pybind11::array_t<double> vertexArray(const std::vector<Eigen::Vector3d>& vertices);
pybind11::array_t<std::int32_t> triangleArray(const std::vector<std::array<std::int32_t, 3>>& triangles);

/// A tool's JSON report as a dict (Python's json module: numbers read back exactly, null is None),
/// without the keys in `drop` (files and their times).
pybind11::dict reportDict(const std::string& json, const std::vector<std::string>& drop);

}  // namespace olsa::python
