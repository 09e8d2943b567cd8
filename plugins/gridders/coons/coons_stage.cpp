// gridders.coons: the same ni x nj transfinite grid on every unfolded horizon.
#include "coons_grid.hpp"

#include <basinmesh/plugin.hpp>

namespace basinmesh::gridding {

class CoonsGridder final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("gridders.coons", "The same ni x nj Coons grid on every unfolded horizon")
        .describe(
            "A bilinearly blended transfinite interpolation over the four sides of each unfolded horizon's "
            "border (SW-SE, SE-NE, NE-NW, NW-SW, the corners the unfolder chose), with the same number of "
            "nodes on every horizon, so node (i,j) of every horizon forms a column. Border nodes are spaced "
            "by arc length along each side. Every quad is checked to be a convex quadrilateral right after: a "
            "Coons patch can fold on a strongly non-convex border.")
        .input<UnfoldedModel>("model", "unfolded horizons")
        .output<GridStack>("grids", "one grid per horizon, in the unfolded plane")
        .param<std::vector<std::int64_t>>("cells", std::vector<std::int64_t>{100, 100},
                                          "cells along i (SW to SE) and along j (SW to NW)")
        .items(2, 2)
        .range(1, 20000);
  }

  void run(RunContext& ctx) override {
    const auto& cells = ctx.params().integers("cells");
    CoonsSettings settings;
    settings.cells_i = static_cast<std::uint32_t>(cells[0]);
    settings.cells_j = static_cast<std::uint32_t>(cells[1]);
    auto grids = coons_grids(ctx.in<UnfoldedModel>("model"), settings);
    ctx.info(std::to_string(grids.horizons.size()) + " grids of " + std::to_string(grids.ni) + " x " +
             std::to_string(grids.nj) + " nodes");
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::gridding

BASINMESH_PLUGIN(gridders_coons, "1.0", basinmesh::gridding::CoonsGridder)
