#pragma once
// A horizon's triangulation adapted to its curvature: the seed's metric of the horizon's own height
// (its Hessian recovered from the nodes), so that every triangle stays within `error` of the surface
// vertically with as few triangles as that allows; the border and the holes' rims are divided anew in
// the metric, and the new points take the horizon's height, linear in its own triangles.
#include "adaptation.hpp"

#include <basinmesh/data/basin_model.hpp>

namespace basinmesh::adaptation {

struct HorizonAdaptReport {
  std::size_t triangles_before = 0, triangles_after = 0, points_after = 0;
  double max_vertical_error = 0;  // over the horizon's former nodes: |new surface - their z|
  double rms_vertical_error = 0;
  std::vector<AdaptPass> passes;
};

// settings.functions is ignored: the field is the horizon's height. Throws std::invalid_argument for a
// horizon without triangles or without a border.
void adapt_horizon(Surface& horizon, const AdaptSettings& settings, HorizonAdaptReport& report);

}  // namespace basinmesh::adaptation
