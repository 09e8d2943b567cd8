#pragma once
// Text helpers shared by stages and the kernel.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iterator>
#include <string>
#include <string_view>

namespace basinmesh {

// The items of `range` with `separator` between them: join({"a", "b"}, ", ") is "a, b".
// `text` turns an item into something appendable to a std::string (the item itself by default).
template <class Range, class Text>
[[nodiscard]] std::string join(const Range& range, std::string_view separator, Text&& text) {
  std::string out;
  bool first = true;
  for (const auto& item : range) {
    if (!first) out += separator;
    first = false;
    out += text(item);
  }
  return out;
}

template <class Range>
[[nodiscard]] std::string join(const Range& range, std::string_view separator) {
  return join(range, separator, [](const auto& item) -> decltype(auto) { return item; });
}

// A path's extension in lower case, with its dot: ".msh" for "Mesh.MSH", "" for none.
[[nodiscard]] inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace basinmesh
