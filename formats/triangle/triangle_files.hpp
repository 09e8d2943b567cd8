#pragma once
// Jonathan Shewchuk's Triangle files (https://www.cs.cmu.edu/~quake/triangle.html):
// a planar straight-line graph as .poly (vertices, segments with boundary
// markers, holes), its vertices as .node, a triangulation as .ele. Triangle
// itself is never linked: these are the text files its executable reads and
// writes. TetGen's files are their 3D sibling, and both share the node and
// element lists of formats/tetgen. formats/triangle/README.md says what goes where.
#include <basinmesh/data/triangle_mesh_2d.hpp>
#include <basinmesh/stage_descriptor.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace basinmesh {

// "square.poly", "square.node", "square.ele" -> "square"; any other name is the stem itself.
[[nodiscard]] std::filesystem::path triangle_stem(const std::filesystem::path& path);

// ----------------------------------------------------------------------------------------- writing
struct TriangleWriteSummary {
  std::size_t points = 0, segments = 0, holes = 0, triangles = 0;
  std::uint64_t bytes = 0;
  std::vector<std::filesystem::path> files;  // as written: .node, .poly, and .ele when there are triangles
  bool removed_stale_ele = false;            // an .ele of the same stem was there, from an earlier mesh
};

// Writes stem.node (the points, point arrays as attributes), stem.poly (vertex count 0: "they are in
// the .node"; the segments with their labels as boundary markers; the holes) and, when the mesh has
// triangles, stem.ele (cell arrays as attributes), numbered from 1, coordinates in shortest round-trip
// form. Array names go in `# basinmesh` comment lines that Triangle skips. An inconsistent mesh throws
// std::invalid_argument before anything is written; each file goes to a temporary first, none is
// left behind on failure. Without triangles, an .ele of the same stem is removed: it would be read
// with the new files.
TriangleWriteSummary write_triangle(const TriangleMesh2D& mesh, const std::filesystem::path& path);

// ----------------------------------------------------------------------------------------- reading
// The files parsed one by one (`name` is only for messages).
struct TriangleVertices {
  std::vector<double> points;          // x y per vertex
  std::int64_t first_index = 1;        // the first vertex's number (0 or 1): the others follow it
  std::vector<NamedArray> point_data;  // the attributes, then `boundary_marker` when the file has markers
  bool from_poly = false;              // listed in the .poly, not in a .node (messages say which)
};
TriangleVertices parse_triangle_nodes(std::string_view text, const std::filesystem::path& name);

struct TrianglePoly {
  TriangleVertices vertices;                 // the .poly's own, or the .node's
  std::vector<std::int32_t> segments;        // 2 vertex indices per segment
  std::vector<std::int32_t> segment_labels;  // per segment: its boundary marker (0 without markers)
  std::vector<double> holes;                 // x y per hole
  std::size_t regions = 0;                   // regional attributes and area constraints: read and checked, not kept
};
// `node_file` gives the vertices when the .poly lists none (its vertex count is 0): those of stem.node.
TrianglePoly parse_triangle_poly(std::string_view text, const std::filesystem::path& name,
                                 const std::function<TriangleVertices()>& node_file);

struct TriangleElements {
  std::vector<std::int32_t> triangles;  // 3 vertex indices per triangle, in the file's order
  std::vector<NamedArray> cell_data;    // the attributes
};
TriangleElements parse_triangle_elements(std::string_view text, const std::filesystem::path& name,
                                         const TriangleVertices& vertices);

struct TriangleRead {
  TriangleMesh2D mesh;
  std::size_t regions = 0;  // regional attributes and area constraints in the .poly, not kept
};

// By the extension of `path` (the stem alone means its .poly): a .poly gives its graph (vertices from
// stem.node when it lists none) and, when `triangles` and stem.ele exists, the triangles; a .node its
// points only; an .ele the points of stem.node and the triangles.
TriangleRead read_triangle(const std::filesystem::path& path, bool triangles = true);

Identification identify_triangle(const std::filesystem::path& path, std::string_view head);

}  // namespace basinmesh
