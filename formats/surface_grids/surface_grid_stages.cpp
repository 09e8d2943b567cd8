// The stages of the surface_grids plugin: readers of IRAP binary/ASCII and
// ZMAP+ horizon grids (a one-horizon BasinModel), readers of fault polygons in
// RMS xyz, CSV and ZMAP+ free-point form (a PolylineSet), and an xyz writer.
#include "irap.hpp"
#include "polygons.hpp"
#include "zmap.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

#include <cstdio>
#include <string>

namespace basinmesh {

namespace {

constexpr const char* kZDoc =
    "what the stored z is: depth (positive down, as RMS writes it and the Reek files hold) is negated so z is "
    "up, and crs.z_was_depth is set; elevation is kept as stored";

const EnumChoices<ZSense>& z_senses() {
  static const EnumChoices<ZSense> choices{{"depth", ZSense::depth}, {"elevation", ZSense::elevation}};
  return choices;
}

// A reader's descriptor with the `z` parameter.
StageDescriptor grid_reader(std::string id, std::string summary, std::string doc, const std::string& file,
                            FormatSpec format) {
  auto d = FileReader::descriptor(std::move(id), std::move(summary), std::move(doc), file, std::move(format));
  d.choice_param("z", z_senses(), ZSense::depth, kZDoc);
  return d;
}

ZSense z_sense(const RunContext& ctx) { return ctx.params().choice("z", z_senses()); }

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Triangulates a grid, outputs the model and returns what was read.
std::string output_grid(RunContext& ctx, const SurfaceGrid& grid, const std::string& format) {
  const auto z = z_sense(ctx);
  if (grid.rotation != 0 && (grid.xrot != grid.xori || grid.yrot != grid.yori))
    ctx.warn("the rotation origin (" + fixed(grid.xrot, 3) + ", " + fixed(grid.yrot, 3) +
             ") differs from the grid origin; the grid is rotated about its origin (" + fixed(grid.xori, 3) + ", " +
             fixed(grid.yori, 3) + "), as RMS and xtgeo do");
  ctx.check_cancelled();
  auto model = triangulate_grid(grid, z);
  const auto& mesh = model.horizons.front().mesh;
  auto summary = format + " grid '" + grid.name + "', " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                 " nodes (" + std::to_string(grid.defined_count()) + " defined), origin (" + fixed(grid.xori, 3) +
                 ", " + fixed(grid.yori, 3) + "), increments " + fixed(grid.xinc, 3) + " x " + fixed(grid.yinc, 3) +
                 ", rotation " + fixed(grid.rotation, 6) + " deg; 1 horizon of " + std::to_string(mesh.n_vertices()) +
                 " vertices and " + std::to_string(mesh.n_faces()) + " triangles; z " +
                 (z == ZSense::depth ? "was depth, negated (z up)" : "kept as stored (elevation)") +
                 "; units and CRS: not stored in the format";
  ctx.out("model", std::move(model));
  return summary;
}

std::string output_polylines(RunContext& ctx, PolylineSet set, const std::string& format) {
  std::size_t points = 0;
  for (const auto& l : set.lines) points += l.points.size();
  auto summary = format + ", " + std::to_string(set.lines.size()) + " polylines, " + std::to_string(points) +
                 " points; z " + (set.crs.z_was_depth ? "was depth, negated (z up)" : "kept as stored (elevation)") +
                 "; units and CRS: not stored in the format";
  ctx.out("polylines", std::move(set));
  return summary;
}

}  // namespace

StageDescriptor irap_binary_reader_descriptor() {
  return grid_reader(
             "readers.irap_binary", "An IRAP/RMS binary horizon grid (.gri) as a triangulated horizon",
             "Big-endian Fortran records: header (-996, NX, NY, origin, increments, rotation in degrees "
             "anticlockwise from +x about the origin), then NX*NY f32 values, i fastest. Undefined nodes (1e30, "
             "or 9999900.0) are skipped: a vertex per defined node, two triangles per cell with four defined "
             "nodes (diagonal (i,j)-(i+1,j+1)), one with three; z up. Errors name the byte offset.",
             "the .gri file", {"IRAP/RMS binary grid", {".gri", ".irapbin"}, identify_irap_binary})
      .output<BasinModel>("model", "one horizon named after the file");
}

std::string irap_binary_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  return output_grid(ctx, read_irap_binary(path), "IRAP binary");
}

StageDescriptor irap_ascii_reader_descriptor() {
  return grid_reader("readers.irap_ascii", "An IRAP classic ASCII horizon grid (.fgr, .irap) as a horizon",
                     "'-996 NY XINC YINC / XORI XMAX YORI YMAX / NX ROT XROT YROT / 7 integers', then NX*NY values, i "
                     "fastest; 9999900.0 marks undefined nodes. Triangulated as readers.irap_binary does.",
                     "the IRAP ASCII file",
                     {"IRAP classic ASCII grid", {".fgr", ".irap", ".irapasc"}, identify_irap_ascii})
      .output<BasinModel>("model", "one horizon named after the file");
}

