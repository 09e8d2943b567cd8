// readers.poly core: Triangle .poly/.node/.ele -> TriangleMesh2D.
#include "mapped_file.hpp"
#include "tetgen.hpp"
#include "tetgen_lists.hpp"
#include "triangle_files.hpp"

#include <basinmesh/strings.hpp>

#include <data_lines.hpp>

#include <limits>
#include <string>

namespace basinmesh {
namespace {

constexpr std::string_view kVertexFields = "vertices dimension attributes markers";
constexpr tetgen::NodeWords kNodeFile{"the .node header", kVertexFields, "the number of vertices",
                                      "vertex",           "vertices",    "the .node file"};
constexpr tetgen::NodeWords kPolyFile{"the .poly header", kVertexFields, "the number of vertices",
                                      "vertex",           "vertices",    "the .poly file"};
constexpr tetgen::ElementWords kTriangles{"the .ele header", "triangles nodes-per-triangle attributes", "triangle",
                                          "triangles"};

TriangleVertices vertices_of(tetgen::NodeList list, bool from_poly) {
  return {std::move(list.coordinates), list.first_index, std::move(list.point_data), from_poly};
}

tetgen::NodeNumbers numbers_of(const TriangleVertices& vertices) {
  return {vertices.first_index, static_cast<std::int64_t>(vertices.points.size() / 2),
          vertices.from_poly ? &kPolyFile : &kNodeFile};
}

std::int32_t boundary_marker(DataLines& in) {
  const auto marker = in.integer("a boundary marker");
  if (marker < std::numeric_limits<std::int32_t>::min() || marker > std::numeric_limits<std::int32_t>::max())
    in.fail("expected a boundary marker of 32 bits, found " + std::to_string(marker));
  return static_cast<std::int32_t>(marker);
}

void read_segments(DataLines& in, TrianglePoly& poly) {
  in.need("the segment header: segments markers");
  const auto count = in.count("the number of segments");
  const auto markers = in.integer_or("the number of boundary markers (0 or 1)", 0);
  if (markers != 0 && markers != 1) in.fail("expected 0 or 1 boundary markers, found " + std::to_string(markers));
  in.end("the segment header");
  const auto vertices = numbers_of(poly.vertices);
  poly.segments.reserve(in.reserve(count, 6) * 2);  // the shortest line: "1 1 2\n"
  poly.segment_labels.reserve(in.reserve(count, 6));
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("segment", i, count);
    const auto number = in.integer("a segment index");
    for (int k = 0; k < 2; ++k) poly.segments.push_back(tetgen::node_index(in, vertices, "segment", number));
    poly.segment_labels.push_back(markers ? boundary_marker(in) : 0);
    if (!in.at_end()) in.end("segment " + std::to_string(number));
  }
}

void read_holes(DataLines& in, TrianglePoly& poly) {
  in.need("the number of holes");
  const auto count = in.count("the number of holes");
  in.end("the number of holes");
  poly.holes.reserve(in.reserve(count, 6) * 2);  // the shortest line: "1 0 0\n"
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("hole", i, count);
    const auto number = in.integer("a hole index");
    for (int k = 0; k < 2; ++k) poly.holes.push_back(in.finite("a finite coordinate"));
    if (!in.at_end()) in.end("hole " + std::to_string(number));
  }
}

// Optional: a .poly may end after its holes. Checked like the rest, but TriangleMesh2D has no place for them.
void read_regions(DataLines& in, TrianglePoly& poly) {
  if (!in.next()) return;
  const auto count = in.count("the number of regional attributes and area constraints");
  in.end("the number of regional attributes and area constraints");
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry("region", i, count);
    const auto number = in.integer("a region index");
    for (int k = 0; k < 2; ++k) (void)in.finite("a finite coordinate");
    (void)in.real("a regional attribute");
    (void)in.real("a maximum area");
    if (!in.at_end()) in.end("region " + std::to_string(number));
  }
  poly.regions = static_cast<std::size_t>(count);
}

}  // namespace

