// readers.tetgen core: TetGen .node/.ele/.face -> VolumeMesh.
#include "mapped_file.hpp"
#include "tetgen.hpp"
#include "tetgen_files.hpp"

#include <basinmesh/strings.hpp>

#include <text_scanner.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace basinmesh {
namespace {

// TetGen's lines: numbers separated by blanks, `#` starts a comment, blank lines skipped.
// Comment lines before the first number line are kept: they may carry names.
class DataLines {
 public:
  DataLines(const std::filesystem::path& name, std::string_view text) : s_(name, text), size_(text.size()) {}

  bool next() {
    while (s_.next_line()) {
      auto line = s_.line();
      const auto hash = line.find('#');
      if (hash != std::string_view::npos) {
        if (!seen_data_) comments_.push_back(line.substr(hash));
        line = line.substr(0, hash);
      }
      data_ = line;
      pos_ = 0;
      if (!at_end()) {
        seen_data_ = true;
        return true;
      }
    }
    return false;
  }
  void need(std::string_view what) {
    if (!next()) missing(what);
  }
  // need() for lines whose description costs a string: built only when the line is missing.
  void need_entry(std::string_view kind, std::int64_t i, std::int64_t count) {
    if (!next()) missing(std::string(kind) + " " + std::to_string(i + 1) + " of " + std::to_string(count));
  }
  [[noreturn]] void missing(std::string_view what) const {
    if (!seen_data_)
      throw ParseError(s_.file(), std::max<std::size_t>(s_.line_number(), 1),
                       "expected " + std::string(what) + ", found " +
                           (s_.line_number() == 0 ? "an empty file" : "only comments and blank lines"));
    s_.fail("expected " + std::string(what) + ", found the end of the file");
  }
  std::string_view token() {
    while (pos_ < data_.size() && blank(data_[pos_])) ++pos_;
    const auto start = pos_;
    while (pos_ < data_.size() && !blank(data_[pos_])) ++pos_;
    return data_.substr(start, pos_ - start);
  }
  bool at_end() {
    auto p = pos_;
    while (p < data_.size() && blank(data_[p])) ++p;
    return p == data_.size();
  }
  std::int64_t integer(std::string_view what) {
    const auto t = token();
    const auto v = to_integer(t);
    if (!v) s_.expected(what, t);
    return *v;
  }
  // A header field that may be left out (TetGen's defaults).
  std::int64_t integer_or(std::string_view what, std::int64_t fallback) { return at_end() ? fallback : integer(what); }
  // A count the file can hold (an entry takes more than a byte); `reserve` how many to allocate for.
  std::int64_t count(std::string_view what) {
    const auto t = token();
    const auto v = to_integer(t);
    if (!v || *v < 0) s_.expected(what, t);
    if (static_cast<std::uint64_t>(*v) > size_)
      s_.expected(std::string(what) + " that a file of " + std::to_string(size_) + " bytes can hold", t);
    return *v;
  }
  // Entries of at least `bytes` bytes that the file can hold: never allocate for more than that.
  [[nodiscard]] std::size_t reserve(std::int64_t count, std::size_t bytes) const {
    return std::min(static_cast<std::size_t>(count), size_ / bytes);
  }
  double real(std::string_view what) {
    const auto t = token();
    const auto v = to_real(t);
    if (!v) s_.expected(what, t);
    return *v;
  }
  double finite(std::string_view what) {
    const auto t = token();
    const auto v = to_real(t);
    if (!v || !std::isfinite(*v)) s_.expected(what, t);
    return *v;
  }
  void end(std::string_view after) {
    if (!at_end()) s_.expected("the end of the line after " + std::string(after), token());
  }
  [[noreturn]] void fail(const std::string& message) const { s_.fail(message); }
  [[noreturn]] void expected(std::string_view what, std::string_view found) const { s_.expected(what, found); }
  [[nodiscard]] const std::vector<std::string_view>& comments() const { return comments_; }

