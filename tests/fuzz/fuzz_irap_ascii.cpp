// libFuzzer: IRAP classic ASCII grids, then the triangulation.
#include "fuzz_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return basinmesh::test::fuzz_grid(data, size, basinmesh::parse_irap_ascii, "fuzz.fgr");
}