std::filesystem::path triangle_stem(const std::filesystem::path& path) {
  const auto ext = lower_extension(path);
  if (ext == ".poly" || ext == ".node" || ext == ".ele") return std::filesystem::path(path).replace_extension();
  return path;
}

TriangleVertices parse_triangle_nodes(std::string_view text, const std::filesystem::path& name) {
  DataLines in(name, text);
  return vertices_of(tetgen::read_node_list(in, 2, kNodeFile), false);
}

TrianglePoly parse_triangle_poly(std::string_view text, const std::filesystem::path& name,
                                 const std::function<TriangleVertices()>& node_file) {
  DataLines in(name, text);
  TrianglePoly poly;
  auto own = tetgen::read_node_list(in, 2, kPolyFile);
  // Vertex count 0 says "they are in the .node file" (Triangle's rule); the header's other fields then say nothing.
  poly.vertices = own.coordinates.empty() ? node_file() : vertices_of(std::move(own), true);
  read_segments(in, poly);
  read_holes(in, poly);
  read_regions(in, poly);
  return poly;
}

TriangleElements parse_triangle_elements(std::string_view text, const std::filesystem::path& name,
                                         const TriangleVertices& vertices) {
  DataLines in(name, text);
  auto list = tetgen::read_element_list(in, 3, 6, kTriangles, numbers_of(vertices));
  return {std::move(list.connectivity), std::move(list.cell_data)};
}

TriangleRead read_triangle(const std::filesystem::path& path, bool triangles) {
  const auto ext = lower_extension(path);
  const auto stem = triangle_stem(path);
  const auto node_path = tetgen_file(stem, ".node"), poly_path = tetgen_file(stem, ".poly"),
             ele_path = tetgen_file(stem, ".ele");
  const auto read_nodes = [&] { return parse_triangle_nodes(MappedFile(node_path).text(), node_path); };
  TriangleRead read;
  auto& mesh = read.mesh;
  TriangleVertices vertices;
  if (ext == ".node" || ext == ".ele") {
    vertices = read_nodes();
  } else {
    auto poly = parse_triangle_poly(MappedFile(poly_path).text(), poly_path, read_nodes);
    vertices = std::move(poly.vertices);
    mesh.segments = std::move(poly.segments);
    mesh.segment_labels = std::move(poly.segment_labels);
    mesh.holes = std::move(poly.holes);
    read.regions = poly.regions;
  }
  if (ext == ".ele" || (ext != ".node" && triangles && std::filesystem::exists(ele_path))) {
    auto elements = parse_triangle_elements(MappedFile(ele_path).text(), ele_path, vertices);
    mesh.triangles = std::move(elements.triangles);
    mesh.cell_data = std::move(elements.cell_data);
  }
  mesh.points = std::move(vertices.points);
  mesh.point_data = std::move(vertices.point_data);
  return read;
}

Identification identify_triangle(const std::filesystem::path& path, std::string_view head) {
  const auto ext = lower_extension(path);
  if (ext != ".poly" && ext != ".node" && ext != ".ele") return Identification::no;
  // .node and .ele are TetGen's names too, and readers.tetgen came first: those are ours only when their
  // header says so. A .poly is no other reader's: whatever it holds, the reader says why it is wrong.
  const auto doubt = ext == ".poly" ? Identification::unknown : Identification::no;
  // The header line: a count, then the dimension (.poly, .node) or the nodes per triangle (.ele).
  DataLines in(path, head);
  if (!in.next()) return doubt;
  const auto count = to_integer(in.token());
  const auto second = to_integer(in.token());
  if (!count || *count < 0 || !second) return doubt;
  const bool ours = ext == ".ele" ? *second == 3 || *second == 6 : *second == 2;  // 6: the reader refuses by name
  return ours ? Identification::yes : doubt;
}

}  // namespace basinmesh