 private:
  static bool blank(char c) { return c == ' ' || c == '\t' || c == ','; }
  TextScanner s_;
  std::size_t size_;
  std::string_view data_;
  std::size_t pos_ = 0;
  bool seen_data_ = false;
  std::vector<std::string_view> comments_;
};

// Names written by write_tetgen: `# basinmesh <kind> <components> <name>` lines, in order.
std::vector<NamedArray> named_columns(const std::vector<std::string_view>& comments, std::string_view prefix,
                                      std::int64_t columns, std::size_t count) {
  std::vector<NamedArray> arrays;
  std::int64_t named = 0;
  for (auto line : comments) {
    if (!line.starts_with(prefix)) continue;
    line.remove_prefix(prefix.size());
    const auto space = line.find(' ');
    const auto k = to_integer(line.substr(0, space));
    if (!k || *k < 1 || *k > 9 || space == std::string_view::npos) continue;
    arrays.push_back({std::string(line.substr(space + 1)), static_cast<int>(*k), {}});
    named += *k;
  }
  if (named != columns) {  // not ours, or edited: one scalar array per column
    arrays.clear();
    for (std::int64_t i = 0; i < columns; ++i) arrays.push_back({"attribute_" + std::to_string(i + 1), 1, {}});
  }
  for (auto& a : arrays) a.values.reserve(count * static_cast<std::size_t>(a.components));
  return arrays;
}

// Reads `columns` attribute values into the arrays, in their order.
void read_columns(DataLines& in, std::vector<NamedArray>& arrays) {
  for (auto& a : arrays)
    for (int k = 0; k < a.components; ++k) a.values.push_back(in.real("an attribute value"));
}

std::int64_t node_ref(DataLines& in, const TetgenNodes& nodes, std::string_view element, std::int64_t index) {
  const auto t = in.token();
  const auto v = to_integer(t);
  if (!v) in.expected("a node index", t);
  const auto n = static_cast<std::int64_t>(nodes.points.size() / 3);
  if (*v < nodes.first_index || *v - nodes.first_index >= n)
    in.fail(std::string(element) + " " + std::to_string(index) + " names node " + std::to_string(*v) +
            ", but the .node file numbers its " + std::to_string(n) + " nodes from " +
            std::to_string(nodes.first_index) + " to " + std::to_string(nodes.first_index + n - 1));
  return *v - nodes.first_index;
}

}  // namespace

TetgenNodes parse_tetgen_nodes(std::string_view text, const std::filesystem::path& name) {
  DataLines in(name, text);
  in.need("the .node header: points dimension attributes markers");
  const auto count = in.count("the number of points");
  const auto dim = in.integer_or("the dimension", 3);
  if (dim != 3) in.fail("expected dimension 3, found " + std::to_string(dim));
  const auto attributes = in.integer_or("the number of attributes", 0);
  if (attributes < 0 || attributes > 1000)
    in.fail("expected 0 to 1000 attributes, found " + std::to_string(attributes));
  const auto markers = in.integer_or("the number of boundary markers (0 or 1)", 0);
  if (markers != 0 && markers != 1) in.fail("expected 0 or 1 boundary markers, found " + std::to_string(markers));
  in.end("the .node header");
  TetgenNodes nodes;
  nodes.points.reserve(in.reserve(count, 8) * 3);
  auto arrays = named_columns(in.comments(), tetgen::kPointArray, attributes, in.reserve(count, 8));
  NamedArray marker{"boundary_marker", 1, {}};
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("node", i, count);
    const auto t = in.token();
    const auto index = to_integer(t);
    if (i == 0) {
      if (!index) in.expected("a node index", t);
      nodes.first_index = *index;
    } else if (!index || *index != nodes.first_index + i) {
      in.expected("node index " + std::to_string(nodes.first_index + i), t);
    }
    for (int k = 0; k < 3; ++k) nodes.points.push_back(in.finite("a finite coordinate"));
    read_columns(in, arrays);
    if (markers) marker.values.push_back(static_cast<double>(in.integer("a boundary marker")));
    if (!in.at_end()) in.end("node " + std::to_string(*index));
  }
  nodes.point_data = std::move(arrays);
  if (markers) nodes.point_data.push_back(std::move(marker));
  return nodes;
}

TetgenElements parse_tetgen_elements(std::string_view text, const std::filesystem::path& name,
                                     const TetgenNodes& nodes) {
  DataLines in(name, text);
  in.need("the .ele header: tetrahedra nodes-per-tetrahedron attributes");
  const auto count = in.count("the number of tetrahedra");
  const auto per = in.integer_or("the number of nodes per tetrahedron", 4);
  if (per == 10) in.fail("expected 4 nodes per tetrahedron, found 10 (second-order tetrahedra are not supported)");
  if (per != 4) in.fail("expected 4 nodes per tetrahedron, found " + std::to_string(per));
  const auto attributes = in.integer_or("the number of attributes", 0);
  if (attributes < 0 || attributes > 1000)
    in.fail("expected 0 to 1000 attributes, found " + std::to_string(attributes));
  in.end("the .ele header");
  TetgenElements elements;
  elements.connectivity.reserve(in.reserve(count, 10) * 4);
  elements.cell_data = named_columns(in.comments(), tetgen::kCellArray, attributes, in.reserve(count, 10));
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("tetrahedron", i, count);
    const auto index = in.integer("a tetrahedron index");
    for (int k = 0; k < 4; ++k) elements.connectivity.push_back(node_ref(in, nodes, "tetrahedron", index));
    read_columns(in, elements.cell_data);
    if (!in.at_end()) in.end("tetrahedron " + std::to_string(index));
  }
  return elements;
}

