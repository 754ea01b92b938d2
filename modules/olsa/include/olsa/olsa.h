#pragma once
// The whole public API of olsa, for a user who links olsa::olsa: the one reconstruction pipeline
// (surface::reconstruct) and its PCL classes (olsa::LinearSplineApproximation<PointInT> for one
// height field, olsa::ScanReconstruction<PointInT> for split, optimized and stitched scans), the
// optimizer on a projected sub-domain, the exact predicates, the dynamic triangulation, the
// segmentation and stitching steps, tiled surveys with crack-free seams, cloud and mesh files, and the evaluation of a mesh against a
// cloud in both directions.

#include <olsa/geometry/point_triangle_distance.h>
#include <olsa/geometry/predicates.h>
#include <olsa/geometry/principal_axes.h>
#include <olsa/geometry/projection.h>
#include <olsa/mesh/edge_table.h>
#include <olsa/triangulation/triangulation.h>
#include <olsa/annealing/approximate.h>
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/half_space_cuts.h>
#include <olsa/segmentation/height_field_check.h>
#include <olsa/segmentation/patches.h>
#include <olsa/stitching/stitching.h>
#include <olsa/tiling/tiled_survey.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/surface/float32_rounding.h>
#include <olsa/surface/linear_spline_approximation.h>
#include <olsa/surface/scan_pipeline.h>
#include <olsa/surface/scan_reconstruction.h>
#include <olsa/evaluation/mesh_evaluation.h>
