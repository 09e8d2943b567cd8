// smoothers.laplacian's structured multigrid solver against the sparse direct solution of the
// same system: cotangent, uniform and mean-value weights, interior fixed nodes, odd and even
// non-square grids, a bounded number of iterations, and the same bytes run twice.
#include "horizon_system.hpp"
#include "jittered_grid.hpp"
#include "stencil_matrix.hpp"
#include "structured_multigrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace basinmesh::smoothing {
namespace {

struct Solved {
  GridField x;
  SmoothReport report;
};

Solved solve(const HorizonSystem& system, Solver solver, Weights weights) {
  SmoothSettings settings;
  settings.solver = solver;
  settings.weights = weights;
  Solved s;
  s.x = solve_system(system, settings, s.report);
  return s;
}

// The largest difference from the direct solution, relative to the grid's extent.
double difference(const GridStack& grids, const GridField& a, const GridField& b) {
  double d = 0;
  for (std::size_t v = 0; v < a.size(); ++v)
    for (int c = 0; c < 2; ++c) d = std::max(d, std::abs(a[v][c] - b[v][c]));
  return d / (10.0 * std::max(grids.ni, grids.nj));
}

void expect_agreement(std::uint32_t ni, std::uint32_t nj, Weights weights, bool fault_paths, int max_iterations) {
  const GridStack grids = testing::jittered_grid(ni, nj, 0.3, fault_paths);
  SmoothSettings settings;
  settings.weights = weights;
  const HorizonSystem system = horizon_system(grids, grids.horizons[0], settings);
  ASSERT_GT(system.unknowns, 0U);
  const Solved direct = solve(system, Solver::direct, weights);
  const Solved mg = solve(system, Solver::multigrid, weights);
  SCOPED_TRACE(std::to_string(ni) + "x" + std::to_string(nj));
  EXPECT_LE(mg.report.residual, 1e-8);
  EXPECT_LE(mg.report.iterations, static_cast<std::size_t>(max_iterations));
  EXPECT_GE(mg.report.iterations, 1U);
  EXPECT_LT(difference(grids, mg.x, direct.x), 1e-6);
  // Fixed nodes are where they were.
  std::size_t moved = 0;
  for (std::size_t v = 0; v < system.stencil.size(); ++v)
    moved += !system.stencil.free[v] && mg.x[v] != system.start[v];
  EXPECT_EQ(moved, 0U);
}

TEST(Multigrid, AgreesWithCholmodOnCotangentWeightsWithInteriorFixedNodes) {
  expect_agreement(65, 65, Weights::cotangent, true, 30);
  expect_agreement(128, 96, Weights::cotangent, true, 30);
}

TEST(Multigrid, AgreesOnUniformWeights) { expect_agreement(65, 65, Weights::uniform, true, 30); }

TEST(Multigrid, AgreesOnNonSquareGridsOfOddAndEvenSizes) {
  expect_agreement(37, 53, Weights::cotangent, true, 30);
  expect_agreement(40, 27, Weights::cotangent, false, 30);
  expect_agreement(36, 4, Weights::uniform, false, 30);
}

TEST(Multigrid, AgreesWithLuOnNonSymmetricMeanValueWeights) { expect_agreement(37, 53, Weights::mean_value, true, 30); }

TEST(Multigrid, UnclampedCotangentWeights) {
  const GridStack grids = testing::jittered_grid(45, 45, 0.3, true);
  SmoothSettings settings;
  settings.clamp_negative = false;
  const HorizonSystem system = horizon_system(grids, grids.horizons[0], settings);
  EXPECT_GT(system.negative_weights, 0U);
  const Solved direct = solve(system, Solver::eigen_ldlt, Weights::cotangent);
  const Solved mg = solve(system, Solver::multigrid, Weights::cotangent);
  EXPECT_LE(mg.report.iterations, 30U);
  EXPECT_LT(difference(grids, mg.x, direct.x), 1e-6);
}

// Fixed nodes scattered at random, a third of them: coarse grids meet isolated free nodes and
// coarse nodes no free node sees.
TEST(Multigrid, ScatteredFixedNodes) {
  GridStencil a(41, 33);
  GridField b = a.field(), x = a.field();
  for (std::uint32_t j = 0; j < a.nj; ++j)
    for (std::uint32_t i = 0; i < a.ni; ++i) a.free[a.at(i, j)] = testing::jitter_of(1000 + a.at(i, j)) > -0.33;
  for (std::uint32_t j = 0; j < a.nj; ++j)
    for (std::uint32_t i = 0; i < a.ni; ++i) {
      const std::size_t v = a.at(i, j);
      if (!a.free[v]) continue;
      a.a[v][0] = 0;
      for (int d = 0; d < 8; ++d) {
        const double w = 1.0 + 0.5 * testing::jitter_of(7 * v + static_cast<std::size_t>(d));
        a.a[v][0] += w;  // every neighbour counts, fixed or outside: the row stays dominant
        if (a.free[v + static_cast<std::size_t>(a.offset(d))]) a.a[v][1 + d] = -w;
      }
      b[v] = {testing::jitter_of(3 * v), testing::jitter_of(3 * v + 1)};
    }
  MultigridSettings s;
  s.symmetric = false;  // the random weights are not symmetric
  const MultigridResult r = solve_multigrid(a, b, x, s);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 30U);
  GridField check = a.field();
  const Pair rr = residual(a, b, x, check), bb = squared_norms(a, b);
  for (int c = 0; c < 2; ++c) EXPECT_LE(std::sqrt(rr[c] / bb[c]), 1e-8);
}

