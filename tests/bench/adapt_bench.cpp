// BM_Adapt/<who>/<error in thousandths>: f(x, y) = 10x^3 + y^3 + atan2(0.01, sin(5y) - 2x) on [-1, 1]^2,
// four passes from the 5 x 5 square, then the L2 error of the P1 field at the nodes of a 1000 x 1000
// grid (counter l2) and the vertex count (counter vertices). basinmesh_l2: adapters.metric with lp = 2;
// basinmesh_seed: with the seed's metric (lp = 0); freefem: FreeFEM's adaptmesh(Th, fh, err=...) from
// square(5, 5), its error measured by FreeFEM on square(1000, 1000) (P1 interpolation, int2d): the same
// measure. Skipped without FreeFem++.
#include "adaptation.hpp"
#include "boundary_mesh.hpp"
#include "expression.hpp"
#include "freefem.hpp"
#include "p1_error.hpp"
#include "square_graph.hpp"

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

namespace {

constexpr const char* kFunction = "10*x^3 + y^3 + atan2(0.01, sin(5*y) - 2*x)";

basinmesh::TriangleMesh2D start_square() {
  const auto graph = basinmesh::test::square_graph(5, -1, 1);
  basinmesh::delaunay::BoundaryMeshReport report;
  return basinmesh::delaunay::mesh_from_boundary(graph, basinmesh::delaunay::Region::parity, {}, report);
}

void adapt_basinmesh(benchmark::State& state, double lp) {
  const auto start = start_square();
  basinmesh::adaptation::AdaptSettings settings;
  settings.functions = {kFunction};
  settings.bounds.error = static_cast<double>(state.range(0)) / 1000;
  settings.bounds.lp = lp;
  std::vector<basinmesh::adaptation::AdaptPass> passes;
  basinmesh::TriangleMesh2D mesh;
  for (auto _ : state) mesh = basinmesh::adaptation::adapt(start, settings, passes);
  state.counters["vertices"] = static_cast<double>(mesh.point_count());
  state.counters["l2"] = basinmesh::adaptation::p1_l2_error(mesh, mesh.point_data[0].values,
                                                            basinmesh::adaptation::Expression(kFunction), -1, 1, 1000);
}

void adapt_freefem(benchmark::State& state) {
  std::ostringstream script;
  script << "mesh Th = square(5, 5, [2*x-1, 2*y-1]);\n"
         << "func f = " << kFunction << ";\n"
         << "fespace Vh(Th, P1);\nVh fh = f;\n"
         << "for (int i = 0; i < 4; i++) { Th = adaptmesh(Th, fh, err=" << state.range(0) / 1000.0 << "); fh = f; }\n"
         << "mesh Tg = square(1000, 1000, [2*x-1, 2*y-1]);\nfespace Vg(Tg, P1);\nVg e = fh - f;\n"
         << "{ ofstream out(\"result.txt\"); out << Th.nv << \" \" << sqrt(int2d(Tg)(e^2)) << endl; }\n";
  basinmesh::bench::run_freefem(state, script.str(), [&](const std::filesystem::path& folder) {
    double vertices = 0, l2 = 0;
    std::ifstream(folder / "result.txt") >> vertices >> l2;
    state.counters["vertices"] = vertices;
    state.counters["l2"] = l2;
  });
}

void adapt_l2(benchmark::State& state) { adapt_basinmesh(state, 2); }
void adapt_seed(benchmark::State& state) { adapt_basinmesh(state, 0); }

}  // namespace

BENCHMARK(adapt_l2)
    ->Name("BM_Adapt/basinmesh_l2")
    ->Arg(50)
    ->Arg(25)
    ->Arg(12)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(adapt_seed)
    ->Name("BM_Adapt/basinmesh_seed")
    ->Arg(400)
    ->Arg(200)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(adapt_freefem)
    ->Name("BM_Adapt/freefem")
    ->Arg(20)
    ->Arg(10)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
