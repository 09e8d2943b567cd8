// assemblers.columns: the stacked grids become hexahedra (and wedges where a fault cuts a quad diagonally).
#include "column_assembly.hpp"

#include <basinmesh/plugin.hpp>

namespace basinmesh::assembly {

class ColumnAssembler final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("assemblers.columns", "Hexahedra between consecutive horizons, column by column")
        .describe(
            "Cell (i,j,k) joins quad (i,j) of horizon k to quad (i,j) of horizon k+1: a hexahedron, or two "
            "wedges where a fault cuts the quad along its diagonal. At each corner the cell takes the node copy "
            "of its own side of the faults. On a fault pillar the two sides' lips interleave (the throw): a cell "
            "whose vertical edge holds the other side's points is cut from one apex (its centre, or where "
            "a piece would be inverted from there the deepest point of its kernel) into pyramids (on its quad faces, "
            "and on the fault between consecutive pillar points, the same quads the other side "
            "makes) and tetrahedra (on the faces shared with its neighbours, cut by the same fan on both sides), "
            "so the mesh is conforming across faults. Copies that coincide (no throw) are one point. Cell arrays: "
            "layer (0 = between the first two horizons), block (the fault block); cell_type "
            "(VTK) is added by the VTU writer. Tagged faces: every horizon, every fault (both sides), the box "
            "sides south, east, north, "
            "west. Every cell is checked (positive scaled Jacobian at every corner) and the stage refuses, "
            "writing nothing, two faults on one grid edge, a layer without thickness, or "
            "an inverted cell. Where the fault walls move between horizons (matchers.nearest placement: "
            "per_horizon) the columns stay vertical and a fault crosses columns inside a layer: those columns, "
            "and the ones touching a lip, form the layer's fault band, left out: a pyramid on every face a "
            "neighbouring cell shares with the band (the cell stays a hexahedron; where the pyramid would be "
            "poor or cross the fault or another pyramid the cell is cut from its centre instead), and the band's "
            "cavity bounded by the horizon faces, those pyramids' triangles, the box sides and the fault rebuilt "
            "from every lip of every horizon, so both sides meet the same fault triangles. The cavities go out "
            "with the mesh for a filler (fillers.tetgen) to fill with tetrahedra; without bands there are none.")
        .input<GridStack>("grids", "grids mapped to 3D")
        .output<UnfilledMesh>("mesh", "the hex-dominant volume mesh, its fault bands' cavities left to a filler")
        .param<double>("weld_tolerance", 0.05,
                       "lips that cross on a fault between two grid nodes (a throw changing sign near a tip, or "
                       "equal to a layer's thickness) are welded at their midpoint when this close, as a fraction "
                       "of the mean layer thickness; farther apart the stage refuses")
        .range(0, 0.5)
        .param<double>("sublayer_weld_tolerance", 0.25,
                       "with several cells per layer (layerers.*), the sub-layers of the two sides of a fault cross "
                       "between two grid nodes wherever the throw passes a multiple of their thickness: such a pair "
                       "is welded at the node where the two are nearer when that gap is below this fraction of the "
                       "mean sub-layer thickness (the move is half the gap); farther apart the stage refuses")
        .range(0, 0.45);
  }

  void run(RunContext& ctx) override {
    AssemblySettings settings;
    settings.weld_tolerance = ctx.params().real("weld_tolerance");
    settings.sublayer_weld_tolerance = ctx.params().real("sublayer_weld_tolerance");
    settings.threads = ctx.threads();
    AssemblyReport report;
    auto mesh = assemble_columns(*ctx.in<GridStack>("grids"), settings, report);
    const double cells = static_cast<double>(mesh.mesh->cell_count());
    ctx.info(
        report.cells.describe() + " (" +
        std::to_string(100.0 * static_cast<double>(report.cells.hexahedra) / std::max(cells, 1.0)) +
        " % of them hexahedra; " + std::to_string(report.split_cells) +
        " column cells cut to meet the other side of a fault" +
        (report.cavity_facets > 0
             ? "; fault bands left to the filler: " + std::to_string(report.cavity_facets) + " facets" +
                   (report.lip_crossings > 0 ? ", " + std::to_string(report.lip_crossings) +
                                                   " points where a fault's lips cross, both horizons meeting there"
                                             : std::string())
             : std::string()) +
        (report.welded > 0 ? "; " + std::to_string(report.welded) + " lip points welded where lips cross, moved " +
                                 std::to_string(report.largest_weld) + " m at most"
                           : std::string()) +
        "), volume " + std::to_string(report.volume) + ", min scaled Jacobian " +
        std::to_string(report.min_scaled_jacobian) + ", " + std::to_string(report.fault_faces) + " fault faces");
    ctx.out("mesh", std::move(mesh));
  }
};

}  // namespace basinmesh::assembly

BASINMESH_PLUGIN(assemblers_columns, "1.0", basinmesh::assembly::ColumnAssembler)
