// matchers.nearest: grid nodes moved onto the fault paths (the matched-node method).
#include "matched_nodes.hpp"

#include <basinmesh/json_writer.hpp>
#include <basinmesh/plugin.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace basinmesh::matching {

enum class Placement : std::uint8_t { automatic, shared, per_horizon };
const EnumChoices<Placement>& placements() {
  static const EnumChoices<Placement> choices{
      {"auto", Placement::automatic}, {"shared", Placement::shared}, {"per_horizon", Placement::per_horizon}};
  return choices;
}

class NearestMatcher final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("matchers.nearest", "Grid nodes moved onto the fault paths (matched-node method)")
        .describe(
            "For each grid edge a fault path crosses, in order along the path, the end nearer the crossing "
            "moves onto it, unless it has moved already, is a corner, would leave the border, or would leave "
            "one of its quads non-convex or with an angle past max_angle; then the other end moves, and if "
            "neither can the crossing is refused (counted). A path's ends on the border move the nearer border "
            "node along the border; a fault ending inside moves the node next to its tip. The moved nodes form "
            "a chain of grid edges and quad diagonals, the fault's walls: mappers split the nodes on them, "
            "assemblers cut the quads along the diagonals. Where a fault finds too few nodes (its chain has a gap, "
            "no node can reach the fault it ends on), the grid is refined there: a column and a row through that "
            "cell, inserted on every horizon so that the columns stay, then the match runs again (max_refinements "
            "rounds). placement: shared computes each fault's chain once "
            "(on the first horizon it cuts) and moves the same (i,j) nodes onto every horizon's trace, so the "
            "stack stays column-conforming; per_horizon matches each horizon on its own (the paper); auto is "
            "shared unless a fault's trace moves too far between horizons for one grid line to follow it (the "
            "shared chains fold a quad: modelA5's f3, whose junction with f1 moves 3 km), then per_horizon.")
        .input<GridStack>("grids", "grids in the unfolded plane")
        .output<GridStack>("grids", "the same grids, fault paths matched by grid nodes")
        .choice_param("placement", placements(), Placement::automatic,
                      "one chain per fault for the whole stack, one per horizon, or auto: shared where it "
                      "can be followed, else per_horizon")
        .param<double>("max_angle", 160.0, "largest quad angle a move may make (the smallest is 180 minus it)")
        .range(100, 179)
        .unit("deg")
        .param<std::vector<double>>("wider_angles", std::vector<double>{170.0, 175.0},
                                    "larger max_angle values tried in turn, with a warning, where a fault's chain "
                                    "still has a gap after the refinements (empty: refuse at max_angle)")
        .unit("deg")
        .param<std::int64_t>("max_refinements", 4,
                             "rounds of local refinement: where a fault finds too few grid nodes (a gap in its "
                             "chain, a junction no node can reach), a column and a row are inserted through that "
                             "cell on every horizon and the match runs again")
        .range(0, 64);
  }

  void run(RunContext& ctx) override {
    MatchSettings settings;
    const Placement placement = ctx.params().choice("placement", placements());
    settings.shared = placement != Placement::per_horizon;
    settings.max_angle = ctx.params().real("max_angle");
    settings.max_refinements = static_cast<std::uint32_t>(ctx.params().integer("max_refinements"));
    settings.threads = ctx.threads();
    MatchReport report;
    const auto& in = *ctx.in<GridStack>("grids");
    auto match = [&] {
      try {
        return match_fault_paths(in, settings, report);
      } catch (const SharedChainsFold& fold) {
        if (placement != Placement::automatic) throw;
        ctx.info(std::string("placement auto: ") + fold.what() + "; each horizon is matched on its own");
        settings.shared = false;
        report = {};
        return match_fault_paths(in, settings, report);
      }
    };
    // max_angle, then each wider angle in turn while a chain keeps a gap.
    std::vector<double> angles{settings.max_angle};
    for (const double a : ctx.params().reals("wider_angles"))
      if (a > angles.back()) angles.push_back(std::min(a, 179.0));
    std::optional<GridStack> matched;
    for (std::size_t t = 0; !matched; ++t) {
      settings.max_angle = angles[t];
      try {
        matched = match();
      } catch (const ChainGap& gap) {
        if (t + 1 == angles.size()) throw;
        ctx.warn(std::string(gap.what()) + "; matched again with max_angle " + JsonWriter::number(angles[t + 1]) +
                 " (flatter quads)");
        report = {};
      }
    }
    GridStack& grids = *matched;
    ctx.info(std::to_string(report.moved) + " nodes moved onto fault paths, " + std::to_string(report.refused) +
             " crossings refused, " + std::to_string(report.diagonals) + " quads cut along a diagonal, " +
             std::to_string(report.refined) + " grid lines inserted (refined)" +
             (report.refined > 0 ? ": " + std::to_string(grids.ni) + " x " + std::to_string(grids.nj) + " nodes" : ""));
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::matching

BASINMESH_PLUGIN(matchers_nearest, "1.0", basinmesh::matching::NearestMatcher)
