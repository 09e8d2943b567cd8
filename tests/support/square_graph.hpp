#pragma once
// The boundary of the square [lo, hi]^2 as a planar straight-line graph: `per_side` points per side,
// counter-clockwise from (lo, lo), the sides labelled 1 (bottom), 2 (right), 3 (top), 4 (left).
#include <basinmesh/data/triangle_mesh_2d.hpp>

namespace basinmesh::test {

inline TriangleMesh2D square_graph(int per_side, double lo = 0, double hi = 1) {
  TriangleMesh2D graph;
  const double corners[5][2] = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}, {lo, lo}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k) {
      const double t = static_cast<double>(k) / per_side;
      graph.points.insert(graph.points.end(), {corners[side][0] + t * (corners[side + 1][0] - corners[side][0]),
                                               corners[side][1] + t * (corners[side + 1][1] - corners[side][1])});
      graph.segment_labels.push_back(side + 1);
    }
  const auto count = static_cast<std::int32_t>(4 * per_side);
  for (std::int32_t k = 0; k < count; ++k) graph.segments.insert(graph.segments.end(), {k, (k + 1) % count});
  return graph;
}

}  // namespace basinmesh::test
