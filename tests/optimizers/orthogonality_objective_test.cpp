// The orthogonality objective of optimizers.orthogonality on a jittered grid of two horizons: its
// gradient is the derivative of its value (against forward-mode AD computed here from the
// definition, and against central differences), folds are refused, and a descent lowers it.
#include "orthogonality_objective.hpp"
#include "jittered_grid.hpp"

#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/optim/dual.hpp>
#include <basinmesh/optim/steepest_descent.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace basinmesh::optimization {
namespace {

// Two horizons 40 m apart, the lower one jittered with another seed: tilted columns, bent quads.
GridStack two_horizons(std::uint32_t n) {
  GridStack grids = testing::jittered_grid(n, n, 0.25);
  GridStack lower = testing::jittered_grid(n, n, 0.25, true, 11);
  for (auto& p : lower.horizons[0].xyz) p[2] -= 40;
  grids.horizons.push_back(lower.horizons[0]);
  return grids;
}

std::vector<std::vector<std::uint8_t>> interior(const GridStack& grids) {
  std::vector<std::vector<std::uint8_t>> free;
  for (const auto& g : grids.horizons) {
    free.emplace_back(g.flags.size());
    for (std::size_t v = 0; v < g.flags.size(); ++v)
      free.back()[v] = !(g.flags[v] & (kBorder | kFaultPath | kCorner | kRigid));
  }
  return free;
}

// The corner part of J and its gradient by forward-mode AD, straight from the definition: the
// sum over every quad corner of cos^2 of its angle, heights frozen (slopes 0).
double corners_by_ad(const GridStack& grids, const OrthogonalityObjective& objective, const std::vector<double>& z,
                     std::vector<double>& gradient) {
  using D = optim::Dual<2>;
  std::vector<std::vector<std::int64_t>> var(grids.horizons.size(),
                                             std::vector<std::int64_t>(grids.nodes_per_horizon(), -1));
  for (std::size_t k = 0; k < objective.nodes().size(); ++k)
    var[objective.nodes()[k].horizon][objective.nodes()[k].node] = static_cast<std::int64_t>(k);
  gradient.assign(z.size(), 0.0);
  double sum = 0;
  for (std::size_t h = 0; h < grids.horizons.size(); ++h)
    for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
        const std::array<std::size_t, 4> q{grids.node(i, j), grids.node(i + 1, j), grids.node(i + 1, j + 1),
                                           grids.node(i, j + 1)};
        bool touched = false;
        for (const auto v : q) touched = touched || var[h][v] >= 0;
        if (!touched) continue;
        for (int c = 0; c < 4; ++c)
          for (int seeded = 0; seeded < 4; ++seeded) {  // one AD pass per point of the quad
            const std::int64_t k = var[h][q[seeded]];
            if (k < 0 && seeded > 0) continue;
            auto point = [&](int m, int d) -> D {
              const std::int64_t kk = var[h][q[m]];
              const double x = kk >= 0 && d < 2 ? z[2 * kk + d] : grids.horizons[h].xyz[q[m]][d];
              return m == seeded && k >= 0 && d < 2 ? D::variable(x, d) : D(x);
            };
            const int a = (c + 1) % 4, b = (c + 3) % 4;
            std::array<D, 3> u{}, w{};
            for (int d = 0; d < 3; ++d) {
              u[d] = point(a, d) - point(c, d);
              w[d] = point(b, d) - point(c, d);
            }
            const D s = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
            const D term =
                s * s / ((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
            if (seeded == 0) sum += term.v;
            if (k >= 0) {
              gradient[2 * static_cast<std::size_t>(k)] += term.d[0];
              gradient[2 * static_cast<std::size_t>(k) + 1] += term.d[1];
            }
          }
      }
  return sum;
}

TEST(OrthogonalityObjective, GradientIsForwardModeADOfTheDefinition) {
  const GridStack grids = two_horizons(12);
  const OrthogonalityObjective objective(grids, interior(grids), {1, 0, 0, 0, 1});  // corners only
  const std::vector<double> z = objective.variables();
  std::vector<double> g, ad;
  const double value = objective.gradient(z, g);
  const double by_ad = corners_by_ad(grids, objective, z, ad);
  EXPECT_NEAR(value, by_ad, 1e-12 * by_ad);
  ASSERT_EQ(g.size(), ad.size());
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(g[k], ad[k], 1e-12 + 1e-9 * std::abs(ad[k])) << k;
}

class EveryTerm : public ::testing::TestWithParam<ObjectiveWeights> {};

TEST_P(EveryTerm, GradientMatchesCentralDifferences) {
  const GridStack grids = two_horizons(10);
  OrthogonalityObjective objective(grids, interior(grids), GetParam());
  for (std::size_t k = 0; k < objective.nodes().size(); ++k)  // heights following a tilted plane
    objective.linearise(k, grids.horizons[objective.nodes()[k].horizon].xyz[objective.nodes()[k].node], {0.1, -0.2});
  const std::vector<double> z = objective.variables();
  std::vector<double> g;
  objective.gradient(z, g);
  for (std::size_t k = 0; k < z.size(); k += 7) {
    std::vector<double> plus = z, minus = z;
    const double e = 1e-5;
    plus[k] += e;
    minus[k] -= e;
    const double fd = (objective.value(plus) - objective.value(minus)) / (2 * e);
    EXPECT_NEAR(g[k], fd, 1e-7 + 1e-5 * std::abs(fd)) << k;
  }
}
INSTANTIATE_TEST_SUITE_P(OrthogonalityObjective, EveryTerm,
                         ::testing::Values(ObjectiveWeights{1.5, 0, 2.0, 0.1, 2},     // the worst corners weigh more
                                           ObjectiveWeights{0.5, 0.02, 1.0, 0.0, 1},  // a smoothed |cos|
                                           ObjectiveWeights{0.5, 1e-3, 2.0, 1e-3, 1, 0.05},          // the defaults
                                           ObjectiveWeights{0.5, 1e-3, 2.0, 1e-3, 2, 0.05, true}));  // per quad

TEST(OrthogonalityObjective, FoldedQuadsAreInadmissible) {
  const GridStack grids = two_horizons(8);
  const OrthogonalityObjective objective(grids, interior(grids), {});
  std::vector<double> z = objective.variables();
  EXPECT_TRUE(std::isfinite(objective.value(z)));
  z[0] += 25;  // node (1,1) moved 2.5 cells east, past its neighbour
  EXPECT_EQ(objective.value(z), std::numeric_limits<double>::infinity());
}

TEST(OrthogonalityObjective, QuantileBoundsRefuseAStepPastThemAndHoldWhatItMoves) {
  // Floors at the 5th percentile and ceilings at the 95th, as the guard sets them: the start is
  // admissible, a step that bends a quad above the floor below it, or tilts a column under the
  // ceiling past it, is not; hold() zeroes the gradient of that element's free nodes only.
  const GridStack grids = two_horizons(8);
  ObjectiveWeights w;
  w.orthogonality_floor = 0.5;  // below every quad of the jittered grid
  w.tilt_ceiling = 89;          // above every column
  const OrthogonalityObjective objective(grids, interior(grids), w);
  std::vector<double> z = objective.variables();
  ASSERT_TRUE(std::isfinite(objective.value(z)));
  std::vector<double> g(z.size(), 1.0);
  EXPECT_EQ(objective.hold(z, g), 0u);
  // The bounds just past node (1,1)'s four quads and its column edge on the top horizon.
  double worst = 1;
  for (std::uint32_t j = 0; j < 2; ++j)
    for (std::uint32_t i = 0; i < 2; ++i)
      worst = std::min(worst, quad_orthogonality(quad_corners(grids, grids.horizons[0], i, j)));
  const Vec3 &top = grids.horizons[0].xyz[grids.node(1, 1)], &bottom = grids.horizons[1].xyz[grids.node(1, 1)];
  const double tilt =
      std::atan2(std::hypot(top[0] - bottom[0], top[1] - bottom[1]), top[2] - bottom[2]) * 180 / std::numbers::pi;
  w.orthogonality_floor = worst - 1e-9;
  w.tilt_ceiling = tilt + 1e-9;
  const OrthogonalityObjective bounded(grids, interior(grids), w);
  ASSERT_EQ(objective.nodes()[0].node, grids.node(1, 1));
  EXPECT_TRUE(std::isfinite(bounded.value(z)));
  z[0] += 3;  // node (1,1) of the top horizon 0.3 cells east: a quad around it bends, its column tilts
  z[1] += 3;
  EXPECT_EQ(bounded.value(z), std::numeric_limits<double>::infinity());
  EXPECT_GT(bounded.hold(z, g), 0u);
  EXPECT_EQ(g[0], 0);
  EXPECT_EQ(g[1], 0);
  EXPECT_EQ(g.back(), 1.0);  // a node of the lower horizon's far corner: not held
}

TEST(OrthogonalityObjective, DescentStraightensCornersAndColumnsAndIsThreadIndependent) {
  const GridStack grids = two_horizons(30);
  std::vector<double> result[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const OrthogonalityObjective objective(grids, interior(grids), {1, 0, 1, 1e-3, threads});
    std::vector<double> z = objective.variables();
    const auto before = objective.terms(z);
    optim::DescentSettings s;
    s.max_iterations = 200;
    const auto r = optim::steepest_descent(objective, z, objective.step_scale(), s);
    const auto after = objective.terms(z);
    EXPECT_LT(after.corners, 0.5 * before.corners);
    EXPECT_LT(after.columns, 0.5 * before.columns);
    EXPECT_LT(r.final, r.initial);
    result[threads - 1] = z;
  }
  EXPECT_EQ(result[0], result[1]);
}

}  // namespace
}  // namespace basinmesh::optimization
