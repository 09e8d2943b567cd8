// The optimisation SDK (Pironneau; docs/REFERENCES.md): forward-mode automatic differentiation and steepest descent
// with the Armijo rule, against closed forms.
#include <basinmesh/optim/dual.hpp>
#include <basinmesh/optim/refined_descent.hpp>
#include <basinmesh/optim/steepest_descent.hpp>

// GCC 12's -Wuse-after-free fires in Eigen's aligned_free once AutoDiffScalar is inlined here: a false
// positive in a system header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuse-after-free"
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#pragma GCC diagnostic pop

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace basinmesh::optim {
namespace {

using D2 = Dual<2>;

TEST(Dual, DerivativesOfEveryOperatorMatchTheirClosedForms) {
  const double x0 = 1.7, y0 = -0.6;
  const D2 x = D2::variable(x0, 0), y = D2::variable(y0, 1);
  // f = (x y + 3) / (x - y) + sqrt(x^2 + y^2) - 2 x + pow(x, 2.5)
  const D2 f = (x * y + 3.0) / (x - y) + sqrt(x * x + y * y) - 2.0 * x + pow(x, 2.5);
  const double r = std::hypot(x0, y0), q = x0 - y0, p = x0 * y0 + 3;
  EXPECT_DOUBLE_EQ(f.v, p / q + r - 2 * x0 + std::pow(x0, 2.5));
  EXPECT_NEAR(f.d[0], (y0 * q - p) / (q * q) + x0 / r - 2 + 2.5 * std::pow(x0, 1.5), 1e-13);
  EXPECT_NEAR(f.d[1], (x0 * q + p) / (q * q) + y0 / r, 1e-13);
}

TEST(Dual, ConstantsCarryNoDerivativeAndSqrtOfZeroIsFinite) {
  const D2 c(4.0);
  EXPECT_EQ(c.d[0], 0);
  const D2 z = sqrt(D2::variable(0.0, 1));
  EXPECT_EQ(z.v, 0);
  EXPECT_EQ(z.d[1], 0);
  EXPECT_TRUE(D2(1.0) < D2(2.0));
}

// Every operator and function at once, for any scalar T with the usual overloads.
template <class T>
T every_function(const T& x, const T& y, const T& z) {
  using std::abs, std::acos, std::asin, std::atan, std::atan2, std::cbrt, std::cos, std::cosh, std::exp, std::hypot,
      std::log, std::log10, std::pow, std::sin, std::sinh, std::sqrt, std::tan, std::tanh;
  T f = (x * y + 3.0) / (x - z) + sqrt(x * x + y * y) - 2.0 * x + pow(x, 2.5) + exp(y / 3.0) * log(x + 4.0);
  f += sin(x * z) * cos(y) + tan(0.3 * z) + atan(x - y) + atan2(y, x) + atan2(z, 2.0 * x + 1.0);
  f += asin(0.2 * y) + acos(0.1 * x) + sinh(0.5 * z) + cosh(0.2 * y) + tanh(x * y) + abs(y - 1.0);
  f -= 1.0 / (1.0 + x * x) + cbrt(x + 2.0) + log10(z * z + 1.0) + hypot(x, z);
  f *= 0.5;
  f /= 1.5 - 0.1 * z;
  return f;
}

// A function with only the operations Eigen's AutoDiffScalar has (no atan, cbrt, log10, hypot, ...).
template <class T>
T eigen_subset(const T& x, const T& y, const T& z) {
  using std::atan2, std::cos, std::cosh, std::exp, std::log, std::pow, std::sin, std::sinh, std::sqrt, std::tan,
      std::abs, std::asin, std::acos, std::tanh;
  T f = (x * y + 3.0) / (x - z) + sqrt(x * x + y * y) - 2.0 * x + pow(x, 2.5) + exp(y / 3.0) * log(x + 4.0);
  f += sin(x * z) * cos(y) + tan(0.3 * z) + atan2(y, x) + asin(0.2 * y) + acos(0.1 * x);
  f += tanh(x * y) + sinh(0.5 * z) + cosh(0.2 * y) + abs(y - 1.0) - 1.0 / (1.0 + x * x);
  return f;
}

TEST(Dual, AgreesWithEigensAutoDiffScalarTo1e12) {
  using E = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  const double x0 = 0.7, y0 = -0.4, z0 = 1.3;
  const E ex(x0, 3, 0), ey(y0, 3, 1), ez(z0, 3, 2);
  const E e = eigen_subset(ex, ey, ez);
  using D3 = Dual<3>;
  const D3 d = eigen_subset(D3::variable(x0, 0), D3::variable(y0, 1), D3::variable(z0, 2));
  EXPECT_NEAR(d.v, e.value(), 1e-12 * std::abs(e.value()));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d.d[k], e.derivatives()[k], 1e-12 * std::abs(e.derivatives()[k])) << k;
}

TEST(Dual, AgreesWithCentralDifferencesOnEveryFunction) {
  const std::array<double, 3> p{0.7, -0.4, 1.3};
  using D3 = Dual<3>;
  const D3 d = every_function(D3::variable(p[0], 0), D3::variable(p[1], 1), D3::variable(p[2], 2));
  EXPECT_DOUBLE_EQ(d.v, every_function(p[0], p[1], p[2]));
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-5;
    auto at = [&](double step) {
      auto q = p;
      q[static_cast<std::size_t>(k)] += step;
      return every_function(q[0], q[1], q[2]);
    };
    // Richardson's fourth-order difference: error O(h^4) ~ 1e-20, rounding ~ 1e-11.
    const double fd = (8 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12 * h);
    EXPECT_NEAR(d.d[k], fd, 1e-9 * std::max(1.0, std::abs(fd))) << k;
  }
}

