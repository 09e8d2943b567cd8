#pragma once
// The worst quads lifted one node at a time, after the descent. The descent lowers a sum, and the
// floor that keeps the stack's worst quad from getting worse makes the optimizer hold that quad's
// corners: the minimum it leaves is the one it found. Here each movable corner of a quad near the
// worst (below worst + margin (1 - worst)) moves in plan, by a compass search, landed on its own
// horizon inside its own fault block (HorizonPlan). A step is kept only if the worst of the whole
// quads around the node does not fall and their worst + 3 x their mean rises (max-min alone bent
// the neighbours: on modelA2 it lowered the mean orthogonality), nothing around the node folds in
// plan, and no column hexahedron around it falls under the objective's floor (or its own start,
// if that is lower). The stack's quads worst first, whatever their horizon: the result does not
// depend on the thread count.
#include "horizon_plan.hpp"

#include <basinmesh/data/grid_stack.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace basinmesh::optimization {

struct MovedNode {
  std::size_t horizon, node;
  Vec3 xyz;  // where it was before the move
  Vec2 uv;
};

struct LiftReport {
  std::size_t quads = 0;                     // quads lifted
  std::size_t moves = 0;                     // accepted node moves
  double worst_before = 1, worst_after = 1;  // the stack's worst whole-quad orthogonality
  std::vector<MovedNode> moved;              // in move order: undone in reverse, they put the stack back
  bool undone = false;                       // by the optimizer's guard: it made a grid measure worse
};

// Every whole quad's orthogonality (kernel quad_orthogonality, as analyzers.quality reports it),
// indexed like its node (i,j); 2 for a quad a fault cuts along its diagonal and the last row and column.
std::vector<double> whole_quad_orthogonality(const GridStack& grids, const HorizonGrid& g);

// What the moves keep, for the optimizer's guard. All moves together add at most below_slack
// whole quads under orthogonality_floor and past_slack column edges tilted past tilt_ceiling
// (degrees): the quantiles; lower the sum of the quads' orthogonality by at most
// orthogonality_slack and raise the sum of the edges' tilts (degrees) by at most tilt_slack: the
// means.
struct LiftBounds {
  double orthogonality_floor = 0;
  double tilt_ceiling = 90;
  std::int64_t below_slack = std::numeric_limits<std::int64_t>::max() / 2;
  std::int64_t past_slack = std::numeric_limits<std::int64_t>::max() / 2;
  double orthogonality_slack = std::numeric_limits<double>::infinity();
  double tilt_slack = std::numeric_limits<double>::infinity();
};

// movable[h][v]: node v of horizon h may move (one copy, interior, off the fault paths). The quads
// lifted are those below the stack's worst + margin (1 - worst).
void lift_worst_quads(GridStack& grids, const std::vector<std::vector<std::uint8_t>>& movable, double margin,
                      std::vector<std::unique_ptr<smoothing::HorizonPlan>>& plans, LiftReport& report,
                      LiftBounds bounds = {});

}  // namespace basinmesh::optimization
