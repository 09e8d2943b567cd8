// BM_Displacement/<who>/M: -Laplace(v) - grad(div v) = 0 on the unit square meshed from M points per side
// (triangulators.from_boundary; FreeFEM's buildmesh for FreeFEM), the top pushed down by 0.2 sin(pi x),
// the other sides held. basinmesh: the extension alone (the mesh is built once, outside the timing);
// freefem: its `solve` of the same P1 system with its sparse direct solver, timed by FreeFEM's clock()
// (counter solve_seconds; the wall time includes start-up and buildmesh). Counter points: the unknowns' points.
#include "boundary_mesh.hpp"
#include "displacement_extension.hpp"
#include "freefem.hpp"
#include "square_graph.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace {

void displacement_basinmesh(benchmark::State& state) {
  basinmesh::delaunay::BoundaryMeshReport meshing;
  const auto mesh =
      basinmesh::delaunay::mesh_from_boundary(basinmesh::test::square_graph(static_cast<int>(state.range(0))),
                                              basinmesh::delaunay::Region::parity, {}, meshing);
  std::vector<double> given(2 * mesh.point_count(), 0);
  std::vector<std::uint8_t> fixed(mesh.point_count(), 0);
  for (std::size_t i = 0; i < mesh.point_count(); ++i) {
    const auto p = mesh.point(i);
    fixed[i] = p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 ? 1 : 0;
    if (p[1] == 1) given[2 * i + 1] = -0.2 * std::sin(M_PI * p[0]);
  }
  basinmesh::smoothing::DisplacementReport report;
  for (auto _ : state)
    benchmark::DoNotOptimize(basinmesh::smoothing::extend_displacement(mesh, given, fixed, 1.0, report));
  state.counters["points"] = static_cast<double>(mesh.point_count());
}

void displacement_freefem(benchmark::State& state) {
  std::ostringstream script;
  script << "int m = " << state.range(0) << ";\n"
         << "border a(t=0,1){x=t; y=0; label=1;} border b(t=0,1){x=1; y=t; label=2;}\n"
         << "border c(t=0,1){x=1-t; y=1; label=3;} border d(t=0,1){x=0; y=1-t; label=4;}\n"
         << "mesh Th = buildmesh(a(m) + b(m) + c(m) + d(m));\n"
         << "fespace Vh(Th, [P1, P1]);\nVh [u, v], [w, s];\nreal t0 = clock();\n"
         << "solve elastic([u, v], [w, s], solver=sparsesolver) = int2d(Th)(dx(u)*dx(w) + dy(u)*dy(w) + "
            "dx(v)*dx(s) + dy(v)*dy(s) + (dx(u) + dy(v))*(dx(w) + dy(s))) + on(1, 2, 4, u=0, v=0) + "
            "on(3, u=0, v=-0.2*sin(pi*x));\n"
         << "{ ofstream f(\"result.txt\"); f << Th.nv << \" \" << clock() - t0 << endl; }\n";
  basinmesh::bench::run_freefem(state, script.str(), [&](const std::filesystem::path& folder) {
    double points = 0, seconds = 0;
    std::ifstream(folder / "result.txt") >> points >> seconds;
    state.counters["points"] = points;
    state.counters["solve_seconds"] = seconds;
  });
}

}  // namespace

BENCHMARK(displacement_basinmesh)->Name("BM_Displacement/basinmesh")->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(displacement_freefem)
    ->Name("BM_Displacement/freefem")
    ->Arg(100)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
