#pragma once
// A horizon triangulated anew from its nodes (a grid's, or any surface's) with closed fault polygons as
// holes: the horizon's border and every polygon become segments (polygon edges longer than the nodes'
// median spacing get points along them), the nodes too close to a polygon (they would make slivers
// against it) are left out, and the triangles inside a polygon go (even-odd, polygon by polygon).
#include "triangulate.hpp"

#include <basinmesh/data/basin_model.hpp>
#include <basinmesh/data/polyline_set.hpp>

namespace basinmesh::delaunay {

struct HorizonTriangulationReport {
  std::size_t polygons = 0;          // closed polylines used (open ones are skipped)
  std::size_t skipped_open = 0;      // open polylines
  std::size_t nodes_dropped = 0;     // horizon nodes nearer a polygon than the clearance
  std::size_t nodes_in_holes = 0;    // horizon nodes inside a polygon
  double max_vertical_distance = 0;  // over the dropped nodes and those in holes' rims: |z - surface|
  double max_polygon_z_offset = 0;   // polygon vertices: |their own z - the horizon's z there|
  double min_angle = 0;              // degrees, in plan
  TriangulateReport triangulation;
};

// Polygons that cross each other or the border are cut where they cross (a new point); throws
// std::invalid_argument when a crossing is too flat to cut, naming both, or a polygon point lies
// outside the horizon's triangles. The polygon points take the horizon's z (linear in its own
// triangles): the surface stays the horizon's; their own z is only reported.
// `clearance`: a node nearer to a polygon edge than this fraction of the edge's mean neighbour
// spacing is dropped.
void triangulate_horizon(Surface& horizon, const PolylineSet& polygons, double clearance,
                         HorizonTriangulationReport& report);

}  // namespace basinmesh::delaunay
