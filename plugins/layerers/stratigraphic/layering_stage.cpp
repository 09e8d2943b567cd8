// layerers.stratigraphic: how many cells each stratigraphic layer gets, for the assembler to build.
#include "layer_divisions.hpp"

#include <basinmesh/plugin.hpp>

#include <map>
#include <sstream>
#include <string>

namespace basinmesh::layering {

const EnumChoices<LayerStyle>& styles() {
  static const EnumChoices<LayerStyle> choices{{"proportional", LayerStyle::proportional},
                                               {"follow_top", LayerStyle::follow_top},
                                               {"follow_base", LayerStyle::follow_base},
                                               {"thickness", LayerStyle::thickness}};
  return choices;
}

class StratigraphicLayering final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("layerers.stratigraphic", "Cells per stratigraphic layer, for the assembler to build")
        .describe(
            "Each layer between two horizons is divided into cells across its thickness, along every vertical "
            "edge of its columns. `cells` is one count for every layer, or a list with one per layer, top to "
            "bottom. `proportional`: equal parts of each edge, so the cells follow both the layer's top and "
            "its base. `follow_top` / `follow_base`: cells `thickness` thick (0: the layer's mean thickness "
            "over its count) parallel to that horizon, the last cell taking the rest; where the layer is "
            "thinner than its count of them, equal parts, so no cell collapses. `thickness`: as many "
            "proportional cells as make the layer's mean thickness closest to `thickness`. "
            "assemblers.columns builds the cells, with the cell arrays layer (stratigraphic) and k (global, "
            "from the top); where the two sides of a fault meet, each side's sub-layer points cut the other "
            "side's faces, so the mesh stays conforming across it. The grids pass through unchanged.")
        .input<GridStack>("grids", "the mapped grids")
        .output<GridStack>("grids", "the same grids, each layer's cells attached")
        .param<std::vector<std::int64_t>>("cells", std::vector<std::int64_t>{1},
                                          "cells per layer: one count for every layer, or one per layer")
        .items(1, 10000)
        .range(1, 10000)
        .choice_param("style", styles(), LayerStyle::proportional,
                      "proportional, follow_top, follow_base, or thickness (a target cell thickness)")
        .param<double>("thickness", 0.0, "the target cell thickness (style thickness), or the followed cells' one")
        .unit("m")
        .range(0, 1e6);
  }

  void configure(const Params& params, ConfigureContext& ctx) override {
    if (params.choice("style", styles()) == LayerStyle::thickness && params.real("thickness") <= 0)
      ctx.error("thickness", "style thickness needs a target cell thickness above 0", "thickness: 10  # m");
  }

  void run(RunContext& ctx) override {
    LayeringSettings settings;
    settings.cells = ctx.params().integers("cells");
    settings.style = ctx.params().choice("style", styles());
    settings.thickness = ctx.params().real("thickness");
    GridStack grids = *ctx.in<GridStack>("grids");
    grids.layer_cells = layer_cells(grids, settings);
    std::ostringstream m;
    m << "cells per layer:";
    std::int64_t total = 0;
    for (const LayerCells& layer : grids.layer_cells) {
      m << " " << layer.count;
      total += layer.count;
    }
    m << " (" << total << " layers of cells)";
    ctx.info(m.str());
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::layering

BASINMESH_PLUGIN(layerers_stratigraphic, "1.0", basinmesh::layering::StratigraphicLayering)
