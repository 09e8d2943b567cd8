// BM_Delaunay/basinmesh/N and BM_Delaunay/cgal/N: N uniform random points in the unit square, the same
// points for both, triangulated from scratch each iteration (the spatial sort included in both).
// BM_BoundaryMesh/basinmesh/M and BM_BoundaryMesh/freefem/M: the unit square meshed from M points per
// side, by triangulators.from_boundary and by FreeFEM's buildmesh (FreeFem++ run on a script, its
// start-up and the script's parse included: about 0.1 s; skipped when FreeFem++ is not installed).
#include "boundary_mesh.hpp"
#include "freefem.hpp"
#include "square_graph.hpp"
#include "triangulation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace {

std::vector<basinmesh::Vec2> uniform_points(std::size_t n) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<basinmesh::Vec2> points(n);
  for (auto& p : points) p = {u(random), u(random)};
  return points;
}

void delaunay_basinmesh(benchmark::State& state) {
  const auto points = uniform_points(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    basinmesh::delaunay::Triangulation triangulation(points);
    benchmark::DoNotOptimize(triangulation.slot_count());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void delaunay_cgal(benchmark::State& state) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> points;
  for (const auto& p : uniform_points(static_cast<std::size_t>(state.range(0)))) points.emplace_back(p[0], p[1]);
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<Kernel> triangulation;
    triangulation.insert(points.begin(), points.end());
    benchmark::DoNotOptimize(triangulation.number_of_faces());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void boundary_mesh_basinmesh(benchmark::State& state) {
  const auto graph = basinmesh::test::square_graph(static_cast<int>(state.range(0)));
  basinmesh::delaunay::BoundaryMeshReport report;
  std::size_t points = 0;
  for (auto _ : state)
    points =
        basinmesh::delaunay::mesh_from_boundary(graph, basinmesh::delaunay::Region::parity, {}, report).point_count();
  state.counters["vertices"] = static_cast<double>(points);
  state.counters["min_angle"] = report.min_angle;
}

void boundary_mesh_freefem(benchmark::State& state) {
  std::ostringstream script;
  script << "int m = " << state.range(0) << ";\n"
         << "border a(t=0,1){x=t; y=0;} border b(t=0,1){x=1; y=t;}\n"
         << "border c(t=0,1){x=1-t; y=1;} border d(t=0,1){x=0; y=1-t;}\n"
         << "mesh Th = buildmesh(a(m) + b(m) + c(m) + d(m));\n"
         << "{ ofstream f(\"vertices.txt\"); f << Th.nv << endl; }\n";
  basinmesh::bench::run_freefem(state, script.str(), [&](const std::filesystem::path& folder) {
    double vertices = 0;
    std::ifstream(folder / "vertices.txt") >> vertices;
    state.counters["vertices"] = vertices;
  });
}

}  // namespace

BENCHMARK(boundary_mesh_basinmesh)
    ->Name("BM_BoundaryMesh/basinmesh")
    ->Arg(500)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(boundary_mesh_freefem)->Name("BM_BoundaryMesh/freefem")->Arg(500)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(delaunay_basinmesh)->Name("BM_Delaunay/basinmesh")->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(delaunay_cgal)->Name("BM_Delaunay/cgal")->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
