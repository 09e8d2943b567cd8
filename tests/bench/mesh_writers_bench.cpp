// Mesh writers on one 1M-hexahedron block (101^3 points, layers, 60,000 tagged
// boundary quads): Gmsh MSH 4.1 and, cut into 6M tetrahedra, TetGen
// .node/.ele/.face, against writers.vtu on the same mesh in the same run; and
// the MSH and TetGen readers on the files just written. Bytes/s are of the
// files (VTU's are zlib-compressed, so compare its cells/s too).
#include "mesh_samples.hpp"
#include "msh.hpp"
#include "temp_dir.hpp"
#include "tetgen.hpp"
#include "vtk_conversion.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

const basinmesh::VolumeMesh& hexes() {
  static const auto mesh = basinmesh::test::hex_block(100, 100, 100, 459621.0512345678);
  return mesh;
}

const basinmesh::VolumeMesh& tets() {
  static const auto mesh = basinmesh::test::tetrahedralize(hexes());
  return mesh;
}

// A file in the benchmarks' temporary folder (removed at exit with what is left in it).
fs::path scratch(const std::string& name) {
  static const basinmesh::test::TempDir dir("bench-mesh");
  return dir / name;
}

// Each benchmark removes what it wrote, so that the next one has the disk space.
void clean(std::initializer_list<fs::path> files) {
  std::error_code ignored;
  for (const auto& f : files) fs::remove(f, ignored);
}

std::uint64_t size_of(const fs::path& stem, std::initializer_list<const char*> extensions) {
  std::uint64_t bytes = 0;
  for (const auto* ext : extensions) bytes += fs::file_size(basinmesh::tetgen_file(stem, ext));
  return bytes;
}

void report(benchmark::State& state, std::uint64_t bytes, std::size_t cells) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * cells));
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
}

// `write(mesh, path)` once an iteration, reported by the bytes it says it wrote and by cells.
template <class Write>
void write_mesh(benchmark::State& state, const basinmesh::VolumeMesh& mesh, const fs::path& path, const Write& write) {
  std::uint64_t bytes = 0;
  for (auto _ : state) bytes = write(mesh, path).bytes;
  report(state, bytes, mesh.cell_count());
}

void BM_WriteMsh1MHex(benchmark::State& state) {
  const auto path = scratch("block.msh");
  write_mesh(state, hexes(), path, [](const auto& mesh, const auto& file) { return basinmesh::write_msh(mesh, file); });
  clean({path});
}

void BM_WriteTetgen6MTets(benchmark::State& state) {
  const auto path = scratch("block.ele");
  write_mesh(state, tets(), path,
             [](const auto& mesh, const auto& file) { return basinmesh::write_tetgen(mesh, file); });
  const auto stem = basinmesh::tetgen_stem(path);
  clean({basinmesh::tetgen_file(stem, ".node"), path, basinmesh::tetgen_file(stem, ".face")});
}

// writers.vtu on `mesh` into scratch file `name`: the bytes of the VTU and of its faces VTP.
void write_vtu(benchmark::State& state, const basinmesh::VolumeMesh& mesh, const std::string& name) {
  const auto path = scratch(name);
  for (auto _ : state) basinmesh::write_vtu(mesh, path);
  report(state, fs::file_size(path) + fs::file_size(basinmesh::faces_path(path)), mesh.cell_count());
  clean({path, basinmesh::faces_path(path)});
}

void BM_WriteVtu1MHex(benchmark::State& state) { write_vtu(state, hexes(), "block.vtu"); }
void BM_WriteVtu6MTets(benchmark::State& state) { write_vtu(state, tets(), "tets.vtu"); }

void BM_ReadMsh1MHex(benchmark::State& state) {
  const auto path = scratch("read.msh");
  basinmesh::write_msh(hexes(), path);
  std::size_t cells = 0;
  for (auto _ : state) cells = basinmesh::read_msh(path).cell_count();
  report(state, fs::file_size(path), cells);
  clean({path});
}

void BM_ReadTetgen6MTets(benchmark::State& state) {
  const auto path = scratch("read.ele");
  basinmesh::write_tetgen(tets(), path);
  std::size_t cells = 0;
  for (auto _ : state) cells = basinmesh::read_tetgen(path).cell_count();
  const auto stem = basinmesh::tetgen_stem(path);
  report(state, size_of(stem, {".node", ".ele", ".face"}), cells);
  clean({basinmesh::tetgen_file(stem, ".node"), path, basinmesh::tetgen_file(stem, ".face")});
}

BENCHMARK(BM_WriteMsh1MHex)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WriteVtu1MHex)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WriteTetgen6MTets)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_WriteVtu6MTets)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ReadMsh1MHex)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ReadTetgen6MTets)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
