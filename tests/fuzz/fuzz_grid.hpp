#pragma once
// The body of the IRAP fuzz targets: the bytes parsed as a grid file named `name`, then triangulated.
// Parse errors are what most inputs give; crashes and sanitizer reports are what the fuzzer looks for.
#include "irap.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

namespace basinmesh::test {

template <class Parse>
int fuzz_grid(const std::uint8_t* data, std::size_t size, const Parse& parse, const char* name) {
  try {
    const auto grid = parse(std::string_view(reinterpret_cast<const char*>(data), size), name);
    (void)triangulate_grid(grid);
  } catch (const std::exception&) {
  }
  return 0;
}

}  // namespace basinmesh::test
