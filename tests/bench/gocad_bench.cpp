// readers.gocad on the ringmesh models: the whole read (parse, meshes, roles,
// box top and bottom, border tags) and the text parse alone, in bytes/s.
#include "gocad_objects.hpp"
#include "gocad_reader.hpp"
#include "text_scanner.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

std::filesystem::path ringmesh(const std::string& name) {
  return std::filesystem::path(GOCAD_BENCH_SHARED_DIR) / "data" / "ringmesh" / name;
}

// `parse` on the text of ringmesh model `name`, once an iteration, in bytes of text per second.
template <class Parse>
void parse_model_text(benchmark::State& state, const std::string& name, Parse parse) {
  const auto path = ringmesh(name);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("needs ../shared/data: absent");
    return;
  }
  const auto text = basinmesh::read_file(path);
  for (auto _ : state) {
    auto parsed = parse(text, path);
    benchmark::DoNotOptimize(parsed);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}

void read_model(benchmark::State& state, const std::string& name) {
  parse_model_text(state, name,
                   [](const auto& text, const auto& path) { return basinmesh::gocad::parse_gocad(text, path); });
}

void parse_objects(benchmark::State& state, const std::string& name) {
  parse_model_text(state, name, [](const auto& text, const auto& path) {
    return basinmesh::gocad::parse_gocad_objects(text, path);
  });
}

}  // namespace

BENCHMARK_CAPTURE(read_model, modelA1, std::string("modelA1.ml"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read_model, modelA4, std::string("modelA4.ml"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parse_objects, modelA1, std::string("modelA1.ml"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parse_objects, modelA4, std::string("modelA4.ml"))->Unit(benchmark::kMillisecond);
