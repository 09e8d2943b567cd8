// fillers.tetgen: the cavities an assembler leaves (the fault bands) filled with TetGen's tetrahedra.
#include "cavity_fill.hpp"

#include <basinmesh/plugin.hpp>

namespace basinmesh::filling {

class TetgenFiller final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("fillers.tetgen", "The cavities an assembler leaves, filled with TetGen's tetrahedra")
        .describe(
            "Each closed part of the cavities' surface (the fault bands of assemblers.columns) is meshed by its "
            "own TetGen, run as a separate process with a time limit (tetgen -pYA: -Y keeps every facet as "
            "given, so the cells around stay conforming; TetGen is AGPL and never linked), the parts side by "
            "side. The box sides' polygons go in as our own triangles (ear clipping in their plane); a part "
            "TetGen fails on (TetGen 1.5.0 can assert in its boundary recovery) is meshed again with tighter "
            "coplanarity tolerances, then layer by layer, then from the polygons as TetGen cuts them (given ten "
            "times what the first attempts took, at least 60 s: TetGen 1.5.0 can hang there); an output with a point "
            "of TetGen's on a face shared with a cell (a hanging node) counts as a failure. Each "
            "tetrahedron takes the layer and fault block of the horizon facet above its region; a flat one "
            "(scaled Jacobian <= 1e-12) in TetGen's output, an inverted one, or one on the same side of a face "
            "as the cell beside it is refused, writing nothing. A mesh without cavities passes through.")
        .input<UnfilledMesh>("mesh", "a volume mesh with cavities left to fill")
        .output<VolumeMesh>("mesh", "the volume mesh, conforming, every cavity filled")
        .param<double>("quality", 0,
                       "TetGen's -q bound on the tetrahedra's radius-edge ratio (0: none; the worst tetrahedra sit "
                       "on the given surface, which -q cannot change, so 2 costs 6x the time on modelA2 for little "
                       "gain)")
        .range(0, 10)
        .param<double>("time_limit", 600, "seconds each TetGen may take before the stage gives up")
        .range(1, 86400)
        .unit("s")
        .param<std::string>("tetgen", "tetgen", "the TetGen executable (searched on PATH)");
  }

  void run(RunContext& ctx) override {
    FillSettings settings;
    settings.radius_edge = ctx.params().real("quality");
    settings.time_limit = ctx.params().real("time_limit");
    settings.tetgen = ctx.params().string("tetgen");
    const auto in = ctx.in<UnfilledMesh>("mesh");
    if (in->facets.empty()) {
      ctx.info("no cavities: the mesh passes through");
      ctx.out("mesh", in->mesh);
      return;
    }
    CavityFillReport report;
    auto mesh = fill_cavities(*in, settings, report);
    std::size_t hexahedra = 0;
    for (const auto t : mesh.cell_types) hexahedra += t == static_cast<std::uint8_t>(CellType::hexahedron) ? 1 : 0;
    const auto& parts = report.parts;
    auto retried = [](std::size_t n, const char* how) {
      return n > 0 ? ", " + std::to_string(n) + " parts TetGen failed on filled again " + how : std::string();
    };
    ctx.info(std::to_string(report.tetrahedra) + " tetrahedra in the cavities (" + std::to_string(parts.parts) +
             " parts), " + std::to_string(report.orphans) + " of them slivers labelled by a neighbour" +
             retried(parts.parts_as_polygons, "from the box sides' polygons") +
             retried(parts.parts_tightened, "with a tighter coplanarity tolerance") +
             retried(parts.parts_by_layer, "layer by layer") + "; the mesh: " + std::to_string(mesh.cell_count()) +
             " cells, " +
             std::to_string(100.0 * static_cast<double>(hexahedra) / static_cast<double>(mesh.cell_count())) +
             " % hexahedra, volume " + std::to_string(report.volume) + ", min scaled Jacobian of the tetrahedra " +
             std::to_string(report.min_scaled_jacobian));
    ctx.out("mesh", std::move(mesh));
  }
};

}  // namespace basinmesh::filling

BASINMESH_PLUGIN(fillers_tetgen, "1.0", basinmesh::filling::TetgenFiller)
