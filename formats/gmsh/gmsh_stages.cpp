// The Gmsh stages: readers.msh and writers.msh (MSH 4.1, ASCII or binary).
#include "msh.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

#include <string>

namespace basinmesh {
StageDescriptor msh_reader_descriptor() {
  return FileReader::descriptor(
             "readers.msh", "A Gmsh MSH 4.1 (ASCII or binary) volume mesh",
             "Tetrahedra, hexahedra, prisms and pyramids become cells (node order turned into VTK's), triangles "
             "and quadrangles tagged faces named after their surface physical groups. Volume physical groups named "
             "layer_<value> give the cell array `layer`; other volume groups the cell array `physical`. $NodeData "
             "and $ElementData (first time step) become point and cell arrays. Points and lines are skipped and "
             "counted. MSH carries no units or CRS.",
             "the .msh file", {"Gmsh MSH 4.1", {".msh"}, identify_msh})
      .output<VolumeMesh>("mesh", "the mesh, cells and faces in element-tag order, points in node-tag order");
}

std::string msh_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  MshReadNotes notes;
  auto mesh = read_msh(path, &notes);
  for (const auto& m : notes.messages) ctx.warn(m);
  std::string message = std::to_string(mesh.point_count()) + " points, " + std::to_string(mesh.cell_count()) +
                        " cells (" + mesh.cell_counts().describe("prisms") + "), " +
                        std::to_string(mesh.face_tag.size()) + " faces in " +
                        std::to_string(mesh.face_tag_names.size()) + " surface groups";
  if (notes.skipped_points + notes.skipped_lines > 0)
    message += "; skipped " + std::to_string(notes.skipped_points) + " point and " +
               std::to_string(notes.skipped_lines) + " line elements";
  ctx.out("mesh", std::move(mesh));
  return message;
}

StageDescriptor msh_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.msh", "A volume mesh as Gmsh MSH 4.1 (ASCII or binary), for Gmsh and meshio",
             "One volume entity and physical group per value of the cell array `layer` (named layer_<value>; "
             "one group `volume` without it), the tagged faces as triangles and quadrangles in one surface "
             "entity and physical group per face tag name. Node order is Gmsh's (prisms reordered). Other point "
             "and cell arrays go to $NodeData and $ElementData. ASCII numbers are written in their shortest "
             "exact form; binary MSH (`binary: true`) holds them as "
             "little-endian 8-byte doubles and integers, with $PhysicalNames and the section markers as text.",
             "the .msh file", {"Gmsh MSH 4.1", {".msh"}, nullptr})
      .input<VolumeMesh>("mesh", "the volume mesh to write")
      .param<bool>("data", true, "write point and cell arrays as $NodeData / $ElementData")
      .param<bool>("binary", false, "write binary MSH 4.1 instead of ASCII");
}

std::string msh_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = ctx.in<VolumeMesh>("mesh");
  MshWriteOptions options;
  options.data = ctx.params().boolean("data");
  options.binary = ctx.params().boolean("binary");
  options.threads = ctx.threads();
  const auto summary = write_msh(*mesh, path, options);
  return std::to_string(mesh->point_count()) + " nodes, " + std::to_string(mesh->cell_count()) + " cells (" +
         mesh->cell_counts().describe("prisms") + ") in " + std::to_string(summary.volume_entities) +
         " volume entities, " + std::to_string(mesh->face_tag.size()) + " faces in " +
         std::to_string(summary.surface_entities) + " surface entities, " + std::to_string(summary.physical_groups) +
         " physical groups, " + std::to_string(summary.bytes) + " bytes" + (options.binary ? ", binary" : "");
}

using MshReader = ReaderOf<msh_reader_descriptor, msh_reader_read>;
using MshWriter = WriterOf<msh_writer_descriptor, msh_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(gmsh, "1.0", basinmesh::MshReader, basinmesh::MshWriter)
