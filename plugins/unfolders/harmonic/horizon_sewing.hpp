#pragma once
// Sewing a horizon's fault lips: the two lips of each fault are matched by
// arc length (vertices inserted where one lip has none), then merged, so the
// horizon becomes one disk whose fault traces are interior paths.
#include <basinmesh/data/unfolded_model.hpp>

#include <string>
#include <vector>

namespace basinmesh::unfolding {

struct SewnHorizon {
  // triangles, xyz, triangle_xyz, triangle_block and fault_paths (vertices,
  // ends_inside) are filled; uv and every point position are not yet.
  UnfoldedHorizon horizon;
  std::vector<std::vector<double>> path_t;  // per fault path: normalised arc length of each vertex
  std::vector<Vec3> vertex_xyz;             // per sewn vertex: the mean of its 3D copies
  std::vector<std::uint32_t> border;        // the outer border, counter-clockwise seen from above
  std::vector<double> border_length;        // 3D length of border edge k -> k+1
};

// `where` names the horizon in errors ("horizon H2"); fault_names name faults.
// Throws std::invalid_argument naming what is not supported and where.
SewnHorizon sew_horizon(const Surface& surface, const std::string& where, const std::vector<std::string>& fault_names);

}  // namespace basinmesh::unfolding
