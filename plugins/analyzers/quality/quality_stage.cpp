// analyzers.quality: quality numbers of a volume mesh and/or a grid stack, and the mesh with per-cell arrays.
#include "mesh_quality.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>

namespace basinmesh::quality {

class QualityAnalyzer final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("analyzers.quality", "Quality of a volume mesh and of its grids (docs/DESIGN.md §6)")
        .describe(
            "For a volume mesh: cells by type, hexahedron fraction by count and by volume, inverted cells, total "
            "volume, the scaled Jacobian of every cell (the sign-exact corner form of basinmesh/data/"
            "cell_geometry.hpp, per type) and the face non-orthogonality of every interior face (angle between "
            "the line joining the two cell centres and the face normal) with its two-point flux error: for a linear "
            "pressure field, the flux a two-point (TPFA) simulator computes through the face, half "
            "transmissibilities A n.(c_f - x)/|c_f - x|^2 from the node means, against the exact one, relative "
            "to A |grad p| at its worst over the field's directions (0 K-orthogonal, sin(shear) in a sheared "
            "column, 1 when a centre lies beyond the face). For grids: the orthogonality of every quad (min over "
            "corners of 1 - |θ - 90°|/90°, in 3D), "
            "its largest corner-angle deviation in plan, the tilt from vertical of every column edge, and the "
            "distance of every node to its own horizon's triangles. Each "
            "metric is summarised (min, mean, P1, P5, median, fixed-bin histogram); the mesh output is the "
            "input with scaled_jacobian, face_non_orthogonality (the worst of the cell's faces, degrees) and "
            "tpfa_flux_error (the worst of its faces) cell arrays, for ParaView.")
        .optional_input<VolumeMesh>("mesh", "a volume mesh")
        .optional_input<GridStack>("grids", "grids mapped to 3D")
        .output<QualityReport>("report", "every metric, per element and summarised")
        .output<VolumeMesh>("mesh", "the input mesh with quality cell arrays (empty without a mesh)");
  }

  void run(RunContext& ctx) override {
    if (!ctx.has("mesh") && !ctx.has("grids"))
      throw std::invalid_argument("analyzers.quality needs a mesh or grids connected");
    QualityReport report;
    std::string summary;
    auto mesh = std::make_shared<VolumeMesh>();
    if (ctx.has("mesh")) {
      *mesh = *ctx.in<VolumeMesh>("mesh");
      CellQuality per_cell;
      measure_mesh(*mesh, report, per_cell);
      mesh->cell_data.push_back({"scaled_jacobian", 1, std::move(per_cell.scaled_jacobian)});
      mesh->cell_data.push_back({"face_non_orthogonality", 1, std::move(per_cell.face_non_orthogonality)});
      mesh->cell_data.push_back({"tpfa_flux_error", 1, std::move(per_cell.tpfa_flux_error)});
      char buffer[200];
      std::snprintf(buffer, sizeof buffer,
                    "%.0f cells, %.0f inverted, hexahedra %.1f %% by count and %.1f %% by volume",
                    report.scalars["cells"], report.scalars["inverted_cells"],
                    100 * report.scalars["hex_fraction_by_count"], 100 * report.scalars["hex_fraction_by_volume"]);
      summary = buffer;
    }
    if (ctx.has("grids")) measure_grids(*ctx.in<GridStack>("grids"), report);
    for (const auto& m : report.metrics) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "; %s min %.4g P5 %.4g mean %.4g", m.name.c_str(), m.summary.min,
                    m.summary.p5, m.summary.mean);
      summary += buffer;
    }
    report.subject = std::string(ctx.stage_id());
    ctx.info(summary);
    ctx.out("report", std::move(report));
    ctx.out("mesh", std::shared_ptr<const VolumeMesh>(std::move(mesh)));
  }
};

}  // namespace basinmesh::quality

BASINMESH_PLUGIN(analyzers_quality, "1.0", basinmesh::quality::QualityAnalyzer)