TEST(Dual, TheRunTimeSizeGivesTheFixedSizesBitsAndMixesWithConstants) {
  using D3 = Dual<3>;
  using DX = Dual<kDynamic, 8>;
  // Read at run time: the compiler may fold one of the two at compile time, with its own correctly rounded
  // sin and exp, a bit off the library's.
  volatile double at[3] = {0.7, -0.4, 1.3};
  const D3 fixed = every_function(D3::variable(at[0], 0), D3::variable(at[1], 1), D3::variable(at[2], 2));
  const DX run = every_function(DX::variable(at[0], 0, 3), DX::variable(at[1], 1, 3), DX::variable(at[2], 2, 3));
  EXPECT_EQ(run.size(), 3);
  EXPECT_EQ(run.v, fixed.v);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(run.d[k], fixed.d[k]) << k;
  for (int k = 3; k < 8; ++k) EXPECT_EQ(run.d[k], 0.0) << k;
  const DX c(2.0);  // a constant: no variables
  EXPECT_EQ(c.size(), 0);
  const DX mixed = c * DX::variable(5.0, 1, 2) + c;
  EXPECT_EQ(mixed.size(), 2);
  EXPECT_EQ(mixed.v, 12.0);
  EXPECT_EQ(mixed.d[0], 0.0);
  EXPECT_EQ(mixed.d[1], 2.0);
  static_assert(sizeof(DX) <= sizeof(double) * 10 + 8, "inline, nothing on the heap");
}

TEST(Dual, ComparisonsTakeValuesAndEitherSideMayBeADouble) {
  const D2 a = D2::variable(1.0, 0), b = D2::variable(2.0, 1);
  EXPECT_TRUE(a < b && b > a && a <= 1.0 && 2.0 >= b && a == 1.0 && a != b && 0.5 < a);
  EXPECT_EQ(max(a, b).d[1], 1.0);
  EXPECT_EQ(min(a, b).d[0], 1.0);
}

// J(z) = sum_k c_k (z_k - k)^2, minimum at z_k = k; not admissible where z_0 > 0.5.
struct Quadratic {
  std::vector<double> c{1, 10, 100};
  int gradients = 0;
  double value(const std::vector<double>& z) const {
    if (z[0] > 0.5) return std::numeric_limits<double>::infinity();
    double j = 0;
    for (std::size_t k = 0; k < z.size(); ++k)
      j += c[k] * (z[k] - static_cast<double>(k)) * (z[k] - static_cast<double>(k));
    return j;
  }
  double gradient(const std::vector<double>& z, std::vector<double>& g) {
    ++gradients;
    for (std::size_t k = 0; k < z.size(); ++k) g[k] = 2 * c[k] * (z[k] - static_cast<double>(k));
    return value(z);
  }
};

