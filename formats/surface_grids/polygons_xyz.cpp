// RMS polygons as 'x y z' lines, each polygon ended by '999.0 999.0 999.0'.
#include "polygons.hpp"
#include "text_scanner.hpp"

#include <basinmesh/atomic_file.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace basinmesh {

namespace {
constexpr double kSeparator = 999.0;
}

PolylineSet parse_polygons_xyz(std::string_view text, const std::filesystem::path& name, ZSense z) {
  if (text.empty()) throw ParseError(name, 1, "expected a point 'x y z', found an empty file");
  TextScanner s(name, text);
  PolylineSet set;
  set.name = name.stem().string();
  set.crs.axis_units = {"", "", ""};  // the format stores none
  set.crs.z_was_depth = z == ZSense::depth;
  const double sign = z == ZSense::depth ? -1.0 : 1.0;
  Polyline3 current;
  while (s.next_line()) {
    if (s.at_end_of_line()) continue;
    const double x = s.finite("x, a finite number");
    const double y = s.finite("y, a finite number");
    const double zz = s.finite("z, a finite number");
    if (!s.at_end_of_line()) s.expected("the end of the line after x y z", s.next_token());
    if (x == kSeparator && y == kSeparator && zz == kSeparator) {
      if (!current.points.empty()) set.lines.push_back(std::move(current));
      current = Polyline3{};
      continue;
    }
    current.points.push_back({x, y, sign * zz});
  }
  // The last polygon may lack its separator (tolerated: nothing is ambiguous).
  if (!current.points.empty()) set.lines.push_back(std::move(current));
  return set;
}

PolylineSet read_polygons_xyz(const std::filesystem::path& path, ZSense z) {
  return parse_polygons_xyz(read_file(path), path, z);
}

void write_polygons_xyz(const PolylineSet& set, const std::filesystem::path& path) {
  const double sign = set.crs.z_was_depth ? -1.0 : 1.0;
  std::string text;
  auto put = [&text](double v) {
    std::array<char, 64> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 6);
    if (ec != std::errc()) throw std::invalid_argument("cannot write " + std::to_string(v));
    text.append(buf.data(), end);
  };
  auto point = [&](const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[static_cast<std::size_t>(k)]))
        throw std::invalid_argument("cannot write " + path.string() + ": a point is not finite");
      put(k == 2 ? sign * p[2] : p[static_cast<std::size_t>(k)]);
      text += k == 2 ? '\n' : ' ';
    }
  };
  for (const auto& line : set.lines) {
    if (line.points.empty()) continue;
    for (const auto& p : line.points) point(p);
    if (line.closed) point(line.points.front());
    text += "999.000000 999.000000 999.000000\n";
  }
  AtomicFile::write(path, text);
}

Identification identify_polygons_xyz(const std::filesystem::path& path, std::string_view head) {
  // Whole lines only: the head may end inside one.
  bool first = true;
  const auto last_newline = head.rfind('\n');
  if (last_newline == std::string_view::npos) return Identification::no;
  TextScanner whole(path, head.substr(0, last_newline + 1));
  while (whole.next_line()) {
    if (whole.at_end_of_line()) continue;
    const auto x = to_real(whole.next_token()), y = to_real(whole.next_token()), z = to_real(whole.next_token());
    if (!x || !y || !z || !whole.at_end_of_line()) return first ? Identification::no : Identification::unknown;
    if (!first && *x == kSeparator && *y == kSeparator && *z == kSeparator) return Identification::yes;
    first = false;
  }
  return first ? Identification::no : Identification::unknown;
}

}  // namespace basinmesh
