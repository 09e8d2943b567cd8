// BM_Delaunay/basinmesh/N and BM_Delaunay/cgal/N: N uniform random points in the unit square, the same
// points for both, triangulated from scratch each iteration (the spatial sort included in both).
#include "triangulation.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>

#include <random>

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

}  // namespace

BENCHMARK(delaunay_basinmesh)->Name("BM_Delaunay/basinmesh")->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(delaunay_cgal)->Name("BM_Delaunay/cgal")->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
