#pragma once
// A mesh from its boundary alone (Pironneau and Hecht's automatic triangulation, seed 001 section 2.1):
// each boundary point weighs the mean length of its segments; an edge longer than its ends' mean
// weight (times `split_ratio`) gets its midpoint, weighing that mean, unless a point is already
// nearer to it than half that length (the midpoints of edges that fan out from one point would crowd);
// and so on until no edge is split. Then the inserted points are smoothed and the triangles below
// `min_angle` get their circumcentre.
#include "triangulate.hpp"

#include <cmath>

namespace basinmesh::delaunay {

struct BoundaryMeshSettings {
  // 1 is the seed's rule (edges end up between half the weight and the weight); sqrt(2), bamg's
  // bound on a unit edge, makes them about one weight long on average.
  double split_ratio = std::sqrt(2.0);
  int smoothing = 3;       // passes of moving each inserted point to the mean of its neighbours
  double min_angle = 20;   // degrees
  int quality_rounds = 8;  // of circumcentre insertion
};

struct BoundaryMeshReport {
  TriangulateReport triangulation;
  std::size_t split_passes = 0;
  std::size_t midpoints = 0;
  std::size_t circumcentres = 0;
  double min_angle = 0;         // degrees, over the output
  std::size_t below_angle = 0;  // output triangles still below the target
};

// The graph's segments bound the region (`region` as for triangulate); its points keep their places.
// The output's point array `h` is each point's weight. Throws as triangulate does.
TriangleMesh2D mesh_from_boundary(const TriangleMesh2D& graph, Region region, const BoundaryMeshSettings& settings,
                                  BoundaryMeshReport& report);

}  // namespace basinmesh::delaunay
