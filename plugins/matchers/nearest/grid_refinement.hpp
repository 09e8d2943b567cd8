#pragma once
// Local refinement for the matched-node method: where a fault finds too few grid nodes (a crossing
// neither end of its edge can take, a junction no node can reach), one grid line more through that
// cell, on every horizon. A structured grid refines by whole lines: node (i,j) must stay a column
// through the stack, so a line is inserted at i + 1/2 and at j + 1/2 on every horizon alike.
#include <basinmesh/data/grid_stack.hpp>

#include <stdexcept>

namespace basinmesh::matching {

// A fault has too few grid nodes near `at` (uv of horizon `horizon`); refining there may let it match.
struct TooFewNodes : std::invalid_argument {
  TooFewNodes(const std::string& what, std::size_t horizon_index, const Vec2& point)
      : std::invalid_argument(what), horizon(horizon_index), at(point) {}
  std::size_t horizon;
  Vec2 at;
};

// The quad (i,j) of horizon h's grid that holds p, or the quad of the node nearest p.
std::array<std::uint32_t, 2> cell_containing(const GridStack& grids, std::size_t h, const Vec2& p);

// The grids with a line of nodes inserted between columns i and i+1 on every horizon: interior nodes
// at the middle of their grid edge (a chord of a convex quad leaves two convex quads), border nodes
// at the middle of the border between their neighbours, by arc length. Unmatched grids only.
GridStack insert_column(const GridStack& grids, std::uint32_t i);
// The same between rows j and j+1.
GridStack insert_row(const GridStack& grids, std::uint32_t j);

}  // namespace basinmesh::matching