TEST(SteepestDescent, ReachesTheMinimumOfAnIllConditionedQuadratic) {
  Quadratic q;
  std::vector<double> z{-3, 5, -2};
  DescentSettings s;
  s.max_iterations = 5000;
  s.relative_decrease = 0;
  const DescentResult r = steepest_descent(q, z, 1.0, s);
  EXPECT_NEAR(z[0], 0, 1e-6);
  EXPECT_NEAR(z[1], 1, 1e-6);
  EXPECT_NEAR(z[2], 2, 1e-6);
  EXPECT_LT(r.final, 1e-10);
  EXPECT_GT(r.halvings, 0);  // a first step of 1 overshoots on c = 100
  EXPECT_EQ(r.initial, q.value({-3, 5, -2}));
}

TEST(SteepestDescent, NeverLeavesTheAdmissibleSetAndEveryStepLowersTheObjective) {
  struct Recorder : Quadratic {
    std::vector<double> values;
    double gradient(const std::vector<double>& z, std::vector<double>& g) {
      values.push_back(Quadratic::gradient(z, g));
      return values.back();
    }
  };
  Recorder q;
  q.c = {1, 1, 1};
  std::vector<double> z{0.4, 0, 0};  // the minimum z_0 = 0 is inside; a long step towards 1 and 2 is not
  const DescentResult r = steepest_descent(q, z, 10.0);
  EXPECT_LE(z[0], 0.5);
  for (std::size_t k = 1; k < q.values.size(); ++k) EXPECT_LT(q.values[k], q.values[k - 1]);
  EXPECT_LT(r.final, r.initial);
  EXPECT_GT(r.iterations, 0);
}

TEST(SteepestDescent, AnInadmissibleStartIsLeftAlone) {
  Quadratic q;
  std::vector<double> z{1, 0, 0};
  const DescentResult r = steepest_descent(q, z, 1.0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(z[0], 1);
}

TEST(SteepestDescent, HoldsAnElementAtItsBoundAndMovesTheRest) {
  // (z_k - k)^2 + 3 (z_0 - 1)^2 with z_0 <= 0.5 and z_0 starting at its bound: its own minimum
  // (0.75) lies past the bound, so every step along the whole gradient is refused and the plain
  // descent stops at once; the active-set one holds z_0 and moves z_1 and z_2 to their minimum.
  struct Bounded : Quadratic {
    double value(const std::vector<double>& z) const {
      return z[0] > 0.5 ? std::numeric_limits<double>::infinity() : Quadratic::value(z) + 3 * (z[0] - 1) * (z[0] - 1);
    }
    double gradient(const std::vector<double>& z, std::vector<double>& g) {
      Quadratic::gradient(z, g);
      g[0] += 6 * (z[0] - 1);
      return value(z);
    }
  };
  struct Holding : Bounded {
    std::size_t hold(const std::vector<double>& z, std::vector<double>& g) const {
      if (!(z[0] > 0.5) || g[0] == 0) return 0;
      g[0] = 0;
      return 1;
    }
  };
  Bounded plain;
  plain.c = {1, 1, 1};
  std::vector<double> z{0.5, 0, 0};
  EXPECT_EQ(steepest_descent(plain, z, 0.25).iterations, 0);
  Holding holding;
  holding.c = {1, 1, 1};
  DescentSettings s;
  s.relative_decrease = 0;
  const DescentResult r = steepest_descent(holding, z, 0.25, s);
  EXPECT_GT(r.holds, 0);
  EXPECT_EQ(z[0], 0.5);
  EXPECT_NEAR(z[1], 1, 1e-6);
  EXPECT_NEAR(z[2], 2, 1e-6);
}

}  // namespace
}  // namespace basinmesh::optim

