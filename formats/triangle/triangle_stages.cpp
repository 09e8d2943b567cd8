// The Triangle stages: readers.poly and writers.poly (Triangle's .poly, .node and .ele files).
#include "triangle_files.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

#include <string>

namespace basinmesh {

StageDescriptor poly_reader_descriptor() {
  return FileReader::descriptor(
             "readers.poly", "A Triangle planar straight-line graph or mesh (.poly, .node, .ele)",
             "A .poly gives its vertices (or those of <stem>.node when it lists none), its segments (boundary "
             "markers become segment_labels, 0 without) and its holes, and the triangles of <stem>.ele when that "
             "exists; a .node gives the points only; an .ele the points of <stem>.node and the triangles. Vertex "
             "attributes become point arrays and triangle attributes cell arrays (names from `# basinmesh` "
             "comments, else attribute_<k>), vertex boundary markers the point array boundary_marker. Vertices "
             "count from the first one's number (0 or 1), as Triangle does. Regional attributes and area "
             "constraints are checked but not kept. Triangle files carry no units or CRS.",
             "the .poly, .node or .ele file", {"Triangle PSLG or mesh", {".poly", ".node", ".ele"}, identify_triangle},
             "the .node and .ele of the same stem sit beside it")
      .output<TriangleMesh2D>("graph", "points, segments with their labels, hole seeds, and the triangles if any")
      .param<bool>("triangles", true, "with a .poly, read <stem>.ele too when it exists");
}

std::string poly_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  auto read = read_triangle(path, ctx.params().boolean("triangles"));
  if (read.regions > 0)
    ctx.warn(std::to_string(read.regions) +
             " regional attributes and area constraints were not kept: a TriangleMesh2D has no place for them");
  const auto& mesh = read.mesh;
  auto summary = std::to_string(mesh.point_count()) + " points, " + std::to_string(mesh.segment_count()) +
                 " segments, " + std::to_string(mesh.holes.size() / 2) + " holes, " +
                 std::to_string(mesh.triangle_count()) + " triangles, " + std::to_string(mesh.point_data.size()) +
                 " point and " + std::to_string(mesh.cell_data.size()) + " cell arrays";
  ctx.out("graph", std::move(read.mesh));
  return summary;
}

// writers.poly's description, kept apart from the descriptor for its length.
constexpr const char* kPolyWriterDoc =
    "Writes <stem>.node (the points, point arrays as attributes), <stem>.poly (vertex count 0: they are in the "
    ".node; the segments with segment_labels as boundary markers; the holes) and, when the mesh has triangles, "
    "<stem>.ele (cell arrays as attributes), numbered from 1, coordinates in shortest round-trip form, names in "
    "`# basinmesh` comment lines; `triangle -p <stem>.poly` triangulates the graph. Without triangles, an .ele of "
    "the same stem is removed: it would be read with the new files.";

StageDescriptor poly_writer_descriptor() {
  return FileWriter::descriptor("writers.poly", "A planar graph or mesh as Triangle .node, .poly and .ele files",
                                kPolyWriterDoc, "<stem>.poly (and the .node and .ele beside it)",
                                {"Triangle PSLG", {".poly"}, nullptr})
      .input<TriangleMesh2D>("mesh", "the points, segments, holes and triangles to write");
}

std::string poly_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  const auto mesh = ctx.in<TriangleMesh2D>("mesh");
  const auto summary = write_triangle(*mesh, path);
  if (summary.removed_stale_ele)
    ctx.info("removed " + triangle_stem(path).string() + ".ele, an earlier mesh's: this one has no triangles");
  return std::to_string(summary.points) + " points, " + std::to_string(summary.segments) + " segments, " +
         std::to_string(summary.holes) + " holes, " + std::to_string(summary.triangles) + " triangles, " +
         std::to_string(summary.bytes) + " bytes";
}

using PolyReader = ReaderOf<poly_reader_descriptor, poly_reader_read>;
using PolyWriter = WriterOf<poly_writer_descriptor, poly_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(triangle, "1.0", basinmesh::PolyReader, basinmesh::PolyWriter)
