// libFuzzer: IRAP binary grids (the bytes as a .gri file), then the triangulation.
#include "fuzz_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return basinmesh::test::fuzz_grid(data, size, basinmesh::parse_irap_binary, "fuzz.gri");
}
