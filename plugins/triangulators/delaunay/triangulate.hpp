#pragma once
// A planar straight-line graph (points, segments, hole seeds) to its constrained Delaunay
// triangulation, carved to the region the segments bound.
#include "triangulation.hpp"

#include <basinmesh/data/triangle_mesh_2d.hpp>

namespace basinmesh::delaunay {

// hull: every triangle of the convex hull; parity: those inside an odd number of closed segment
// loops (an outer border keeps its inside, a loop inside it is a hole, an island in the hole is kept).
enum class Region : std::uint8_t { hull, parity };

struct TriangulateReport {
  TriangulationReport insertion;
  std::size_t carved = 0;         // triangles removed: outside the region or in a hole
  std::size_t unused_points = 0;  // points no triangle kept (merged duplicates, points in holes)
  std::size_t stray_holes = 0;    // hole seeds outside the convex hull
};

// Throws std::invalid_argument for a non-finite point, a segment naming a point that does not exist,
// labels that do not match the segments, crossing segments, or points that all lie on one line.
TriangleMesh2D triangulate(const TriangleMesh2D& graph, Region region, TriangulateReport& report);

}  // namespace basinmesh::delaunay
