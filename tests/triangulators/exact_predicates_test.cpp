// The predicates' signs against exact integer arithmetic, on inputs built to be degenerate or within
// an ulp of it, where a plain floating-point evaluation gives wrong signs.
#include "exact_predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace basinmesh::delaunay {
namespace {

__extension__ typedef __int128 Int;  // GCC and Clang: 128-bit integers, exact for these determinants

int sign(Int v) { return (v > 0) - (v < 0); }
int sign(double v) { return (v > 0) - (v < 0); }

// Lattice points: coordinate = offset + X * 2^-20, X an integer below 2^28, so every double is exact
// and the determinants, computed on X, fit in 128 bits.
struct Lattice {
  double offset;
  [[nodiscard]] Vec2 at(std::int64_t x, std::int64_t y) const {
    return {offset + std::ldexp(static_cast<double>(x), -20), offset + std::ldexp(static_cast<double>(y), -20)};
  }
};

int orient_oracle(const std::int64_t* a, const std::int64_t* b, const std::int64_t* c) {
  return sign(Int(a[0] - c[0]) * Int(b[1] - c[1]) - Int(a[1] - c[1]) * Int(b[0] - c[0]));
}

int incircle_oracle(const std::int64_t* a, const std::int64_t* b, const std::int64_t* c, const std::int64_t* d) {
  const Int adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0], bdy = b[1] - d[1], cdx = c[0] - d[0],
            cdy = c[1] - d[1];
  return sign((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
              (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady));
}

TEST(ExactPredicates, OrientationOfNearlyCollinearPointsAgreesWithIntegerArithmetic) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<std::int64_t> coordinate(0, (1LL << 27) - 1), nudge(-2, 2);
  int zeros = 0;
  for (double offset : {0.0, 1024.0, 1e6 - 0.5}) {
    const Lattice lattice{offset};
    for (int trial = 0; trial < 20000; ++trial) {
      std::int64_t a[2] = {coordinate(random), coordinate(random)};
      std::int64_t b[2] = {coordinate(random), coordinate(random)};
      // c on the line through a and b (a step of their direction over its gcd), then nudged.
      const std::int64_t dx = b[0] - a[0], dy = b[1] - a[1], g = std::max<std::int64_t>(1, std::gcd(dx, dy));
      const std::int64_t k = trial % 5 - 2;
      std::int64_t c[2] = {a[0] + k * dx / g + nudge(random), a[1] + k * dy / g + nudge(random)};
      const int expected = orient_oracle(a, b, c);
      const Vec2 pa = lattice.at(a[0], a[1]), pb = lattice.at(b[0], b[1]), pc = lattice.at(c[0], c[1]);
      ASSERT_EQ(sign(orient2d(pa, pb, pc)), expected) << trial;
      ASSERT_EQ(sign(orient2d(pb, pc, pa)), expected) << trial;
      ASSERT_EQ(sign(orient2d(pb, pa, pc)), -expected) << trial;
      zeros += expected == 0;
    }
  }
  EXPECT_GT(zeros, 1000);  // the degenerate case is really exercised
}

TEST(ExactPredicates, OrientationAtUlpSpacingNearAHalf) {
  // Kettner et al., "Classroom examples of robustness problems": p = (0.5 + i u, 0.5 + j u) against
  // the line through (12, 12) and (24, 24); exactly, the sign is that of j - i (p above the line:
  // counter-clockwise). Plain doubles get a good share of them wrong.
  const double u = std::ldexp(1.0, -53);
  int wrong_in_doubles = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const Vec2 p{0.5 + i * u, 0.5 + j * u};
      const int expected = (j > i) - (j < i);
      ASSERT_EQ(sign(orient2d(p, {12, 12}, {24, 24})), expected) << i << ' ' << j;
      wrong_in_doubles += sign((p[0] - 24) * (12 - 24) - (p[1] - 24) * (12 - 24)) != expected;
    }
  EXPECT_GT(wrong_in_doubles, 500);
}

