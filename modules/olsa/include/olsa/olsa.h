#pragma once
// The whole public API of olsa: the exact predicates, the dynamic triangulation, the annealing
// optimizer, the PCL adapters (cloud / mesh files, projection frames) and the surface
// reconstruction (the PCL-free pipelines, olsa::LinearSplineApproximation<PointInT> for one height
// field and olsa::ScanReconstruction<PointInT> for cut, optimized and stitched scans).
// Link olsa::olsa.

#include <olsa/geometry/predicates.h>
#include <olsa/geometry/point_triangle_distance.h>
#include <olsa/triangulation/triangulation.h>
#include <olsa/annealing/approximate.h>
#include <olsa/segmentation/half_space_cuts.h>
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/stitching/stitching.h>
#include <olsa/segmentation/height_field_check.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/geometry/projection.h>
#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/surface/linear_spline_approximation.h>
#include <olsa/surface/scan_pipeline.h>
#include <olsa/surface/scan_reconstruction.h>
