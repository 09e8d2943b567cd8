// The VTK XML writer stages: writers.vtp (every surface of a BasinModel), writers.vtu (a VolumeMesh,
// its tagged faces in a companion .vtp) and writers.vtu_2d (a planar TriangleMesh2D).
#include "vtk_conversion.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

#include <string>

namespace basinmesh {

namespace {
const EnumChoices<VtuEncoding>& encodings() {
  static const EnumChoices<VtuEncoding> choices{
      {"compressed", VtuEncoding::compressed}, {"appended", VtuEncoding::appended}, {"ascii", VtuEncoding::ascii}};
  return choices;
}
constexpr const char* kEncodingDoc =
    "compressed: raw binary appended, zlib-compressed; appended: raw binary appended, uncompressed (fastest to "
    "write and read); ascii: text inside the XML";
}  // namespace

StageDescriptor vtp_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.vtp", "Every surface of a basin model as VTK XML PolyData, for ParaView",
             "Horizons, faults and boundaries in one .vtp. Triangles carry the cell arrays surface (index into "
             "the field data surface_names), role (0 horizon, 1 fault, 2 boundary) and part; border edges are "
             "lines whose border_tag is the index into surface_names of the surface they lie on (-1: on none; "
             "-2 on triangles). Vertex properties become point arrays, NaN on surfaces without them. The CRS "
             "and the model name are field data.",
             "the .vtp file", {"VTK XML PolyData", {".vtp"}, nullptr})
      .input<BasinModel>("model", "the basin model to write");
}

std::string vtp_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto model = ctx.in<BasinModel>("model");
  write_vtp(*model, path);
  std::size_t points = 0, triangles = 0;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model->surfaces(role)) {
      points += s.mesh.n_vertices();
      triangles += s.mesh.n_faces();
    }
  return std::to_string(model->surface_count()) + " surfaces (" + std::to_string(model->horizons.size()) +
         " horizons, " + std::to_string(model->faults.size()) + " faults, " + std::to_string(model->boundaries.size()) +
         " boundaries), " + std::to_string(points) + " points, " + std::to_string(triangles) + " triangles";
}

StageDescriptor vtu_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.vtu", "A volume mesh as VTK XML UnstructuredGrid, for ParaView",
             "Points, cells (VTK tetra 10, hexahedron 12, wedge 13, pyramid 14), every point and cell array "
             "and a cell_type cell array; the CRS and face_tag_names are field data (text as '\\0'-terminated "
             "UTF-8 bytes, which meshio can read). Tagged faces go to <stem>_faces.vtp beside it: polygons "
             "with a face_tag cell array and a mesh_point_id point array. Arrays are stored after the XML as "
             "raw binary, "
             "zlib-compressed by default (`encoding`; the .vtp the same way).",
             "the .vtu file", {"VTK XML UnstructuredGrid", {".vtu"}, nullptr})
      .input<VolumeMesh>("mesh", "the volume mesh to write")
      .choice_param("encoding", encodings(), VtuEncoding::compressed, kEncodingDoc);
}

std::string vtu_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = ctx.in<VolumeMesh>("mesh");
  write_vtu(*mesh, path, ctx.params().choice("encoding", encodings()));
  std::string message = std::to_string(mesh->point_count()) + " points, " + std::to_string(mesh->cell_count()) +
                        " cells (" + mesh->cell_counts().describe() + ")";
  if (!mesh->face_tag.empty())
    message += "; " + std::to_string(mesh->face_tag.size()) + " tagged faces to " + faces_path(path).string();
  return message;
}

StageDescriptor vtu_2d_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.vtu_2d", "A planar triangle mesh as VTK XML UnstructuredGrid, for ParaView",
             "Points at z = 0, triangles (VTK type 5, counter-clockwise seen from +z), every point and cell array, "
             "the CRS as field data; the segments are not written (writers.poly keeps them with their labels). "
             "Arrays stored as writers.vtu stores them (`encoding`).",
             "the .vtu file", {"VTK XML UnstructuredGrid", {".vtu"}, nullptr})
      .input<TriangleMesh2D>("mesh", "the planar triangle mesh to write")
      .choice_param("encoding", encodings(), VtuEncoding::compressed, kEncodingDoc);
}

std::string vtu_2d_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = ctx.in<TriangleMesh2D>("mesh");
  write_vtu(*mesh, path, ctx.params().choice("encoding", encodings()));
  return std::to_string(mesh->point_count()) + " points, " + std::to_string(mesh->triangle_count()) + " triangles";
}

using VtpWriter = WriterOf<vtp_writer_descriptor, vtp_writer_write>;
using Vtu2dWriter = WriterOf<vtu_2d_writer_descriptor, vtu_2d_writer_write>;
using VtuWriter = WriterOf<vtu_writer_descriptor, vtu_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(vtk, "1.0", basinmesh::VtpWriter, basinmesh::VtuWriter, basinmesh::Vtu2dWriter)