// The direct solve that backs up the multigrid (stencil_matrix.hpp): the same solution on a symmetric system
// with interior fixed nodes, fixed nodes left as they were, and a refusal of a matrix it cannot factorise.
TEST(StencilMatrix, LdltAgreesWithTheMultigrid) {
  const GridStack grids = testing::jittered_grid(45, 38, 0.3, true);
  SmoothSettings settings;
  settings.weights = Weights::uniform;
  const HorizonSystem system = horizon_system(grids, grids.horizons[0], settings);
  const StencilMatrix m = stencil_matrix(system.stencil);
  EXPECT_EQ(m.node.size(), system.unknowns);
  ASSERT_TRUE(system.symmetric);
  EXPECT_EQ((m.a - Eigen::SparseMatrix<double>(m.a.transpose())).norm(), 0.0);
  GridField direct = system.start, mg = system.start;
  ASSERT_TRUE(solve_ldlt(system.stencil, system.rhs, direct));
  ASSERT_TRUE(solve_multigrid(system.stencil, system.rhs, mg, {1e-12}).converged);
  EXPECT_LT(difference(grids, direct, mg), 1e-9);
  std::size_t moved = 0;
  for (std::size_t v = 0; v < system.stencil.size(); ++v)
    moved += !system.stencil.free[v] && direct[v] != system.start[v];
  EXPECT_EQ(moved, 0U);
  GridStencil zero = system.stencil;  // a free row with no coefficient: singular
  zero.a[m.node.front()] = {};
  GridField x = system.start;
  EXPECT_FALSE(solve_ldlt(zero, system.rhs, x));
}

TEST(Multigrid, SameBytesRunTwice) {
  const GridStack grids = testing::jittered_grid(70, 61);
  const HorizonSystem system = horizon_system(grids, grids.horizons[0], SmoothSettings{});
  const Solved first = solve(system, Solver::multigrid, Weights::cotangent);
  const Solved second = solve(system, Solver::multigrid, Weights::cotangent);
  ASSERT_EQ(first.x.size(), second.x.size());
  EXPECT_EQ(std::memcmp(first.x.data(), second.x.data(), first.x.size() * sizeof(Pair)), 0);
  EXPECT_EQ(first.report.iterations, second.report.iterations);
}

TEST(Multigrid, StartAtTheSolutionTakesNoIteration) {
  const GridStack grids = testing::jittered_grid(33, 33);
  HorizonSystem system = horizon_system(grids, grids.horizons[0], SmoothSettings{});
  system.start = solve(system, Solver::direct, Weights::cotangent).x;
  const Solved mg = solve(system, Solver::multigrid, Weights::cotangent);
  EXPECT_EQ(mg.report.iterations, 0U);
}

TEST(Multigrid, SameBytesOnReusedPages) {
  // A solve on pages a previous solve freed (LargeBlockReuse, as the stage runs horizon after
  // horizon) gives the bytes of a solve on fresh pages. A grid this thin coarsens to a level
  // with every node fixed (that crashed the coarsest solve once).
  const GridStack grids = testing::jittered_grid(1100, 4);  // fields of 8.8 MB: large blocks
  const HorizonSystem system = horizon_system(grids, grids.horizons[0], SmoothSettings{});
  const Solved fresh = solve(system, Solver::multigrid, Weights::cotangent);
  EXPECT_EQ(fresh.report.fallbacks, 0U);
  EXPECT_LE(fresh.report.residual, 1e-8);
  const LargeBlockReuse reuse;
  solve(system, Solver::multigrid, Weights::cotangent);
  const Solved reused = solve(system, Solver::multigrid, Weights::cotangent);
  ASSERT_EQ(fresh.x.size(), reused.x.size());
  EXPECT_EQ(std::memcmp(fresh.x.data(), reused.x.data(), fresh.x.size() * sizeof(Pair)), 0);
}

TEST(LargeBlockReuse, KeepsFreedBlocksOnlyWhileAlive) {
  constexpr std::size_t kBytes = std::size_t{9} << 20U;
  void* kept = nullptr;
  {
    const LargeBlockReuse reuse;
    kept = allocate_large(kBytes);
    free_large(kept, kBytes);
    void* again = allocate_large(kBytes);
    EXPECT_EQ(again, kept);  // the same block handed out again
    void* other = allocate_large(2 * kBytes);
    EXPECT_NE(other, kept);  // another size gets its own
    free_large(other, 2 * kBytes);
    free_large(again, kBytes);
  }
  // Without a reuse scope every block goes back (valgrind and the sanitizers see no leak).
  void* p = allocate_large(kBytes);
  free_large(p, kBytes);
}

}  // namespace
}  // namespace basinmesh::smoothing
