// The exact halves of the predicates: the coordinate differences as two-term expansions, the
// determinants expanded over them. Only reached when the filter cannot decide (near-degenerate input).
#include "exact_predicates.hpp"

#include "expansion.hpp"

namespace basinmesh::delaunay {

double orient2d_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto acx = exact_difference(a[0], c[0]), acy = exact_difference(a[1], c[1]);
  const auto bcx = exact_difference(b[0], c[0]), bcy = exact_difference(b[1], c[1]);
  return (acx * bcy - acy * bcx).most_significant();
}

double incircle_exact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const auto adx = exact_difference(a[0], d[0]), ady = exact_difference(a[1], d[1]);
  const auto bdx = exact_difference(b[0], d[0]), bdy = exact_difference(b[1], d[1]);
  const auto cdx = exact_difference(c[0], d[0]), cdy = exact_difference(c[1], d[1]);
  const auto bc = bdx * cdy - cdx * bdy;
  const auto ca = cdx * ady - adx * cdy;
  const auto ab = adx * bdy - bdx * ady;
  const auto alift = adx * adx + ady * ady;
  const auto blift = bdx * bdx + bdy * bdy;
  const auto clift = cdx * cdx + cdy * cdy;
  return (alift * bc + blift * ca + clift * ab).most_significant();
}

}  // namespace basinmesh::delaunay
