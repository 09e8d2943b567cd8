// ZMAP+ free points (RMS polygon export): '@name, DATA, ...', one header line
// per field ('X (EASTING), 1, 1, 1, 1, 20,, 1.0E+30,,, 4, 0': name, number,
// type, ..., start and end column, ..., null value, ...), '@', then one row of
// blank-separated values per point.
#include "zmap.hpp"
#include "zmap_header.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace basinmesh {

namespace {

struct Field {
  std::string name;
  std::optional<double> null_value;
};

bool starts_with(std::string_view name, std::string_view prefix) {
  return name.size() >= prefix.size() && zmap::iequals(name.substr(0, prefix.size()), prefix);
}

}  // namespace

PolylineSet parse_zmap_polygons(std::string_view text, const std::filesystem::path& name, ZSense z) {
  if (text.empty()) throw ParseError(name, 1, "expected a ZMAP+ header '@name, DATA, ...', found an empty file");
  TextScanner s(name, text);
  if (!zmap::next_header_line(s)) s.fail("expected a ZMAP+ header '@name, DATA, ...', found the end of the file");
  if (s.rest().front() != '@') s.expected("a ZMAP+ header '@name, DATA, ...'", s.next_token());
  const auto title = zmap::fields(s.rest().substr(1));
  if (title.size() < 2 || !zmap::iequals(title[1], "DATA"))
    s.expected("DATA after the header name", title.size() < 2 ? std::string_view{} : title[1]);

  std::vector<Field> fields;
  for (;;) {
    if (!zmap::next_header_line(s)) s.fail("expected a field line or '@' ending the header, found the end of the file");
    if (zmap::trim(s.line()) == "@") break;
    const auto f = zmap::fields(s.line());
    Field field{std::string(f[0]), std::nullopt};
    if (f.size() > 7 && !f[7].empty()) {
      const auto v = to_real(f[7]);
      if (!v) s.expected("the field's null value (8th field), a number", f[7]);
      field.null_value = v;
    }
    fields.push_back(std::move(field));
  }
  auto column = [&](std::string_view prefix) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (starts_with(fields[k].name, prefix)) return k;
    return std::nullopt;
  };
  const auto cx = column("X"), cy = column("Y"), cz = column("Z"), cseg = column("SEG");
  if (!cx || !cy || !cz)
    s.fail("expected fields X, Y and Z in the header, found " + std::to_string(fields.size()) + " fields without " +
           (!cx   ? "X"
            : !cy ? "Y"
                  : "Z"));

  PolylineSet set;
  set.name = name.stem().string();
  set.crs.axis_units = {"", "", ""};  // the format stores none
  set.crs.z_was_depth = z == ZSense::depth;
  const double sign = z == ZSense::depth ? -1.0 : 1.0;
  auto is_null = [&](std::size_t k, double v) {
    const auto& n = fields[k].null_value;
    return n && std::abs(v - *n) <= 1e-9 * std::max(1.0, std::abs(*n));
  };

  Polyline3* current = nullptr;  // null after a break
  std::vector<double> row(fields.size());
  std::vector<std::string_view> tokens(fields.size());
  while (s.next_line()) {
    if (s.at_end_of_line() || s.line().front() == '!' || s.line().front() == '+') continue;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      tokens[k] = s.next_token();
      const auto v = to_real(tokens[k]);
      if (!v || !std::isfinite(*v)) s.expected(fields[k].name + ", a finite number", tokens[k]);
      row[k] = *v;
    }
    if (!s.at_end_of_line())
      s.expected("the end of the line after " + std::to_string(fields.size()) + " values", s.next_token());
    if (is_null(*cx, row[*cx]) || is_null(*cy, row[*cy])) {
      current = nullptr;  // a null point ends a polygon
      continue;
    }
    if (is_null(*cz, row[*cz])) s.expected(fields[*cz].name + ", a defined value (not the null value)", tokens[*cz]);
    std::int64_t id = -1;
    if (cseg) {
      const double seg = row[*cseg];
      if (seg != std::floor(seg) || std::abs(seg) > 9.0e15)
        s.expected(fields[*cseg].name + ", an integer", tokens[*cseg]);
      id = static_cast<std::int64_t>(seg);
    }
    if (current == nullptr || current->id != id) {
      set.lines.push_back(Polyline3{{}, id, {}, false});
      current = &set.lines.back();
    }
    current->points.push_back({row[*cx], row[*cy], sign * row[*cz]});
  }
  return set;
}

PolylineSet read_zmap_polygons(const std::filesystem::path& path, ZSense z) {
  return parse_zmap_polygons(read_file(path), path, z);
}

Identification identify_zmap_polygons(const std::filesystem::path&, std::string_view head) {
  return zmap::identify(head, zmap::Kind::points);
}

}  // namespace basinmesh
