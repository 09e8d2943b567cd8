// libFuzzer target of the Triangle .node/.poly/.ele readers. The bytes are read as a .node and as a
// .poly file, and as an .ele over a fixed square of four vertices; input with a form feed is split
// into a .node (the .poly's vertices when it lists none) and a .poly at it.
#include "triangle_files.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

namespace {

template <class Parse>
void quietly(Parse&& parse) {
  try {
    parse();
  } catch (const std::exception&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kSquare = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  const auto square = basinmesh::parse_triangle_nodes(kSquare, "fuzz.node");
  quietly([&] { (void)basinmesh::parse_triangle_nodes(text, "fuzz.node"); });
  quietly([&] { (void)basinmesh::parse_triangle_poly(text, "fuzz.poly", [&] { return square; }); });
  quietly([&] { (void)basinmesh::parse_triangle_elements(text, "fuzz.ele", square); });
  const auto feed = text.find('\f');
  if (feed != std::string_view::npos)
    quietly([&] {
      (void)basinmesh::parse_triangle_poly(text.substr(feed + 1), "fuzz.poly", [&] {
        return basinmesh::parse_triangle_nodes(text.substr(0, feed), "fuzz.node");
      });
    });
  return 0;
}
