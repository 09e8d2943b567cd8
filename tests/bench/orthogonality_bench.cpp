// The cost of one steepest-descent step of optimizers.orthogonality: the objective's value (each
// Armijo trial) and its gradient (closed form), every interior node of a
// jittered 1000 x 1000 horizon free (jitter 0.1: no quad folded, so the value runs to the end).
// Beside BM_Sweep/1000, one Gauss-Seidel sweep of the smoother on the same kind of grid; and
// BM_GridMeasures/1000, what the optimizer's guard pays per round: the grid measures of
// analyzers.quality and their summaries.
#include "jittered_grid.hpp"
#include "orthogonality_objective.hpp"

#include <benchmark/benchmark.h>
#include <basinmesh/data/grid_quality.hpp>
#include <basinmesh/data/quality_report.hpp>

#include <memory>

namespace basinmesh::optimization {
namespace {

struct Problem {
  GridStack grids;
  std::unique_ptr<OrthogonalityObjective> objective;
  std::vector<double> z;
};

Problem& problem(std::uint32_t n) {
  static Problem p;
  if (!p.objective) {
    p.grids = basinmesh::testing::jittered_grid(n, n, 0.1);  // 0.3 folds some quads
    const HorizonGrid& g = p.grids.horizons[0];
    std::vector<std::vector<std::uint8_t>> free(1, std::vector<std::uint8_t>(g.flags.size()));
    for (std::size_t v = 0; v < g.flags.size(); ++v)
      free[0][v] = !(g.flags[v] & (kBorder | kFaultPath | kCorner | kRigid));
    p.objective = std::make_unique<OrthogonalityObjective>(p.grids, free, ObjectiveWeights{});
    p.z = p.objective->variables();
  }
  return p;
}

void BM_OrthogonalityValue(benchmark::State& state) {
  Problem& p = problem(static_cast<std::uint32_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(p.objective->value(p.z));
  state.counters["free_nodes"] = static_cast<double>(p.objective->nodes().size());
}
BENCHMARK(BM_OrthogonalityValue)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_OrthogonalityGradient(benchmark::State& state) {
  Problem& p = problem(static_cast<std::uint32_t>(state.range(0)));
  std::vector<double> g;
  for (auto _ : state) benchmark::DoNotOptimize(p.objective->gradient(p.z, g));
  state.counters["free_nodes"] = static_cast<double>(p.objective->nodes().size());
}
BENCHMARK(BM_OrthogonalityGradient)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_GridMeasures(benchmark::State& state) {
  Problem& p = problem(static_cast<std::uint32_t>(state.range(0)));
  for (auto _ : state) {
    const GridQuality q = grid_quality(p.grids);
    benchmark::DoNotOptimize(QualityReport::summarize(q.orthogonality, 0, 1, 1).p5);
    benchmark::DoNotOptimize(QualityReport::summarize(q.column_tilt, 0, 90, 1).p95);
  }
}
BENCHMARK(BM_GridMeasures)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace basinmesh::optimization
