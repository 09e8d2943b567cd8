#pragma once
// A new mesh of a mesh's domain whose edges are about 1 long in a metric given at its points
// (anisotropic remeshing, as bamg does it, built on the constrained Delaunay triangulation):
// 1. the boundary, its segments chained between corners (points where the label changes or the border
//    turns), is divided anew into pieces of metric length about 1;
// 2. every edge longer than sqrt(2) in the metric gets its midpoint unless a point is nearer to it
//    than half that (in the metric), until none is left (or a pass adds fewer than 0.1 % of the points);
// 3. edges are swapped to the Delaunay property of the metric (each quadrilateral mapped by the mean
//    of its corners' metrics), a few sweeps;
// then 2 and 3 once more. The metric between the given points is linear in their triangles.
#include "metric.hpp"

#include <basinmesh/data/triangle_mesh_2d.hpp>

#include <vector>

namespace basinmesh::adaptation {

struct RemeshReport {
  std::size_t boundary_points = 0;
  std::size_t midpoints = 0;
  std::size_t swaps = 0;
};

// `background`: a triangle mesh with its boundary as segments; `metric`: one per point of it.
TriangleMesh2D remesh_in_metric(const TriangleMesh2D& background, const std::vector<Metric>& metric,
                                RemeshReport& report);

}  // namespace basinmesh::adaptation
