#pragma once
// The faults inside the fault bands, rebuilt from their lips: every lip of every horizon, both
// sides, is a chain of points; the chains are sorted down the fault into slots and each two
// slots next to each other are zipped along the strike into triangles, so that both sides and
// every layer meet the same fault triangles. Where the throw grows past a layer's thickness a
// lip crosses one of the other side (modelA4's F1): both get a point at the crossing and the two
// slots swap their tails there, so that slots never cross; the two horizons meet at that point.
#include "fault_bands.hpp"

#include <map>
#include <tuple>

namespace basinmesh::assembly {

struct FaultSurface {
  struct Triangle {
    std::array<std::int64_t, 3> corners;
    std::array<std::int32_t, 2> layers;  // CavityFacet::layers
    std::int32_t tag;                    // the fault's face tag
  };
  std::vector<Triangle> triangles;
  std::vector<std::vector<std::int64_t>> traces;  // per fault, per end: its lip ends from the top down
  std::map<std::int64_t, std::pair<std::size_t, std::size_t>> trace_position;  // lip end -> (trace, position)
  // Lip edges (u, v) cut at a crossing point x: the horizon faces on them are cut there too.
  std::vector<std::tuple<std::int64_t, std::int64_t, std::int64_t>> splits;
  std::size_t crossings = 0;
  std::size_t tip_points = 0;  // points added on the faults' tip lines
};

// Its steps:
// - per fault, per end of its lips (front, back): the fault it ends on there, or -1;
std::vector<std::array<std::int32_t, 2>> fault_hosts(const FaultLips& lips);
// - two chains zipped into triangles along the strike, from p[x] and q[y] to p[p_end] and
//   q[q_end], given their points' strike positions: corners index p (0, 1, ...) or q (-1, -2,
//   ...), each triangle an edge of one chain and a point of the other, in strike order;
std::vector<std::array<std::int32_t, 3>> zip_by_strike(const std::vector<double>& p, const std::vector<double>& q,
                                                       std::size_t x, std::size_t p_end, std::size_t y,
                                                       std::size_t q_end);
// - triangles with an edge (u, v) that holds further points (in order from u) split in a fan
//   from the opposite corner through them.
std::vector<FaultSurface::Triangle> split_on_edges(
    const std::vector<FaultSurface::Triangle>& triangles,
    const std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::int64_t>>& points);

// Adds the crossing points to the mesh. Throws std::invalid_argument for a lip that turns back
// along the strike or lips of one side that cross (horizons that cross).
FaultSurface rebuild_faults(const GridStack& grids, const FaultLips& lips, VolumeMesh& mesh);

}  // namespace basinmesh::assembly
