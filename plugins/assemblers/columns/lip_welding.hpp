#pragma once
// Two lips that cross on a fault between two grid nodes have no conforming
// cut: near a tip the two lips of one horizon swap sides (a throw of +3 m at
// one node, -1 m at the next), and where a throw equals a layer's thickness a
// hanging-wall lip crosses a foot-wall lip of the next horizon. Such lips are
// welded at both nodes, each pair of copies moved to its midpoint, when they
// are within `tolerance` there; the move is at most the change of the gap
// over one cell, so it vanishes as the grid is refined, and the largest one
// is reported. Lips that cross farther apart are refused.
#include "fault_conformity.hpp"

namespace basinmesh::assembly {

struct WeldReport {
  std::size_t pairs = 0;  // copies welded
  double largest_move = 0;
};

// Rewrites the cells' point ids and the pillars; tolerance is a height.
WeldReport weld_crossing_lips(std::vector<ColumnCell>& cells,
                              std::unordered_map<std::size_t, std::vector<std::int64_t>>& pillars, double tolerance,
                              VolumeMesh& mesh);

}  // namespace basinmesh::assembly