TEST(ExactPredicates, InCircleOfCocircularLatticePointsAgreesWithIntegerArithmetic) {
  std::mt19937_64 random(11);
  std::uniform_int_distribution<std::int64_t> centre(1LL << 20, (1LL << 26)), scale(1, 1 << 12), nudge(-1, 1);
  // Integer points on a circle of radius 5 m: (3, 4) and its mirror images and swaps.
  const std::int64_t on_circle[][2] = {{3, 4}, {4, 3}, {-3, 4}, {-4, -3}, {0, 5}, {5, 0}, {-5, 0}, {3, -4}};
  int zeros = 0;
  for (double offset : {0.0, 4096.0}) {
    const Lattice lattice{offset};
    for (int trial = 0; trial < 20000; ++trial) {
      const std::int64_t cx = centre(random), cy = centre(random), m = scale(random);
      std::int64_t p[4][2];
      for (int k = 0; k < 4; ++k) {
        const auto& o = on_circle[(trial + 3 * k) % 8];
        p[k][0] = cx + m * o[0];
        p[k][1] = cy + m * o[1];
      }
      if (trial % 2 == 1) p[3][trial % 4 == 1 ? 0 : 1] += nudge(random);
      if (orient_oracle(p[0], p[1], p[2]) == 0) continue;
      const int expected = incircle_oracle(p[0], p[1], p[2], p[3]);
      Vec2 q[4];
      for (int k = 0; k < 4; ++k) q[k] = lattice.at(p[k][0], p[k][1]);
      ASSERT_EQ(sign(incircle(q[0], q[1], q[2], q[3])), expected) << trial;
      ASSERT_EQ(sign(incircle(q[1], q[2], q[0], q[3])), expected) << trial;
      ASSERT_EQ(sign(incircle(q[1], q[0], q[2], q[3])), -expected) << trial;
      zeros += expected == 0;
    }
  }
  EXPECT_GT(zeros, 5000);
}

TEST(ExactPredicates, InCircleOfRandomPointsAgreesWithIntegerArithmetic) {
  std::mt19937_64 random(3);
  std::uniform_int_distribution<std::int64_t> coordinate(0, (1LL << 27) - 1);
  for (int trial = 0; trial < 50000; ++trial) {
    std::int64_t p[4][2];
    for (auto& point : p)
      for (auto& c : point) c = coordinate(random);
    const int expected = incircle_oracle(p[0], p[1], p[2], p[3]);
    const Lattice lattice{trial % 2 == 0 ? 0.0 : 100.0};
    ASSERT_EQ(sign(incircle(lattice.at(p[0][0], p[0][1]), lattice.at(p[1][0], p[1][1]), lattice.at(p[2][0], p[2][1]),
                            lattice.at(p[3][0], p[3][1]))),
              expected);
  }
}

// Rational arithmetic (GMP) on the doubles themselves: exact for any input, whatever the exponents.
int orient_rational(const Vec2& a, const Vec2& b, const Vec2& c) {
  const mpq_class acx = mpq_class(a[0]) - c[0], acy = mpq_class(a[1]) - c[1], bcx = mpq_class(b[0]) - c[0],
                  bcy = mpq_class(b[1]) - c[1];
  return sgn(mpq_class(acx * bcy - acy * bcx));
}

int incircle_rational(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const mpq_class adx = mpq_class(a[0]) - d[0], ady = mpq_class(a[1]) - d[1], bdx = mpq_class(b[0]) - d[0],
                  bdy = mpq_class(b[1]) - d[1], cdx = mpq_class(c[0]) - d[0], cdy = mpq_class(c[1]) - d[1];
  const mpq_class det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                        (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                        (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sgn(det);
}

TEST(ExactPredicates, AgreeWithRationalArithmeticWhenTheDifferencesThemselvesRound) {
  // Points near (1e6, 1e6) an ulp or two apart, against points near the origin a billion times
  // smaller: the coordinate differences are not doubles, so the exact stage works on two-term
  // differences. Near-degenerate by construction: a few values an ulp or so apart, and every third
  // time a fourth point within ulps of the first.
  std::mt19937_64 random(17);
  std::uniform_int_distribution<int> ulps(-3, 3), pick(0, 3);
  int degenerate = 0, checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double big = 1e6, tiny = 1e-3;
    const auto near = [&](double v, double scale) {
      double x = v;
      for (int k = ulps(random); k != 0; k += k > 0 ? -1 : 1)
        x = std::nextafter(x, k > 0 ? 2 * scale + 1 : -2 * scale - 1);
      return x;
    };
    Vec2 p[4];
    for (auto& q : p) {
      const double s = pick(random) < 2 ? big : tiny;
      q = {near(s, s), near(s * (pick(random) + 1) / 2, s)};
    }
    if (trial % 3 == 0) p[3] = {near(p[0][0], big), near(p[0][1], big)};  // a near-duplicate
    const int o = orient_rational(p[0], p[1], p[2]);
    EXPECT_EQ(sign(orient2d(p[0], p[1], p[2])), o) << trial;
    if (o == 0) continue;
    const int expected = incircle_rational(p[0], p[1], p[2], p[3]);
    ASSERT_EQ(sign(incircle(p[0], p[1], p[2], p[3])), expected) << trial;
    degenerate += expected == 0;
    ++checked;
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(degenerate, 0);
}

}  // namespace
}  // namespace basinmesh::delaunay
