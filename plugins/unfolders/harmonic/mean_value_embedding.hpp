#pragma once
// Floater's mean-value embedding: every free vertex is a convex combination
// of its neighbours with weights (tan(δ/2) + tan(γ/2)) / |e| from the 3D
// triangles. The weights are positive, so with a convex fixed border the
// embedding is one-to-one (Floater 2003); extra fixed vertices (shared fault
// paths) lose that guarantee, which the caller checks.
#include <basinmesh/data/unfolded_model.hpp>

#include <optional>
#include <vector>

namespace basinmesh::unfolding {

// Positions of the horizon's uv vertices (count n); `fixed` says which are given.
std::vector<Vec2> mean_value_embedding(const UnfoldedHorizon& horizon, std::size_t n,
                                       const std::vector<std::optional<Vec2>>& fixed);

// Triangles whose uv orientation is not counter-clockwise (area <= 0).
std::vector<std::size_t> folded_triangles(const UnfoldedHorizon& horizon);

}  // namespace basinmesh::unfolding
