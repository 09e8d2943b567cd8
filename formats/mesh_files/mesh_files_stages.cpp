// Mesh files from other tools: readers.vtu and readers.vtp (VTK XML and legacy
// files), readers.surface and writers.surface (OBJ, OFF, PLY, STL).
#include "surface_files.hpp"
#include "vtk_readers.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

#include <string>

namespace basinmesh {

namespace {
std::string crs_text(const CoordinateSystem& crs) {
  return "CRS '" + crs.name + "', units " + crs.axis_units[0] + " " + crs.axis_units[1] + " " + crs.axis_units[2] +
         (crs.z_was_depth ? ", z was depth" : "");
}
}  // namespace

StageDescriptor vtu_reader_descriptor() {
  return FileReader::descriptor(
             "readers.vtu", "A volume mesh from VTK: XML UnstructuredGrid (.vtu) or legacy .vtk",
             "Tetrahedra, hexahedra, wedges and pyramids with every numeric point and cell array (the writer's "
             "cell_type copy left out), the CRS and face_tag_names from field data, and the tagged faces from the "
             "companion named by `faces_file` (<stem>_faces.vtp, as writers.vtu writes it). Other cell types are "
             "an error unless skip_other_cells is set.",
             "the .vtu or legacy .vtk file", {"VTK UnstructuredGrid", {".vtu", ".vtk"}, identify_vtu})
      .output<VolumeMesh>("mesh", "the volume mesh")
      .param<bool>("faces", true, "read the tagged faces from the companion .vtp")
      .param<bool>("skip_other_cells", false, "drop cells that are not tetra, hexahedron, wedge or pyramid");
}

std::string vtu_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  VtuReadOptions options;
  options.faces = ctx.params().boolean("faces");
  options.skip_other_cells = ctx.params().boolean("skip_other_cells");
  VtkReadNotes notes;
  auto mesh = read_vtu(path, options, &notes);
  for (const auto& m : notes.messages) ctx.warn(m);
  auto summary = std::to_string(mesh.point_count()) + " points, " + std::to_string(mesh.cell_count()) + " cells, " +
                 std::to_string(mesh.face_tag.size()) + " tagged faces, " + std::to_string(mesh.point_data.size()) +
                 " point and " + std::to_string(mesh.cell_data.size()) + " cell arrays; " + crs_text(mesh.crs);
  ctx.out("mesh", std::move(mesh));
  return summary;
}

StageDescriptor vtp_reader_descriptor() {
  return FileReader::descriptor(
             "readers.vtp", "A basin model from VTK PolyData (.vtp or legacy .vtk)",
             "Reads back what writers.vtp writes: triangles split into surfaces by the `surface` cell array "
             "(names from the field data surface_names), roles from `role`, parts from `part`, border tags from "
             "the lines' `border_tag`, vertex arrays from the point arrays (where not NaN), CRS from field data. A "
             "polydata without a `surface` array is one horizon.",
             "the .vtp or legacy .vtk file", {"VTK PolyData", {".vtp", ".vtk"}, identify_vtp})
      .output<BasinModel>("model", "the model: horizons, faults and boundaries in file order");
}

std::string vtp_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  VtkReadNotes notes;
  auto model = read_vtp(path, &notes);
  for (const auto& m : notes.messages) ctx.warn(m);
  std::size_t triangles = 0;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model.surfaces(role)) triangles += s.mesh.n_faces();
  auto summary = std::to_string(model.horizons.size()) + " horizons, " + std::to_string(model.faults.size()) +
                 " faults, " + std::to_string(model.boundaries.size()) + " boundaries, " + std::to_string(triangles) +
                 " triangles; " + crs_text(model.crs);
  ctx.out("model", std::move(model));
  return summary;
}

StageDescriptor surface_reader_descriptor() {
  return FileReader::descriptor(
             "readers.surface", "A triangle surface (OBJ, OFF, PLY, STL) as a one-horizon model",
             "Read through OpenMesh's IO; for OBJ, ASCII OFF and ASCII PLY the coordinates are then taken exactly "
             "from the text (OpenMesh parses them as 32-bit floats). STL and binary files keep single precision. "
             "These formats carry no units or CRS: the model keeps the defaults, nothing is converted.",
             "the .obj, .off, .ply or .stl file",
             {"Triangle surface (OBJ/OFF/PLY/STL)", {".obj", ".off", ".ply", ".stl"}, identify_surface})
      .output<BasinModel>("model", "a model with one horizon named after the file");
}

std::string surface_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  SurfaceReadNotes notes;
  auto model = read_surface(path, &notes);
  for (const auto& m : notes.messages) ctx.warn(m);
  const auto& mesh = model.horizons.front().mesh;
  auto summary = std::to_string(mesh.n_vertices()) + " vertices, " + std::to_string(mesh.n_faces()) + " triangles" +
                 (notes.exact ? ", coordinates exact from the text" : ", single-precision coordinates") +
                 "; no units in the file (defaults kept)";
  ctx.out("model", std::move(model));
  return summary;
}

StageDescriptor surface_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.surface", "One surface of a model as OBJ, OFF, PLY or STL",
             "OBJ, OFF and ASCII PLY (double properties) with every coordinate in its shortest exact form; STL as "
             "binary float32, which rounds coordinates (the count is reported). The extension picks the format.",
             "the .obj, .off, .ply or .stl file",
             {"Triangle surface (OBJ/OFF/PLY/STL)", {".obj", ".off", ".ply", ".stl"}, nullptr})
      .input<BasinModel>("model", "the model holding the surface")
      .param<std::string>("surface", "", "the surface's name; empty when the model has only one");
}

std::string surface_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto model = ctx.in<BasinModel>("model");
  const auto summary = write_surface(*model, path, ctx.params().string("surface"));
  if (summary.rounded > 0)
    ctx.warn("STL is single precision: " + std::to_string(summary.rounded) + " of " + std::to_string(summary.vertices) +
             " vertices were rounded");
  return std::to_string(summary.vertices) + " vertices, " + std::to_string(summary.triangles) + " triangles";
}

using VtuReader = ReaderOf<vtu_reader_descriptor, vtu_reader_read>;
using VtpReader = ReaderOf<vtp_reader_descriptor, vtp_reader_read>;
using SurfaceReader = ReaderOf<surface_reader_descriptor, surface_reader_read>;
using SurfaceWriter = WriterOf<surface_writer_descriptor, surface_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(mesh_files, "1.0", basinmesh::VtuReader, basinmesh::VtpReader, basinmesh::SurfaceReader,
                 basinmesh::SurfaceWriter)
