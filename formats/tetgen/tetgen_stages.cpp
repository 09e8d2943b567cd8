// The TetGen stages: readers.tetgen, writers.tetgen (.node/.ele/.face) and
// writers.tetgen_plc (.poly/.smesh for `tetgen -p`).
#include "tetgen.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

#include <stdexcept>
#include <string>

namespace basinmesh {

class TetgenReader final : public FileReader {
 public:
  static StageDescriptor describe();

 protected:
  std::string read(RunContext& ctx, const std::filesystem::path& path) override;
  [[nodiscard]] std::string shown_path(const std::filesystem::path& path) const override;
};

class TetgenWriter final : public FileWriter {
 public:
  static StageDescriptor describe();

 protected:
  std::string write(RunContext& ctx, const std::filesystem::path& path) override;
  [[nodiscard]] std::string shown_path(const std::filesystem::path& path) const override;
};

class TetgenPlcWriter final : public FileWriter {
 public:
  static StageDescriptor describe();
  void configure(const Params& params, ConfigureContext& ctx) override;

 protected:
  std::string write(RunContext& ctx, const std::filesystem::path& path) override;
};

namespace {
// The three files of a mesh: "<stem>.{node,ele,face}".
std::string mesh_files(const std::filesystem::path& path) { return tetgen_stem(path).string() + ".{node,ele,face}"; }
}  // namespace

std::string TetgenReader::shown_path(const std::filesystem::path& path) const { return mesh_files(path); }
std::string TetgenWriter::shown_path(const std::filesystem::path& path) const { return mesh_files(path); }

StageDescriptor TetgenReader::describe() {
  return descriptor(
             "readers.tetgen", "A TetGen tetrahedral mesh (.node, .ele and .face)",
             "Reads <stem>.node and <stem>.ele, and <stem>.face when it exists (boundary markers become face tags, "
             "named by `# basinmesh face tag` comments or marker_<m>). Node and tetrahedron attributes become "
             "point and cell arrays (names from `# basinmesh` comments, else attribute_<k>); node boundary markers "
             "the point array boundary_marker. Indices count from the .node file's first index, as TetGen does. "
             "TetGen files carry no units or CRS.",
             "the .ele or .node file", {"TetGen mesh", {".ele", ".node"}, identify_tetgen},
             "the other one, and the .face, sit beside it")
      .output<VolumeMesh>("mesh", "the tetrahedra, in file order")
      .param<bool>("faces", true, "read <stem>.face when it exists");
}

std::string TetgenReader::read(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = read_tetgen(path, ctx.params().boolean("faces"));
  auto summary = std::to_string(mesh.point_count()) + " points, " + std::to_string(mesh.cell_count()) +
                 " tetrahedra, " + std::to_string(mesh.face_tag.size()) + " faces, " +
                 std::to_string(mesh.point_data.size()) + " point and " + std::to_string(mesh.cell_data.size()) +
                 " cell arrays";
  ctx.out("mesh", std::move(mesh));
  return summary;
}

StageDescriptor TetgenWriter::describe() {
  return descriptor(
             "writers.tetgen", "A tetrahedral mesh as TetGen .node, .ele and .face files",
             "Writes <stem>.node, <stem>.ele and <stem>.face (1-based; `tetgen -r <stem>` reads them back). Point "
             "and cell arrays become node and tetrahedron attributes, triangular tagged faces the .face file with "
             "boundary marker = tag + 1 (0 untagged); names go in `# basinmesh` comment lines. A mesh with other "
             "cells or quadrangle faces is refused unless tets_only is set.",
             "<stem>.ele or .node (and the other two of .node, .ele, .face)",
             {"TetGen mesh", {".ele", ".node"}, nullptr})
      .input<VolumeMesh>("mesh", "the tetrahedral mesh to write")
      .param<bool>("tets_only", false, "write only the tetrahedra and triangles, skipping other cells and faces");
}

std::string TetgenWriter::write(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = ctx.in<VolumeMesh>("mesh");
  TetgenWriteOptions options;
  options.tets_only = ctx.params().boolean("tets_only");
  const auto summary = write_tetgen(*mesh, path, options);
  if (summary.skipped_cells + summary.skipped_faces > 0)
    ctx.warn("tets_only: skipped " + std::to_string(summary.skipped_cells) + " cells that are not tetrahedra and " +
             std::to_string(summary.skipped_faces) + " faces that are not triangles");
  return std::to_string(mesh->point_count()) + " points, " + std::to_string(summary.tetrahedra) + " tetrahedra, " +
         std::to_string(summary.faces) + " faces, " + std::to_string(summary.bytes) + " bytes";
}

StageDescriptor TetgenPlcWriter::describe() {
  return descriptor(
             "writers.tetgen_plc", "A closed surface as TetGen .poly or .smesh, for tetgen -p",
             "The tagged faces of a mesh (its cells are ignored) as a piecewise linear complex: only the points "
             "the faces use (ascending mesh index), one facet per face with boundary marker = tag + 1, the holes "
             "and regions given here. The extension picks .poly or .smesh. The tetgen executable then runs as a "
             "separate process (it is AGPL and never linked).",
             "the .poly or .smesh file", {"TetGen PLC", {".poly", ".smesh"}, nullptr})
      .input<VolumeMesh>("mesh", "the closed surface, as tagged faces")
      .param<bool>("split_quads", false, "cut each quadrangle into two triangles along its 0-2 diagonal")
      .param<std::vector<double>>("holes", {}, "x y z of a point inside each volume hole, three numbers per hole")
      .param<std::vector<double>>("regions", {},
                                  "x y z attribute max_volume per region (max_volume -1 for none), five numbers each");
}

void TetgenPlcWriter::configure(const Params& params, ConfigureContext& ctx) {
  if (params.reals("holes").size() % 3 != 0)
    ctx.error("holes",
              "holes take three numbers (x y z) per hole, got " + std::to_string(params.reals("holes").size()));
  if (params.reals("regions").size() % 5 != 0)
    ctx.error("regions", "regions take five numbers (x y z attribute max_volume) per region, got " +
                             std::to_string(params.reals("regions").size()));
}

std::string TetgenPlcWriter::write(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = ctx.in<VolumeMesh>("mesh");
  TetgenPlcOptions options;
  options.split_quads = ctx.params().boolean("split_quads");
  const auto& holes = ctx.params().reals("holes");
  for (std::size_t i = 0; i + 2 < holes.size(); i += 3) options.holes.push_back({holes[i], holes[i + 1], holes[i + 2]});
  const auto& regions = ctx.params().reals("regions");
  for (std::size_t i = 0; i + 4 < regions.size(); i += 5)
    options.regions.push_back({{regions[i], regions[i + 1], regions[i + 2]}, regions[i + 3], regions[i + 4]});
  const auto summary = write_tetgen_plc(*mesh, path, options);
  return std::to_string(summary.points) + " points, " + std::to_string(summary.facets) + " facets, " +
         std::to_string(options.holes.size()) + " holes, " + std::to_string(options.regions.size()) + " regions";
}

}  // namespace basinmesh

BASINMESH_PLUGIN(tetgen, "1.0", basinmesh::TetgenReader, basinmesh::TetgenWriter, basinmesh::TetgenPlcWriter)
