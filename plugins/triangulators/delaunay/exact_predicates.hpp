#pragma once
// Robust planar predicates: a floating-point evaluation with Shewchuk's forward error bound, and
// exact expansion arithmetic when the bound cannot vouch for the sign. The signs are always exact.
#include <basinmesh/data/geometry.hpp>

#include <cmath>

namespace basinmesh::delaunay {

// Below this, the filters' relative error bounds no longer cover the absolute error of underflow.
inline constexpr double kTiny = 0x1p-900;

double orient2d_exact(const Vec2& a, const Vec2& b, const Vec2& c);
double incircle_exact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 when collinear (twice the signed area,
// or a value of its sign when exact arithmetic decided).
inline double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  constexpr double kEpsilon = 0x1p-53;
  constexpr double kBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
  const double left = (a[0] - c[0]) * (b[1] - c[1]);
  const double right = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = left - right, sum = std::abs(left) + std::abs(right);
  // The bound holds while nothing underflows: a sum near the subnormals goes to the exact path.
  if (std::abs(det) > kBound * sum && sum > kTiny) return det;
  return orient2d_exact(a, b, c);
}

// > 0 when d lies inside the circle through a, b, c (counter-clockwise), < 0 outside, 0 on it.
inline double incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  constexpr double kEpsilon = 0x1p-53;
  constexpr double kBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;
  const double adx = a[0] - d[0], ady = a[1] - d[1];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1];
  const double bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy, ab = adx * bdy - bdx * ady;
  const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
  const double det = alift * bc + blift * ca + clift * ab;
  const double permanent = (std::abs(bdx * cdy) + std::abs(cdx * bdy)) * alift +
                           (std::abs(cdx * ady) + std::abs(adx * cdy)) * blift +
                           (std::abs(adx * bdy) + std::abs(bdx * ady)) * clift;
  if (std::abs(det) > kBound * permanent && permanent > kTiny) return det;
  return incircle_exact(a, b, c, d);
}

}  // namespace basinmesh::delaunay
