// Harmonic smoothing of one horizon to a relative residual of 1e-8: the 9-point system of a
// jittered 1000 x 1000 grid (border and two fault-like polylines fixed, weights computed by the
// smoother's own horizon_system), solved for x and y by each solver. BM_Sweep is one
// Gauss-Seidel sweep of that stencil (the unit of the paper's method), BM_OpenMeshJacobi one
// iteration of OpenMesh's Jacobi Laplace smoother on the same grid triangulated, and
// BM_GaussSeidelToTolerance counts the sweeps the paper's method needs (too many to run at 1000:
// measured at smaller sizes, they grow ~N^2). The systems are built once, outside the timing.
#include "horizon_system.hpp"
#include "jittered_grid.hpp"
#include "structured_multigrid.hpp"

#include <benchmark/benchmark.h>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>

#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <string>

namespace basinmesh::smoothing {
namespace {

struct Problem {
  GridStack grids;
  HorizonSystem system;
};

const Problem& problem(std::uint32_t n, Weights weights) {
  static std::map<std::pair<std::uint32_t, Weights>, std::unique_ptr<Problem>> cache;
  auto& p = cache[{n, weights}];
  if (!p) {
    p = std::make_unique<Problem>();
    p->grids = testing::jittered_grid(n, n);
    SmoothSettings settings;
    settings.weights = weights;
    p->system = horizon_system(p->grids, p->grids.horizons[0], settings);
  }
  return *p;
}

double seconds_per_sweep(const HorizonSystem& s) {
  GridField x = s.start;
  const auto start = std::chrono::steady_clock::now();
  constexpr int kSweeps = 5;
  for (int k = 0; k < kSweeps; ++k) gauss_seidel_sweep(s.stencil, s.rhs, x);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kSweeps;
}

void smooth(benchmark::State& state, Weights weights, Solver solver, std::uint32_t n) {
  const HorizonSystem& system = problem(n, weights).system;
  SmoothSettings settings;
  settings.weights = weights;
  settings.solver = solver;
  SmoothReport report;
  double elapsed = 0;
  // Timed as the stage runs every horizon after a thread's first, whose pages are taken again
  // (LargeBlockReuse); the first solve, on fresh pages, is counted apart.
  const LargeBlockReuse reuse;
  {
    const auto start = std::chrono::steady_clock::now();
    GridField x = solve_system(system, settings, report);
    state.counters["first_solve_ms"] =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(x.data());
  }
  for (auto _ : state) {
    report = {};
    const auto start = std::chrono::steady_clock::now();
    GridField x = solve_system(system, settings, report);
    elapsed += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["unknowns"] = static_cast<double>(system.unknowns);
  state.counters["iterations"] = static_cast<double>(report.iterations);
  state.counters["residual"] = report.residual;
  if (solver == Solver::multigrid)  // the cost in Gauss-Seidel sweeps of the same stencil
    state.counters["sweep_equivalents"] = elapsed / static_cast<double>(state.iterations()) / seconds_per_sweep(system);
}

void BM_Sweep(benchmark::State& state) {
  const HorizonSystem& s = problem(static_cast<std::uint32_t>(state.range(0)), Weights::cotangent).system;
  GridField x = s.start;
  for (auto _ : state) {
    gauss_seidel_sweep(s.stencil, s.rhs, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["nodes_per_s"] =
      benchmark::Counter(static_cast<double>(s.unknowns), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Sweep)->Arg(1000)->Unit(benchmark::kMillisecond);

// The multigrid's set-up alone (prolongation weights, Galerkin coarse operators, the coarsest
// level's decomposition): the part of BM_Smooth/.../multigrid that does not iterate.
void BM_MultigridSetup(benchmark::State& state) {
  const HorizonSystem& s = problem(static_cast<std::uint32_t>(state.range(0)), Weights::cotangent).system;
  const LargeBlockReuse reuse;
  for (auto _ : state) {
    StructuredMultigrid mg(s.stencil, s.symmetric);
    benchmark::DoNotOptimize(mg.levels());
  }
}
BENCHMARK(BM_MultigridSetup)->Arg(1000)->Unit(benchmark::kMillisecond);

// The paper's method as the stage runs it: Gauss-Seidel sweeps from the Coons grid until the
// true relative residual is 1e-8 (checked every 10 sweeps).
void BM_GaussSeidelToTolerance(benchmark::State& state) {
  const HorizonSystem& s = problem(static_cast<std::uint32_t>(state.range(0)), Weights::cotangent).system;
  SmoothSettings settings;
  settings.solver = Solver::gauss_seidel;
  settings.max_sweeps = std::numeric_limits<int>::max();
  SmoothReport report;
  for (auto _ : state) {
    report = {};
    GridField x = solve_system(s, settings, report);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["sweeps"] = static_cast<double>(report.iterations);
  state.counters["residual"] = report.residual;
}
BENCHMARK(BM_GaussSeidelToTolerance)->Arg(125)->Arg(250)->Unit(benchmark::kSecond);

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

void BM_OpenMeshJacobi(benchmark::State& state) {
  const GridStack& grids = problem(static_cast<std::uint32_t>(state.range(0)), Weights::cotangent).grids;
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> vertex;
  vertex.reserve(grids.nodes_per_horizon());
  for (const Vec3& p : grids.horizons[0].xyz) vertex.push_back(mesh.add_vertex({p[0], p[1], p[2]}));
  for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
    for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
      const auto a = vertex[grids.node(i, j)], b = vertex[grids.node(i + 1, j)];
      const auto c = vertex[grids.node(i + 1, j + 1)], d = vertex[grids.node(i, j + 1)];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  OpenMesh::Smoother::JacobiLaplaceSmootherT<TriMesh> smoother(mesh);
  smoother.initialize(OpenMesh::Smoother::SmootherT<TriMesh>::Tangential_and_Normal,
                      OpenMesh::Smoother::SmootherT<TriMesh>::C0);
  for (auto _ : state) smoother.smooth(1);
  state.counters["nodes_per_s"] =
      benchmark::Counter(static_cast<double>(mesh.n_vertices()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_OpenMeshJacobi)->Arg(1000)->Unit(benchmark::kMillisecond);

// BM_Smooth/<weights>/<solver>/<size>.
[[maybe_unused]] const bool registered = [] {
  struct Case {
    const char* weights_name;
    Weights weights;
    const char* solver_name;
    Solver solver;
    bool slow;  // only at the small size
  };
  for (const std::uint32_t n : {250U, 1000U})
    for (const Case& c : {Case{"cotangent", Weights::cotangent, "multigrid", Solver::multigrid, false},
                          Case{"cotangent", Weights::cotangent, "cholmod", Solver::direct, false},
                          Case{"cotangent", Weights::cotangent, "eigen_ldlt", Solver::eigen_ldlt, false},
                          Case{"cotangent", Weights::cotangent, "conjugate_gradient", Solver::conjugate_gradient, true},
                          Case{"uniform", Weights::uniform, "multigrid", Solver::multigrid, false},
                          Case{"mean_value", Weights::mean_value, "multigrid", Solver::multigrid, false}}) {
      if (c.slow && n > 250) continue;  // incomplete-Cholesky CG: ~2000 iterations per column at 1000
      const std::string name =
          std::string("BM_Smooth/") + c.weights_name + "/" + c.solver_name + "/" + std::to_string(n);
      auto* b = benchmark::RegisterBenchmark(
          name.c_str(), [c, n](benchmark::State& state) { smooth(state, c.weights, c.solver, n); });
      // No Iterations(): the names stay as they are, and a run over the minimum time is run once.
      b->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace
}  // namespace basinmesh::smoothing
