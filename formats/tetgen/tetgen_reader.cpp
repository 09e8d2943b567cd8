// readers.tetgen core: TetGen .node/.ele/.face -> VolumeMesh.
#include "mapped_file.hpp"
#include "tetgen.hpp"
#include "tetgen_files.hpp"
#include "tetgen_lists.hpp"

#include <basinmesh/strings.hpp>

#include <data_lines.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

namespace basinmesh {
namespace {

constexpr tetgen::NodeWords kNodeWords{
    "the .node header", "points dimension attributes markers", "the number of points", "node", "nodes",
    "the .node file"};
constexpr tetgen::ElementWords kTetrahedronWords{"the .ele header", "tetrahedra nodes-per-tetrahedron attributes",
                                                 "tetrahedron", "tetrahedra"};

tetgen::NodeNumbers numbers_of(const TetgenNodes& nodes) {
  return {nodes.first_index, static_cast<std::int64_t>(nodes.points.size() / 3), &kNodeWords};
}

}  // namespace

TetgenNodes parse_tetgen_nodes(std::string_view text, const std::filesystem::path& name) {
  DataLines in(name, text);
  auto list = tetgen::read_node_list(in, 3, kNodeWords);
  return {std::move(list.coordinates), list.first_index, std::move(list.point_data)};
}

TetgenElements parse_tetgen_elements(std::string_view text, const std::filesystem::path& name,
                                     const TetgenNodes& nodes) {
  DataLines in(name, text);
  auto list = tetgen::read_element_list(in, 4, 10, kTetrahedronWords, numbers_of(nodes));
  return {std::move(list.connectivity), std::move(list.cell_data)};
}

TetgenFaces parse_tetgen_faces(std::string_view text, const std::filesystem::path& name, const TetgenNodes& nodes) {
  DataLines in(name, text);
  in.need("the .face header: faces markers");
  const auto count = in.count("the number of faces");
  const auto markers = in.integer_or("the number of boundary markers (0 or 1)", 0);
  if (markers != 0 && markers != 1) in.fail("expected 0 or 1 boundary markers, found " + std::to_string(markers));
  in.end("the .face header");
  const auto numbers = numbers_of(nodes);
  TetgenFaces faces;
  faces.connectivity.reserve(in.reserve(count, 8) * 3);
  std::vector<std::int64_t> marker_of;
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("face", i, count);
    const auto index = in.integer("a face index");
    for (int k = 0; k < 3; ++k) faces.connectivity.push_back(tetgen::node_index(in, numbers, "face", index));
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
