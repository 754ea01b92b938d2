// The Python module olsa: olsa_reconstruct and olsa_evaluate on numpy arrays, with the tools'
// options, checks, messages and reports.
#include "bindings.h"

#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(olsa, m) {
  m.doc() = "Optimal linear spline approximation: a point cloud to a triangle mesh with exactly the requested number "
            "of vertices (simulated annealing), and the distances of a mesh to a cloud.";
  m.attr("__version__") = OLSA_VERSION;
  m.def("reconstruct", &olsa::python::reconstruct, py::arg("points"), py::arg("vertices") = py::none(),
        R"(reconstruct(points, vertices=None, **options) -> (vertices, triangles, report)

The pipeline of olsa_reconstruct on an (N, 3) float64 array (a C-contiguous float64 array is read
in place; anything else is converted once by numpy). Non-finite rows are skipped and counted, as
the tool's loader does. The GIL is released while it runs. The same points, options and seed give
the same mesh, bit for bit, and the same mesh as olsa_reconstruct on a file holding these points.

vertices: the exact vertex count (default 400, the tool's).
options: olsa_reconstruct's options without the dash, checked as the tool checks them (the same
  messages, raised as ValueError): seed, iterations, quality ("fast", "default", "best"), seconds
  (a time budget: report["iterations"] and report["steps_per_level"] as iterations and
  steps_per_temperature reproduce the mesh), move_vertex, local_factor, cooling,
  steps_per_temperature, start_acceptance, start_temperature_factor, refit_every, init, heights, height_prior, domain,
  levels (a list), max_error, max_error_norm, force (True/False), plane ("auto", "lsq" or
  (a, b, c, d)), cuts ("auto", "halfspaces", "patches" or a cut file), estimate_normals, budget,
  trim, threads, no_evaluate. `olsa_reconstruct -h` lists every default.

Returns the finest mesh: vertices (V, 3) float64 (the pipeline's double-precision coordinates),
triangles (T, 3) int32, and the report as a dict: the keys and values of olsa_reconstruct's -report
but its files and their times (input, output, load_ms, save_ms); its distance keys measure the mesh
as the tool writes it (float32 coordinates unless report["float64"]). With levels, also
report["level_meshes"]: a (vertices, triangles) pair per level, coarse first.)");
  m.def("evaluate", &olsa::python::evaluate, py::arg("points"), py::arg("vertices"), py::arg("triangles"),
        R"(evaluate(points, vertices, triangles, **options) -> dict

olsa_evaluate's figures of a mesh against an (N, 3) cloud: both directions of the 3D distance
(rms_cloud_to_mesh, max_cloud_to_mesh, rms_mesh_to_cloud, max_mesh_to_cloud, ...), hausdorff,
two_sided_rms, median_spacing, diagonal, the vertical residuals and the validity counts: the keys
and values of olsa_evaluate's -report but its files and their load times. Non-finite cloud rows are
skipped and counted. float32 vertices are taken as a mesh stored in float32 (as olsa_evaluate reads
a float32 file), anything else as float64. The GIL is released while it runs.

options: plane ("auto", "lsq" or (a, b, c, d)), samples, seed, as olsa_evaluate's.)");
}
