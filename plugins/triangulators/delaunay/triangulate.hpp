#pragma once
// A planar straight-line graph (points, segments, hole seeds) to its constrained Delaunay
// triangulation, carved to the region the segments bound.
#include "triangulation.hpp"

#include <basinmesh/data/triangle_mesh_2d.hpp>

#include <functional>

namespace basinmesh::delaunay {

// hull: every triangle of the convex hull; parity: those reached from outside the hull across an odd
// number of segments at the fewest (an outer border keeps its inside, a loop inside it is a hole, an
// island in the hole is kept; for loops that share edges this is the fewest crossings, not even-odd).
enum class Region : std::uint8_t { hull, parity };

struct TriangulateReport {
  TriangulationReport insertion;
  std::size_t carved = 0;             // triangles removed: outside the region or in a hole
  std::size_t unused_points = 0;      // points no triangle kept (merged duplicates, points in holes)
  std::size_t stray_holes = 0;        // hole seeds outside the convex hull, ignored
  std::size_t seeds_on_segments = 0;  // hole seeds on a segment (which side to carve?), ignored
};

// Throws std::invalid_argument for a non-finite point, a segment naming a point that does not exist,
// labels that do not match the segments, crossing segments, or points that all lie on one line.
TriangleMesh2D triangulate(const TriangleMesh2D& graph, Region region, TriangulateReport& report);

// Its steps, for the stages that refine in between. The graph's points, then its segments, inserted
// (crossing segments cut at their crossing point when `split_crossings`, else refused):
Triangulation triangulate_graph(const TriangleMesh2D& graph, bool split_crossings = false);
// Per triangle slot: the fewest segments among those `counts` accepts (by half-edge) crossed on the
// way in from outside the hull.
std::vector<std::int32_t> crossing_depth(const Triangulation& triangulation,
                                         const std::function<bool(std::int32_t)>& counts);
// Per triangle slot: 1 when the triangle belongs to the region and no hole, 0 otherwise (ghosts too).
std::vector<std::uint8_t> region_triangles(const Triangulation& triangulation, const TriangleMesh2D& graph,
                                           Region region, TriangulateReport& report);
// The kept triangles as a mesh: points in id order, those no kept triangle uses dropped (with their
// values in `point_data`, one entry per triangulation point), segment edges with the graph's labels.
TriangleMesh2D extract_mesh(const Triangulation& triangulation, const TriangleMesh2D& graph,
                            const std::vector<std::uint8_t>& kept, const std::vector<NamedArray>& point_data,
                            TriangulateReport& report);

}  // namespace basinmesh::delaunay
