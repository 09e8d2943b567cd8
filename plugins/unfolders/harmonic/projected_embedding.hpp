#pragma once
// The plan projection of a sewn horizon, its fault gaps closed: every triangle edge as close as it
// can be (least squares) to its own 3D edge seen from above, the fixed vertices given. Where no
// fault cuts, and the border is fixed at its own xy, this is the projection itself: uv = xy, so
// a grid laid in uv lands on the same plan position on every horizon. Across a fault the sewn
// lips take one position; the edges around them stretch or shrink by the gap (the heave), spread
// harmonically over the horizon. Not one-to-one by construction: the caller checks.
#include <basinmesh/data/unfolded_model.hpp>

#include <optional>
#include <vector>

namespace basinmesh::unfolding {

// Positions of the horizon's uv vertices (count n); `fixed` says which are given.
std::vector<Vec2> projected_embedding(const UnfoldedHorizon& horizon, std::size_t n,
                                      const std::vector<std::optional<Vec2>>& fixed);

}  // namespace basinmesh::unfolding