std::string irap_ascii_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  return output_grid(ctx, read_irap_ascii(path), "IRAP classic ASCII");
}

StageDescriptor zmap_reader_descriptor() {
  return grid_reader(
             "readers.zmap", "A ZMAP+ horizon grid (.zmap, .dat) as a triangulated horizon",
             "'!' comments, the '@name HEADER, GRID, n' header (null value, nrow, ncol, xmin, xmax, ymin, ymax), "
             "then values column by column, each from ymax down to ymin; no rotation. Null nodes are skipped and "
             "the rest triangulated as readers.irap_binary does. ZMAP+ free-point files are readers.zmap_polygons.",
             "the ZMAP+ grid file", {"ZMAP+ grid", {".zmap", ".dat"}, identify_zmap_grid})
      .output<BasinModel>("model", "one horizon named after the header");
}

std::string zmap_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  return output_grid(ctx, read_zmap(path), "ZMAP+");
}

StageDescriptor zmap_polygons_reader_descriptor() {
  return grid_reader(
             "readers.zmap_polygons", "ZMAP+ free points (X, Y, Z, SEG I.D.) as fault polygons",
             "The '@name, DATA, ...' header with one line per field, then one row per point; a polyline per run "
             "of equal SEG I.D., a break at a null X or Y. Points kept as stored (a polygon that repeats its "
             "first point keeps it).",
             "the ZMAP+ free-point file", {"ZMAP+ free-point polygons", {".zmap", ".dat"}, identify_zmap_polygons})
      .output<PolylineSet>("polylines", "the polygons, in file order");
}

std::string zmap_polygons_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  return output_polylines(ctx, read_zmap_polygons(path, z_sense(ctx)), "ZMAP+ free points");
}

StageDescriptor polygons_xyz_reader_descriptor() {
  return grid_reader("readers.polygons_xyz", "RMS polygons (.xyz, .pol: x y z, 999 separators) as polylines",
                     "'x y z' lines; a '999.0 999.0 999.0' line ends each polygon. Points kept as stored (a polygon "
                     "that repeats its first point keeps it).",
                     "the polygon file", {"RMS polygons (x y z)", {".xyz", ".pol"}, identify_polygons_xyz})
      .output<PolylineSet>("polylines", "the polygons, in file order");
}

std::string polygons_xyz_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  return output_polylines(ctx, read_polygons_xyz(path, z_sense(ctx)), "RMS polygons");
}

StageDescriptor polygons_csv_reader_descriptor() {
  return grid_reader("readers.polygons_csv", "RMS/xtgeo polygons CSV (X_UTME,Y_UTMN,Z_TVDSS,POLY_ID)",
                     "A header naming X_UTME, Y_UTMN, Z_TVDSS and POLY_ID (any order; other columns ignored), one row "
                     "per point; a polyline per run of equal POLY_ID. The column names become the CRS axis names.",
                     "the CSV file", {"RMS polygons CSV", {".csv"}, identify_polygons_csv})
      .output<PolylineSet>("polylines", "the polygons, in file order");
}

std::string polygons_csv_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  return output_polylines(ctx, read_polygons_csv(path, z_sense(ctx)), "RMS polygons CSV");
}

StageDescriptor polygons_xyz_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.polygons_xyz", "Polylines as RMS polygons (x y z, 999 separators)",
             "'x y z' lines with 6 decimals, each polyline ended by '999.000000 999.000000 999.000000'; z "
             "written back as depth when the polylines were read from depth (crs.z_was_depth).",
             "the .xyz/.pol file", {"RMS polygons (x y z)", {".xyz", ".pol"}, nullptr})
      .input<PolylineSet>("polylines", "the polylines to write");
}

std::string polygons_xyz_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto set = ctx.in<PolylineSet>("polylines");
  write_polygons_xyz(*set, path);
  std::size_t points = 0;
  for (const auto& l : set->lines) points += l.points.size();
  return std::to_string(set->lines.size()) + " polylines, " + std::to_string(points) + " points";
}

using IrapBinaryReader = ReaderOf<irap_binary_reader_descriptor, irap_binary_reader_read>;
using IrapAsciiReader = ReaderOf<irap_ascii_reader_descriptor, irap_ascii_reader_read>;
using ZmapReader = ReaderOf<zmap_reader_descriptor, zmap_reader_read>;
using ZmapPolygonsReader = ReaderOf<zmap_polygons_reader_descriptor, zmap_polygons_reader_read>;
using PolygonsXyzReader = ReaderOf<polygons_xyz_reader_descriptor, polygons_xyz_reader_read>;
using PolygonsCsvReader = ReaderOf<polygons_csv_reader_descriptor, polygons_csv_reader_read>;
using PolygonsXyzWriter = WriterOf<polygons_xyz_writer_descriptor, polygons_xyz_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(surface_grids, "1.0", basinmesh::IrapBinaryReader, basinmesh::IrapAsciiReader, basinmesh::ZmapReader,
                 basinmesh::ZmapPolygonsReader, basinmesh::PolygonsXyzReader, basinmesh::PolygonsCsvReader,
                 basinmesh::PolygonsXyzWriter)