namespace basinmesh::optim {
namespace {

// Algorithm 1's test problem: z on the nodes x_i = i h of [0, 1], J_h(z) = h sum (z_i - u_i)^2 +
// mu h sum ((z_{i+1} - z_i) / h)^2 with u = sin(pi x) + x; its condition number grows as 1/h^2, so a
// descent on the fine grid alone crawls. The gradient is exact up to 2^-n h cos(3 i + 1) (a solver
// stopped early); J is +infinity where a node reaches `ceiling`.
struct Smoothing {
  double h = 0.125, mu = 0.01, ceiling = 1e9;
  int start_accuracy = 20;
  long work = 0;  // nodes touched by gradients: the cost a real solver would pay
  [[nodiscard]] double u(std::size_t i) const {
    const double x = static_cast<double>(i) * h;
    return std::sin(std::numbers::pi * x) + x;
  }
  double value(const std::vector<double>& z) const {
    double j = 0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      if (z[i] >= ceiling) return std::numeric_limits<double>::infinity();
      j += h * (z[i] - u(i)) * (z[i] - u(i));
      if (i + 1 < z.size()) j += mu * (z[i + 1] - z[i]) * (z[i + 1] - z[i]) / h;
    }
    return j;
  }
  double gradient(const std::vector<double>& z, int n, std::vector<double>& w) {
    work += static_cast<long>(z.size());
    w.assign(z.size(), 0);
    for (std::size_t i = 0; i < z.size(); ++i) {
      w[i] += 2 * h * (z[i] - u(i)) + std::ldexp(h, -n) * std::cos(3.0 * static_cast<double>(i) + 1);
      if (i + 1 < z.size()) {
        const double d = 2 * mu * (z[i + 1] - z[i]) / h;
        w[i] -= d;
        w[i + 1] += d;
      }
    }
    return value(z);
  }
  void refine(std::vector<double>& z) {
    std::vector<double> fine;
    for (std::size_t i = 0; i + 1 < z.size(); ++i) {
      fine.push_back(z[i]);
      fine.push_back(0.5 * (z[i] + z[i + 1]));
    }
    fine.push_back(z.back());
    z.swap(fine);
    h /= 2;
  }
  int accuracy(double) const { return start_accuracy; }
};

TEST(RefinedDescent, ReachesTheFineGridsMinimumForHalfTheWorkOfTheFineGridAlone) {
  RefinedDescentSettings s;
  s.h = 0.125;
  s.h_min = 1.0 / 128;
  s.epsilon = 1e-3;
  s.max_steps = 200000;
  Smoothing refined;
  std::vector<double> z(9, 0.0);
  const RefinedDescentResult r = refined_descent(refined, z, s);
  ASSERT_EQ(r.levels.size(), 5u);  // h = 1/8, 1/16, 1/32, 1/64, 1/128
  EXPECT_EQ(z.size(), 129u);
  for (const auto& level : r.levels) EXPECT_TRUE(level.converged) << level.h;
  Smoothing fixed;
  fixed.h = 1.0 / 128;
  s.h = s.h_min;
  std::vector<double> zf(129, 0.0);
  const RefinedDescentResult f = refined_descent(fixed, zf, s);
  ASSERT_TRUE(f.levels.back().converged);
  EXPECT_LE(r.levels.back().value, f.levels.back().value + 1e-6);
  EXPECT_LE(2 * refined.work, fixed.work) << refined.work << " against " << fixed.work;
}

TEST(RefinedDescent, RaisesTheGradientsAccuracyWhenNoStepDescendsAndStillConverges) {
  RefinedDescentSettings s;
  s.h = s.h_min = 1.0 / 16;
  s.epsilon = 0.05;
  s.k = 2;
  s.max_steps = 100000;
  Smoothing p;
  p.h = s.h;
  p.start_accuracy = 0;  // an error as large as the gradient itself near the minimum
  std::vector<double> z(17, 0.0);
  const RefinedDescentResult r = refined_descent(p, z, s);
  ASSERT_EQ(r.levels.size(), 1u);
  EXPECT_GT(r.levels[0].raises, 0);
  EXPECT_EQ(r.levels[0].accuracy, 2 * r.levels[0].raises);
  EXPECT_TRUE(r.levels[0].converged) << r.levels[0].steps << " steps, " << r.levels[0].raises << " raises, |w| "
                                     << r.levels[0].gradient << ", N " << r.levels[0].accuracy;
}

TEST(RefinedDescent, NeverAcceptsAnInadmissibleTrial) {
  RefinedDescentSettings s;
  s.h = 0.125;
  s.h_min = 1.0 / 32;
  s.epsilon = 1e-3;
  s.rho = 100;  // the first trials overshoot far into the inadmissible set
  Smoothing p;
  p.ceiling = 1.2;  // u reaches 1.7: the minimum lies past the ceiling
  std::vector<double> z(9, 0.0);
  const RefinedDescentResult r = refined_descent(p, z, s);
  for (const auto& level : r.levels) EXPECT_TRUE(std::isfinite(level.value));
  EXPECT_LT(*std::max_element(z.begin(), z.end()), 1.2);
  EXPECT_GT(r.levels.front().steps, 0);
}

}  // namespace
}  // namespace basinmesh::optim
