// readers.grdecl on reek_sim.grdecl (3.8 MB, 40 x 64 x 14): the deck parse
// alone (the text path: lexer and from_chars), and the whole reader (parse,
// mesh and model), in bytes of GRDECL text per second.
#include "grdecl_deck.hpp"
#include "grdecl_mesh.hpp"
#include "grdecl_model.hpp"
#include "text_scanner.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

std::filesystem::path reek() {
  return std::filesystem::path(BASINMESH_GRDECL_SHARED_DIR) / "data/xtgeo/reek_sim.grdecl";
}

// `step(path, text)` on reek_sim.grdecl once an iteration, in bytes of GRDECL text per second;
// skipped without the file.
template <class Step>
void on_reek(benchmark::State& state, Step step) {
  const auto path = reek();
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("needs ../shared/data: absent");
    return;
  }
  const auto text = basinmesh::read_file(path);
  for (auto _ : state) step(path, text);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_GrdeclParseReek(benchmark::State& state) {
  on_reek(state, [](const auto& path, const auto& text) {
    benchmark::DoNotOptimize(basinmesh::grdecl::parse_grdecl(text, path));
  });
}
BENCHMARK(BM_GrdeclParseReek)->Unit(benchmark::kMillisecond);

void BM_GrdeclReadReekMesh(benchmark::State& state) {
  on_reek(state, [](const auto& path, const auto&) {
    const auto deck = basinmesh::grdecl::read_grdecl(path);
    benchmark::DoNotOptimize(basinmesh::grdecl::build_volume_mesh(deck));
  });
}
BENCHMARK(BM_GrdeclReadReekMesh)->Unit(benchmark::kMillisecond);

void BM_GrdeclReadReekMeshAndModel(benchmark::State& state) {
  on_reek(state, [](const auto& path, const auto&) {
    const auto deck = basinmesh::grdecl::read_grdecl(path);
    benchmark::DoNotOptimize(basinmesh::grdecl::build_volume_mesh(deck));
    benchmark::DoNotOptimize(basinmesh::grdecl::build_basin_model(deck));
  });
}
BENCHMARK(BM_GrdeclReadReekMeshAndModel)->Unit(benchmark::kMillisecond);

}  // namespace
