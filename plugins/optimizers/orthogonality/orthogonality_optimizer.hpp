#pragma once
// optimizers.orthogonality: every horizon's free nodes moved in plan to lower the objective of
// orthogonality_objective.hpp (squared corner cosines in 3D, and a pull back to the start), by
// steepest descent with the Armijo rule (seed 001), the gradient by forward-mode automatic
// differentiation. Between rounds the nodes land on their own horizon inside their own fault block
// (HorizonPlan) and the heights are linearised again; a round whose landed grid is not better
// than the one before it, or is folded in plan, is undone. The grid that comes out is never worse
// than the one that went in, by the objective, and never folded.
//
// Why not a Laplacian: harmonic smoothing spreads the distortion a matched fault node makes, and
// on modelA2 lowers the mean orthogonality (0.986 -> 0.984 with per_horizon); this minimises it.
#include <basinmesh/data/grid_stack.hpp>

namespace basinmesh::optimization {

struct OrthogonalitySettings {
  double stiffness = 1e-3;             // the pull towards the start, per squared mean edge length
  double exponent = 1;                 // each corner counts (cos^2)^exponent: above 1 the worst corners weigh more
  bool free_fault_neighbours = false;  // the nodes beside a fault path move too
  double threshold = 0.9;              // quads with a worse orthogonality are the ones straightened
  int reach = 3;                       // rings of nodes around them that move
  int rounds = 3;                      // landings on the horizon
  int max_iterations = 30;             // descent steps per round
  int threads = 1;                     // horizons in parallel; the result does not depend on it
};

struct OrthogonalityReport {
  std::size_t free = 0;          // nodes that may move, over all horizons
  std::size_t iterations = 0;    // accepted descent steps
  std::size_t halvings = 0;      // Armijo step halvings
  std::size_t kept = 0;          // landings refused (off the node's block): the node stayed
  std::size_t undone = 0;        // rounds undone
  double before = 0, after = 0;  // sum of the corner terms over the quads free nodes touch
};

GridStack optimize_orthogonality(const GridStack& grids, const OrthogonalitySettings& settings,
                                 OrthogonalityReport& report);

}  // namespace basinmesh::optimization
