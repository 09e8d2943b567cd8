// mappers.barycentric: grid nodes back to 3D through the unfolding, split along faults.
#include "barycentric_map.hpp"

#include <basinmesh/plugin.hpp>

namespace basinmesh::mapping {

class BarycentricMapper final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("mappers.barycentric", "Grid nodes back to 3D through the unfolding, split along faults")
        .describe(
            "Each grid node is located in its horizon's unfolded triangles (a bucket grid) and placed in 3D by "
            "barycentric interpolation of that triangle's own 3D corners. A node the fault walls cut gets one "
            "copy per side: each copy is evaluated in a triangle of its own side (reached by a step of 1e-7 "
            "of a cell into the side), so the copies lie on the two lips of the fault.")
        .input<GridStack>("grids", "matched grids in the unfolded plane")
        .output<GridStack>("grids", "the same grids with 3D positions and split copies")
        .param<bool>("align_pillars", true,
                     "slide every split copy along its own lip onto one line per node (its pillar, fitted through "
                     "all its copies), so the two sides of a fault meet on common pillars; border copies stay. Skipped "
                     "where the fault walls move between horizons (matchers.nearest placement: per_horizon): the "
                     "assembler's fault bands keep every copy where its own lip puts it");
  }

  void run(RunContext& ctx) override {
    MapSettings settings;
    settings.align_pillars = ctx.params().boolean("align_pillars");
    settings.threads = ctx.threads();
    MapReport report;
    auto grids = map_to_3d(*ctx.in<GridStack>("grids"), settings, report);
    ctx.info(std::to_string(report.nodes) + " nodes mapped to 3D, " + std::to_string(report.split) +
             " split copies on fault lips, " + std::to_string(report.aligned) +
             " copies slid onto their pillars (largest slide " + std::to_string(report.largest_slide) + ")");
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::mapping

BASINMESH_PLUGIN(mappers_barycentric, "1.0", basinmesh::mapping::BarycentricMapper)
