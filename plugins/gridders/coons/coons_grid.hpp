#pragma once
// gridders.coons: a bilinearly blended transfinite (Coons) grid over each
// unfolded horizon, the same ni x nj on every horizon, border nodes by arc
// length between the four corners.
#include <basinmesh/data/grid_stack.hpp>

#include <memory>

namespace basinmesh::gridding {

struct CoonsSettings {
  std::uint32_t cells_i = 100;  // cells along the SW-SE side
  std::uint32_t cells_j = 100;  // cells along the SW-NW side
};

// Throws std::invalid_argument when a Coons grid folds (a strongly non-convex border).
GridStack coons_grids(const std::shared_ptr<const UnfoldedModel>& unfolded, const CoonsSettings& settings);

// A side of the border, from corner a to corner b (indices in the closed border), at n points by arc length.
std::vector<Vec2> sample_side(const Polyline2& border, std::size_t a, std::size_t b, std::uint32_t n);

}  // namespace basinmesh::gridding
