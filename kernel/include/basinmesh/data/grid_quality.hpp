#pragma once
// The grid measures of DESIGN.md §4, per element of a grid stack: what analyzers.quality reports
// for grids, and what the optimizers judge their result by.
#include <basinmesh/data/grid_stack.hpp>

#include <vector>

namespace basinmesh {

struct GridQuality {
  std::vector<double> orthogonality;       // per whole quad (one a fault does not cut along a diagonal)
  std::vector<double> xy_angle_deviation;  // per whole quad: its largest corner-angle deviation in plan, degrees
  std::vector<double> column_tilt;         // per column edge (one per node and layer): from vertical, degrees
};

BASINMESH_API GridQuality grid_quality(const GridStack& grids);

}  // namespace basinmesh
