// The GRDECL stages: readers.grdecl (the corner-point grid as a VolumeMesh and
// as a BasinModel) and writers.grdecl (a corner-point compatible VolumeMesh).
#include "grdecl_deck.hpp"
#include "grdecl_identify.hpp"
#include "grdecl_mesh.hpp"
#include "grdecl_model.hpp"
#include "grdecl_writer.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>
#include <basinmesh/strings.hpp>

#include <string>

namespace basinmesh {

StageDescriptor grdecl_reader_descriptor() {
  return FileReader::descriptor(
             "readers.grdecl", "An Eclipse GRDECL corner-point grid, as a volume mesh and a basin model",
             "SPECGRID/DIMENS, COORD, ZCORN, ACTNUM, FAULTS, MAPAXES, MAPUNITS, GRIDUNIT, GDORIENT, INCLUDE "
             "(relative to the including file), '--' comments, n*v repeats; other keywords are skipped (listed), "
             "those with one number per cell become cell arrays. mesh: one element per active cell, z = -depth, "
             "oriented for positive volumes whatever the grid's handedness, pinched cells as wedges, pyramids or "
             "tetrahedra, fully collapsed cells left out; cell arrays i, j, k, actnum_index, volume, cell_check "
             "(1 twisted, 2 inverted), the per-cell keywords; point array pillar; FAULTS faces as tagged faces. "
             "model: a horizon per layer boundary from ZCORN (patches split at faults, border edges tagged with "
             "the FAULTS fault) and a fault surface per FAULTS name. Units and MAPAXES kept in the CRS.",
             "the .grdecl file", {"Eclipse GRDECL", {".grdecl"}, grdecl::identify})
      .output<VolumeMesh>("mesh", "the active cells, z up")
      .output<BasinModel>("model", "layer horizons and FAULTS fault surfaces, z up")
      .param<bool>("apply_mapaxes", false,
                   "transform x, y with MAPAXES to map coordinates (otherwise kept as found, MAPAXES in the CRS)");
}

std::string grdecl_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  grdecl::MeshOptions options;
  options.apply_mapaxes = ctx.params().boolean("apply_mapaxes");
  const auto deck = grdecl::read_grdecl(path);
  ctx.progress(0.3);
  ctx.check_cancelled();
  const auto [nx, ny, nz] = deck.dims;
  std::string message = "SPECGRID " + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) +
                        ", " + std::to_string(deck.active_count()) + " of " + std::to_string(deck.cell_count()) +
                        " cells active, " + std::to_string(deck.faults.size()) + " faults (" +
                        std::to_string(deck.fault_records) + " FAULTS records)";
  if (!deck.properties.empty()) {
    message +=
        ", cell arrays " + join(deck.properties, ", ", [](const auto& p) -> const std::string& { return p.name; });
  }
  ctx.info("units: GRIDUNIT " + (deck.grid_unit.empty() ? std::string("not given") : deck.grid_unit) +
           (deck.grid_unit_map.empty() ? "" : " " + deck.grid_unit_map) + ", MAPUNITS " +
           (deck.map_units.empty() ? std::string("not given") : deck.map_units) + ", MAPAXES " +
           (deck.map_axes.empty() ? std::string("not given")
                                  : (options.apply_mapaxes ? "applied" : "kept in the CRS (apply_mapaxes: false)")) +
           (deck.gdorient.empty() ? "" : ", GDORIENT " + join(deck.gdorient, ", ")) + "; z = -depth");
  if (!deck.included.empty())
    ctx.info("included " + join(deck.included, ", ", [](const std::filesystem::path& p) { return p.string(); }));
  if (!deck.skipped.empty()) ctx.info("skipped keywords: " + join(deck.skipped, ", "));
  if (options.apply_mapaxes && !deck.map_axes.empty() && deck.grid_unit_map == "MAP")
    ctx.info("MAPAXES not applied: GRIDUNIT says the grid is in map coordinates already");

  grdecl::MeshReport report;
  auto mesh = grdecl::build_volume_mesh(deck, options, &report);
  ctx.progress(0.7);
  ctx.check_cancelled();
  ctx.info("mesh: " + std::to_string(mesh.point_count()) + " points, " + std::to_string(mesh.cell_count()) +
           " elements (" + report.elements.describe() + "; " + std::to_string(report.split) +
           " pinched cells split in two or more), " +
           (report.left_handed ? "left-handed grid: nodes reordered" : "right-handed grid") + ", " +
           std::to_string(report.fault_faces) + " FAULTS faces tagged");
  if (report.collapsed > 0)
    ctx.warn(std::to_string(report.collapsed) + " active cells have no volume (corners collapsed) and are left out");
  if (report.inverted > 0 || report.twisted > 0)
    ctx.warn(std::to_string(report.inverted) + " inverted cells (negative volume) and " +
             std::to_string(report.twisted) +
             " twisted cells (a corner Jacobian of the wrong sign) kept as they are; cell_check marks them");

  grdecl::ModelReport model_report;
  auto model = grdecl::build_basin_model(deck, options, &model_report);
  model.name = path.stem().string();
  ctx.info("model: " + std::to_string(model.horizons.size()) + " horizons (" +
           std::to_string(model_report.horizon_triangles) + " triangles, " +
           std::to_string(model_report.horizon_patches) + " patches, " + std::to_string(model_report.tagged_edges) +
           " border edges on FAULTS faults), " + std::to_string(model.faults.size()) + " faults (" +
           std::to_string(model_report.fault_triangles) + " triangles); " +
           std::to_string(model_report.split_vertices) + " vertices copied where separate fans met, " +
           std::to_string(model_report.separated_faces) + " overlapping fault triangles given their own vertices");
  ctx.out("mesh", std::move(mesh));
  ctx.out("model", std::move(model));
  return message;
}

StageDescriptor grdecl_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.grdecl", "A corner-point compatible volume mesh as an Eclipse GRDECL grid",
             "SPECGRID, COORD, ZCORN, ACTNUM, and MAPUNITS, MAPAXES, GRIDUNIT from the CRS. The mesh needs cell "
             "arrays i, j, k and its nodes on straight pillars (the point array pillar, or hexahedra in VTK order "
             "with i along nodes 0-1 and j along 0-3); otherwise the stage fails with 'not corner-point "
             "compatible: ...' and writes nothing. Depth = -z.",
             "the .grdecl file", {"Eclipse GRDECL", {".grdecl"}, nullptr})
      .input<VolumeMesh>("mesh", "the corner-point compatible mesh to write");
}

std::string grdecl_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto mesh = ctx.in<VolumeMesh>("mesh");
  const auto deck = grdecl::write_grdecl(*mesh, path);
  return "SPECGRID " + std::to_string(deck.dims[0]) + " x " + std::to_string(deck.dims[1]) + " x " +
         std::to_string(deck.dims[2]) + ", " + std::to_string(deck.active_count()) + " active cells";
}

using GrdeclReader = ReaderOf<grdecl_reader_descriptor, grdecl_reader_read>;
using GrdeclWriter = WriterOf<grdecl_writer_descriptor, grdecl_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(grdecl, "1.0", basinmesh::GrdeclReader, basinmesh::GrdeclWriter)
