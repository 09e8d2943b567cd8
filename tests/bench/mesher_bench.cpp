// The constrained-grid chain, stage by stage (unfold, grid, match, map, assemble), on a
// synthetic basin of 10 horizons and two faults: cells grow 4x from one size to the next, so
// the ratio of times shows how the mesher scales. The model is built once, outside the timing.
// BM_MeshTenCellsPerLayer divides every layer into 10 cells (layerers.stratigraphic, proportional).
// BM_MeshPerHorizon is the paper's placement: the columns stay vertical and TetGen fills the
// fault bands (a separate process). BM_Fill times fillers.tetgen on those bands against raw
// TetGen (tetgen -pYAQ, one process per part, one after the other) on the same .poly files.
#include "barycentric_map.hpp"
#include "cavity_fill.hpp"
#include "column_assembly.hpp"
#include "coons_grid.hpp"
#include "harmonic_unfolding.hpp"
#include "layer_divisions.hpp"
#include "matched_nodes.hpp"
#include "synthetic_basin.hpp"
#include "temp_dir.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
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

// cells_per_layer: layerers.stratigraphic's proportional count, the same for every layer.
void mesh(benchmark::State& state, bool shared, std::int64_t cells_per_layer = 1) {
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
    GridStack in_3d = mapping::map_to_3d(on_faults, {}, mapped);
    layering::LayeringSettings layering;
    layering.cells = {cells_per_layer};
    in_3d.layer_cells = layering::layer_cells(in_3d, layering);
    assembly::AssemblyReport assembled;
    const UnfilledMesh unfilled = assembly::assemble_columns(in_3d, {}, assembled);
    filling::CavityFillReport filled;  // as fillers.tetgen: without cavities the mesh passes through
    const auto mesh = unfilled.facets.empty()
                          ? unfilled.mesh
                          : std::make_shared<const VolumeMesh>(filling::fill_cavities(unfilled, {}, filled));
    hexahedra = assembled.cells.hexahedra;
    total = mesh->cell_count();
    benchmark::DoNotOptimize(total);
  }
  state.counters["cells"] = static_cast<double>(total);
  state.counters["hexahedra"] = static_cast<double>(hexahedra);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(total), benchmark::Counter::kIsIterationInvariantRate);
}
// The ten-horizon basin's fault bands at `cells` a side, assembled once.
const UnfilledMesh& bands(std::uint32_t cells) {
  static std::map<std::uint32_t, UnfilledMesh> made;
  if (const auto it = made.find(cells); it != made.end()) return it->second;
  const auto unfolded = std::make_shared<const UnfoldedModel>(unfolding::unfold_harmonic(ten_horizons(), {}));
  matching::MatchSettings per_horizon;
  per_horizon.shared = false;
  matching::MatchReport matched;
  mapping::MapReport mapped;
  const GridStack in_3d = mapping::map_to_3d(
      matching::match_fault_paths(gridding::coons_grids(unfolded, {cells, cells}), per_horizon, matched), {}, mapped);
  assembly::AssemblyReport assembled;
  return made[cells] = assembly::assemble_columns(in_3d, {}, assembled);
}

void BM_FillTetgenStage(benchmark::State& state) {
  const UnfilledMesh& unfilled = bands(static_cast<std::uint32_t>(state.range(0)));
  std::size_t tetrahedra = 0;
  for (auto _ : state) {
    filling::CavityFillReport report;
    benchmark::DoNotOptimize(filling::fill_cavities(unfilled, {}, report));
    tetrahedra = report.tetrahedra;
  }
  state.counters["tetrahedra"] = static_cast<double>(tetrahedra);
}

// The same parts' .poly files, kept from one fill (BASINMESH_KEEP_FILL), each run by tetgen alone.
void BM_FillRawTetgen(benchmark::State& state) {
  namespace fs = std::filesystem;
  const test::TempDir scratch_dir("bench-fill-" + std::to_string(state.range(0)));
  const fs::path& scratch = scratch_dir.path();
  const fs::path previous = fs::temp_directory_path();
  ::setenv("TMPDIR", scratch.c_str(), 1);
  ::setenv("BASINMESH_KEEP_FILL", "1", 1);
  filling::CavityFillReport report;
  (void)filling::fill_cavities(bands(static_cast<std::uint32_t>(state.range(0))), {}, report);
  ::unsetenv("BASINMESH_KEEP_FILL");
  ::setenv("TMPDIR", previous.c_str(), 1);
  std::vector<fs::path> parts;
  for (const auto& folder : fs::directory_iterator(scratch))
    for (const auto& file : fs::directory_iterator(folder.path()))
      if (file.path().extension() == ".poly" && file.path().stem().string().find('_') == std::string::npos)
        parts.push_back(file.path());
  if (parts.size() != report.parts.parts ||
      report.parts.parts_by_layer + report.parts.parts_tightened + report.parts.parts_as_polygons > 0) {
    state.SkipWithError("the fill did not take every part whole on the first try: no like-for-like input");
    return;
  }
  for (auto _ : state)
    for (const auto& part : parts) {
      const std::string command = "cd '" + part.parent_path().string() + "' && tetgen -pYAQ '" +
                                  part.filename().string() + "' > /dev/null 2>&1";
      if (std::system(command.c_str()) != 0) state.SkipWithError("tetgen failed");
    }
  state.counters["parts"] = static_cast<double>(parts.size());
}

void BM_Mesh(benchmark::State& state) { mesh(state, true); }
void BM_MeshPerHorizon(benchmark::State& state) { mesh(state, false); }
void BM_MeshTenCellsPerLayer(benchmark::State& state) { mesh(state, true, 10); }
BENCHMARK(BM_Mesh)->ArgName("cells_per_side")->Arg(125)->Arg(250)->Arg(500)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_MeshTenCellsPerLayer)
    ->ArgName("cells_per_side")
    ->Arg(250)
    ->Arg(500)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_MeshPerHorizon)->ArgName("cells_per_side")->Arg(125)->Arg(250)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_FillTetgenStage)->ArgName("cells_per_side")->Arg(125)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_FillRawTetgen)->ArgName("cells_per_side")->Arg(125)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
}  // namespace basinmesh
