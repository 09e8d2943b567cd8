#pragma once
// Plan (2D) geometry the gridding stages share: orientation and distance of uv points.
#include <basinmesh/data/geometry.hpp>

#include <cmath>

namespace basinmesh::plane {

// Twice the signed area of triangle (o, a, b): positive counter-clockwise.
inline double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

inline double distance(const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

}  // namespace basinmesh::plane
