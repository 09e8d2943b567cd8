#pragma once
// matchers.nearest: the matched-node method (Ran et al. 2012; EP 2 275 994).
// For each grid edge a fault path crosses, in order along the path, the end
// nearer the crossing moves onto it, unless that end has moved already, is a
// corner, would leave the border, or would leave a quad non-convex or with an
// angle past max_angle; then the other end moves. The moved nodes form a
// chain of grid edges and quad diagonals: the fault's walls in the grid.
#include <basinmesh/data/grid_stack.hpp>
#include <stdexcept>

namespace basinmesh::matching {

struct MatchSettings {
  bool shared = true;                 // one chain per fault, the same (i,j) on every horizon
  double max_angle = 160.0;           // degrees: no quad angle may pass it (nor fall below 180 - it)
  std::uint32_t max_refinements = 4;  // rounds of a column and a row inserted where nodes are too few
  int threads = 1;                    // grids following their moved nodes at once
};

// The shared chains cannot be followed: a fault's trace moves too far between horizons for one
// grid line (placement per_horizon can).
struct SharedChainsFold : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// A fault's chain still has a gap after every refinement: a larger max_angle may close it.
struct ChainGap : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct MatchReport {
  std::size_t moved = 0;    // node moves, summed over horizons
  std::size_t refused = 0;  // crossings where neither end could move
  std::size_t chain_nodes = 0;
  std::size_t diagonals = 0;  // quads a fault cuts along a diagonal
  std::size_t refined = 0;    // grid lines inserted, on every horizon
};

// Throws ChainGap when a fault's chain has a gap, naming where, that refining the grid there
// max_refinements times did not close.
GridStack match_fault_paths(const GridStack& grids, const MatchSettings& settings, MatchReport& report);

}  // namespace basinmesh::matching
