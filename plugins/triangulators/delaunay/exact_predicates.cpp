// The exact halves of the predicates: the coordinate differences as two-term expansions, the
// determinants expanded over them. Only reached when the filter cannot decide (near-degenerate input).
// Expansion arithmetic is exact only while nothing underflows: differences with a term below 2^-250
// (a product of four would near the subnormals) go to rational arithmetic instead (GMP), exact for any
// doubles.
#include "exact_predicates.hpp"

#include "expansion.hpp"

#include <gmpxx.h>

#include <cmath>
#include <initializer_list>

namespace basinmesh::delaunay {

namespace {

// A term (a difference's rounded value or its tail) so small that products of four would underflow.
bool may_underflow(std::initializer_list<Expansion<2>> differences) {
  for (const auto& d : differences)
    for (std::size_t k = 0; k < d.size; ++k)
      if (std::abs(d.terms[k]) < 0x1p-250) return true;
  return false;
}

double orient2d_rational(const Vec2& a, const Vec2& b, const Vec2& c) {
  const mpq_class acx = mpq_class(a[0]) - c[0], acy = mpq_class(a[1]) - c[1], bcx = mpq_class(b[0]) - c[0],
                  bcy = mpq_class(b[1]) - c[1];
  return sgn(mpq_class(acx * bcy - acy * bcx));
}

double incircle_rational(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const mpq_class adx = mpq_class(a[0]) - d[0], ady = mpq_class(a[1]) - d[1], bdx = mpq_class(b[0]) - d[0],
                  bdy = mpq_class(b[1]) - d[1], cdx = mpq_class(c[0]) - d[0], cdy = mpq_class(c[1]) - d[1];
  return sgn(mpq_class((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                       (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                       (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady)));
}

}  // namespace

double orient2d_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto acx = exact_difference(a[0], c[0]), acy = exact_difference(a[1], c[1]);
  const auto bcx = exact_difference(b[0], c[0]), bcy = exact_difference(b[1], c[1]);
  if (may_underflow({acx, acy, bcx, bcy})) return orient2d_rational(a, b, c);
  return (acx * bcy - acy * bcx).most_significant();
}

double incircle_exact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const auto adx = exact_difference(a[0], d[0]), ady = exact_difference(a[1], d[1]);
  const auto bdx = exact_difference(b[0], d[0]), bdy = exact_difference(b[1], d[1]);
  const auto cdx = exact_difference(c[0], d[0]), cdy = exact_difference(c[1], d[1]);
  if (may_underflow({adx, ady, bdx, bdy, cdx, cdy})) return incircle_rational(a, b, c, d);
  const auto bc = bdx * cdy - cdx * bdy;
  const auto ca = cdx * ady - adx * cdy;
  const auto ab = adx * bdy - bdx * ady;
  const auto alift = adx * adx + ady * ady;
  const auto blift = bdx * bdx + bdy * bdy;
  const auto clift = cdx * cdx + cdy * cdy;
  return (alift * bc + blift * ca + clift * ab).most_significant();
}

}  // namespace basinmesh::delaunay