TetgenFaces parse_tetgen_faces(std::string_view text, const std::filesystem::path& name, const TetgenNodes& nodes) {
  DataLines in(name, text);
  in.need("the .face header: faces markers");
  const auto count = in.count("the number of faces");
  const auto markers = in.integer_or("the number of boundary markers (0 or 1)", 0);
  if (markers != 0 && markers != 1) in.fail("expected 0 or 1 boundary markers, found " + std::to_string(markers));
  in.end("the .face header");
  TetgenFaces faces;
  faces.connectivity.reserve(in.reserve(count, 8) * 3);
  std::vector<std::int64_t> marker_of;
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("face", i, count);
    const auto index = in.integer("a face index");
    for (int k = 0; k < 3; ++k) faces.connectivity.push_back(node_ref(in, nodes, "face", index));
    marker_of.push_back(markers ? in.integer("a boundary marker") : 0);
    while (!in.at_end()) (void)in.integer("an adjacent tetrahedron (or the end of the line)");  // tetgen -nn
  }
  // Marker m names from `# basinmesh face tag m name`, in their order; other markers after, ascending.
  std::map<std::int64_t, std::int32_t> tag_of;
  for (auto line : in.comments()) {
    if (!line.starts_with(tetgen::kFaceTag)) continue;
    line.remove_prefix(tetgen::kFaceTag.size());
    const auto space = line.find(' ');
    const auto m = to_integer(line.substr(0, space));
    if (!m || *m <= 0 || space == std::string_view::npos || tag_of.count(*m)) continue;
    tag_of[*m] = static_cast<std::int32_t>(faces.names.size());
    faces.names.emplace_back(line.substr(space + 1));
  }
  for (auto m : std::set<std::int64_t>(marker_of.begin(), marker_of.end()))
    if (m != 0 && !tag_of.count(m)) {
      tag_of[m] = static_cast<std::int32_t>(faces.names.size());
      faces.names.push_back("marker_" + std::to_string(m));
    }
  faces.tag.reserve(marker_of.size());
  for (auto m : marker_of) faces.tag.push_back(m == 0 ? -1 : tag_of[m]);
  faces.marker = std::move(marker_of);
  return faces;
}

VolumeMesh read_tetgen(const std::filesystem::path& path, bool faces) {
  const auto stem = tetgen_stem(path);
  const auto node_path = tetgen_file(stem, ".node"), ele_path = tetgen_file(stem, ".ele"),
             face_path = tetgen_file(stem, ".face");
  auto nodes = parse_tetgen_nodes(MappedFile(node_path).text(), node_path);
  auto elements = parse_tetgen_elements(MappedFile(ele_path).text(), ele_path, nodes);
  std::optional<TetgenFaces> f;
  if (faces && std::filesystem::exists(face_path))
    f = parse_tetgen_faces(MappedFile(face_path).text(), face_path, nodes);
  VolumeMesh mesh;
  mesh.points = std::move(nodes.points);
  const auto tets = elements.connectivity.size() / 4;
  mesh.cell_types.assign(tets, static_cast<std::uint8_t>(CellType::tetra));
  mesh.offsets.resize(tets + 1);
  for (std::size_t c = 0; c <= tets; ++c) mesh.offsets[c] = static_cast<MeshIndex>(4 * c);
  mesh.connectivity = std::move(elements.connectivity);
  mesh.point_data = std::move(nodes.point_data);
  mesh.cell_data = std::move(elements.cell_data);
  if (f) {
    mesh.face_connectivity = std::move(f->connectivity);
    mesh.face_offsets.resize(f->tag.size() + 1);
    for (std::size_t i = 0; i <= f->tag.size(); ++i) mesh.face_offsets[i] = static_cast<MeshIndex>(3 * i);
    mesh.face_tag = std::move(f->tag);
    mesh.face_tag_names = std::move(f->names);
  }
  return mesh;
}

Identification identify_tetgen(const std::filesystem::path& path, std::string_view head) {
  const auto ext = lower_extension(path);
  if (ext != ".node" && ext != ".ele") return Identification::no;
  // The first number line: the header, all integers (.node: count 3 ...; .ele: count 4 ...).
  std::size_t pos = 0;
  while (pos < head.size()) {
    auto end = head.find('\n', pos);
    if (end == std::string_view::npos) end = head.size();
    auto line = head.substr(pos, end - pos);
    pos = end + 1;
    line = line.substr(0, line.find('#'));
    std::vector<std::int64_t> values;
    std::size_t i = 0;
    bool numbers = true;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      const auto start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (i == start) break;
      const auto v = to_integer(line.substr(start, i - start));
      if (!v) numbers = false;
      values.push_back(v.value_or(0));
    }
    if (values.empty()) continue;
    const bool header =
        numbers && values.size() >= 1 && values[0] >= 0 && (values.size() < 2 || values[1] == (ext == ".node" ? 3 : 4));
    if (!header) return Identification::unknown;  // a TetGen name, but not TetGen's numbers: let the reader say why
    const auto other = tetgen_file(tetgen_stem(path), ext == ".node" ? ".ele" : ".node");
    return std::filesystem::exists(other) ? Identification::yes : Identification::unknown;
  }
  return Identification::unknown;
}

}  // namespace basinmesh
