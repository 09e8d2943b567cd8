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
        .output<GridStack>("grids", "the same grids with 3D positions and split copies");
  }

  void run(RunContext& ctx) override {
    MapReport report;
    auto grids = map_to_3d(*ctx.in<GridStack>("grids"), report);
    ctx.info(std::to_string(report.nodes) + " nodes mapped to 3D, " + std::to_string(report.split) +
             " split copies on fault lips");
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::mapping

BASINMESH_PLUGIN(mappers_barycentric, "1.0", basinmesh::mapping::BarycentricMapper)
