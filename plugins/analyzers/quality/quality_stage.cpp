// analyzers.quality: quality numbers of a volume mesh and/or a grid stack, and the mesh with per-cell arrays.
#include "mesh_quality.hpp"
#include "quality_floor.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>

namespace basinmesh::quality {

enum class BelowFloor : std::uint8_t { report, refuse };
const EnumChoices<BelowFloor>& below_floor_choices() {
  static const EnumChoices<BelowFloor> choices{{"report", BelowFloor::report}, {"refuse", BelowFloor::refuse}};
  return choices;
}

class QualityAnalyzer final : public Stage {
  static constexpr std::size_t kNamed = 5;  // the worst cells under the floor named in the log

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
            "tpfa_flux_error (the worst of its faces) cell arrays, for ParaView. The cells under the quality floor "
            "(scaled Jacobian in Verdict's convention, floor and hexahedron_floor) are counted "
            "(cells_below_floor, per type) and the worst five named: cell, type, layer, block, k, centre, and why "
            "(a needle, flat or sheared; its thinnest face corner; the surfaces its faces lie on).")
        .param<double>("floor", 0.05,
                       "the scaled Jacobian no cell may fall below, in Verdict's convention (each type's regular "
                       "cell scores 1): the cells under it are counted and the worst named, where and why")
        .range(-1, 1)
        .param<double>("hexahedron_floor", 0.3, "the same for hexahedra (the higher of the two applies)")
        .range(-1, 1)
        .choice_param("below_floor", below_floor_choices(), BelowFloor::report,
                      "report: warn, naming the worst cells; refuse: the stage fails naming them, so that "
                      "nothing downstream (the writer) runs")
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
      const Floor floor{ctx.params().real("floor"), ctx.params().real("hexahedron_floor")};
      const FloorReport under = cells_under_floor(*mesh, per_cell.scaled_jacobian, floor, kNamed);
      report.scalars["cells_below_floor"] = static_cast<double>(under.below);
      for (const auto& [type, count] : under.by_type)
        report.scalars["cells_below_floor." + std::string(to_string(type))] = static_cast<double>(count);
      if (under.below > 0) {
        std::string counts;
        for (const auto& [type, count] : under.by_type)
          counts += (counts.empty() ? "" : ", ") + std::to_string(count) + " " + std::string(to_string(type));
        std::string message = std::to_string(under.below) + " cells under the quality floor (" + counts +
                              "); the worst: " + floor_message(*mesh, under.worst.front(), floor);
        if (ctx.params().choice("below_floor", below_floor_choices()) == BelowFloor::refuse)
          throw std::invalid_argument(message + "; nothing written");
        ctx.warn(message);
        for (std::size_t w = 1; w < under.worst.size(); ++w)
          ctx.warn("under the floor: " + floor_message(*mesh, under.worst[w], floor));
      }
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
