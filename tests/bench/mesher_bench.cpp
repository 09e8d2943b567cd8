// The constrained-grid chain, stage by stage (unfold, grid, match, map, assemble), on a
// synthetic basin of 10 horizons and two faults: cells grow 4x from one size to the next, so
// the ratio of times shows how the mesher scales. The model is built once, outside the timing.
// BM_Mesh/per_horizon is the paper's placement: the columns stay vertical and TetGen fills the
// fault bands (a separate process: its time is inside the assemble stage's).
#include "barycentric_map.hpp"
#include "cavity_fill.hpp"
#include "column_assembly.hpp"
#include "coons_grid.hpp"
#include "harmonic_unfolding.hpp"
#include "matched_nodes.hpp"
#include "synthetic_basin.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace basinmesh {
namespace {

std::shared_ptr<const BasinModel> ten_horizons() {
  static const std::shared_ptr<const BasinModel> model = [] {
    SyntheticBasinSpec spec;
    spec.thicknesses = {120, 100, 140, 90, 110, 130, 100, 120, 90};
    spec.faults = {{3500, 3000, 10, 60, 50}, {7000, 3000, 190, 90, 40}};
    return std::shared_ptr<const BasinModel>(new BasinModel(make_synthetic_basin(spec)));
  }();
  return model;
}

void mesh(benchmark::State& state, bool shared) {
  const auto model = ten_horizons();
  const auto cells = static_cast<std::uint32_t>(state.range(0));
  matching::MatchSettings placement;
  placement.shared = shared;
  std::size_t hexahedra = 0, total = 0;
  for (auto _ : state) {
    const auto unfolded = std::make_shared<const UnfoldedModel>(unfolding::unfold_harmonic(model, {}));
    const GridStack grids = gridding::coons_grids(unfolded, {cells, cells});
    matching::MatchReport matched;
    const GridStack on_faults = matching::match_fault_paths(grids, placement, matched);
    mapping::MapReport mapped;
    const GridStack in_3d = mapping::map_to_3d(on_faults, {}, mapped);
    assembly::AssemblyReport assembled;
    const UnfilledMesh unfilled = assembly::assemble_columns(in_3d, {}, assembled);
    filling::CavityFillReport filled;  // as fillers.tetgen: without cavities the mesh passes through
    const auto mesh = unfilled.facets.empty()
                          ? unfilled.mesh
                          : std::make_shared<const VolumeMesh>(filling::fill_cavities(unfilled, {}, filled));
    hexahedra = assembled.hexahedra;
    total = mesh->cell_count();
    benchmark::DoNotOptimize(total);
  }
  state.counters["cells"] = static_cast<double>(total);
  state.counters["hexahedra"] = static_cast<double>(hexahedra);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsIterationInvariantRate);
}
void BM_Mesh(benchmark::State& state) { mesh(state, true); }
void BM_MeshPerHorizon(benchmark::State& state) { mesh(state, false); }
BENCHMARK(BM_Mesh)->ArgName("cells_per_side")->Arg(125)->Arg(250)->Arg(500)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_MeshPerHorizon)->ArgName("cells_per_side")->Arg(125)->Arg(250)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace basinmesh
