// optimizers.orthogonality: the grids' corners and columns straightened in 3D (steepest descent with
// the Armijo rule, Pironneau; docs/REFERENCES.md).
#include "orthogonality_optimizer.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>

namespace basinmesh::optimization {

enum class Corners : std::uint8_t { each, quad };
const EnumChoices<Corners>& corner_choices() {
  static const EnumChoices<Corners> choices{{"each", Corners::each}, {"quad", Corners::quad}};
  return choices;
}

enum class Neighbours : std::uint8_t { automatic, fixed, free };
const EnumChoices<Neighbours>& neighbour_choices() {
  static const EnumChoices<Neighbours> choices{
      {"auto", Neighbours::automatic}, {"fixed", Neighbours::fixed}, {"free", Neighbours::free}};
  return choices;
}

class OrthogonalityOptimizer final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("optimizers.orthogonality",
                           "Grid orthogonality and verticality by steepest descent with the Armijo rule")
        .describe(
            "Moves the free nodes in plan to lower, over the grid quads and column edges they touch, the sum "
            "of F(cos^2) of every quad corner's 3D angle plus `verticality` times F(tan^2) of every column "
            "edge's tilt, F(x) = (x + epsilon^2)^exponent - epsilon^(2 exponent), plus `stiffness` times "
            "each node's squared move in units of the mean edge length. Free nodes: not on the border, a "
            "fault path or a split, beside a fault path only if fault_neighbours is free, and at most "
            "`reach` rings from a quad whose orthogonality is below `threshold` or a column edge tilted "
            "more than `tilt_threshold` degrees (the defaults free every such node). Steepest descent with "
            "the Armijo rule (Pironneau, algorithm 1, without its mesh refinement) on the whole stack; a step "
            "is halved like one that does not lower the objective when it would fold a quad in plan, or take "
            "a quad's orthogonality or a column hexahedron's scaled Jacobian below the worst at the start. "
            "After each round "
            "the nodes land on their own horizon inside their own fault block and the heights are "
            "linearised again; a round that is not better once landed is undone, so the output is never "
            "worse than the input by the objective; with guard, never worse by the grid measures either. "
            "Horizons are evaluated in parallel; the result does not depend on the thread count.")
        .input<GridStack>("grids", "grids mapped to 3D")
        .output<GridStack>("grids", "the same grids, interiors moved")
        .param<double>("verticality", 2.0,
                       "weight of the columns' F(tan^2 tilt) against the corners' F(cos^2): with tilt_epsilon 0.015 "
                       "and the guard (the defaults) it betters, on modelA2, modelA4, modelA5 and folded synthetic "
                       "basins with placement per_horizon, the worst quad, the 5th percentile and the mean of "
                       "orthogonality and the columns' mean and 95th percentile of tilt; more straightens the "
                       "columns further at the corners' expense")
        .range(0, 1e6)
        .param<double>("stiffness", 1e-3, "pull towards the start, per squared mean edge length")
        .range(0, 1e6)
        .param<double>("exponent", 0.5,
                       "of F(x) = (x + epsilon^2)^exponent - epsilon^(2 exponent): 1 the squares (the worst "
                       "corners weigh most), 1/2 with epsilon > 0 a smoothed |x|, which prefers a few bent corners "
                       "and tilted columns to many slightly bent ones (the default: on modelA2 it is the one that "
                       "lowers no quantile of orthogonality)")
        .range(0.5, 8)
        .param<double>("epsilon", 1e-3, "of the corners' F: where the smoothed |x| turns quadratic (a cosine)")
        .range(0, 1)
        .choice_param("corners", corner_choices(), Corners::each,
                      "each: the sum of every corner's F(cos^2); quad: the sum over the quads of F of their "
                      "four corners' cos^2 summed, a smoothed norm per quad that its worst corner (what "
                      "orthogonality measures) follows")
        .param<double>("tilt_epsilon", 0.015,
                       "of the columns' F: where the smoothed |x| turns quadratic (a tangent; 0.015 is 0.86 degrees): "
                       "above it F follows the tilt itself, whose mean the guard keeps from rising (the 95th "
                       "percentile it bounds directly); squares below it spread the straightening")
        .range(0, 1)
        .choice_param("fault_neighbours", neighbour_choices(), Neighbours::automatic,
                      "the nodes beside a fault path: free (they straighten the quads a matched node bent), "
                      "fixed, or auto: free where the faults' walls move between horizons (placement "
                      "per_horizon, whose cut cells the objective checks), fixed where they do not (placement "
                      "shared: the assembler cuts the cells beside a fault path in ways the objective does not "
                      "see, so a move there could invert one: the assembler would then refuse the mesh)")
        .param<double>("threshold", 1.0,
                       "quads whose orthogonality (worst corner, 1 - |θ - 90°|/90°) is below this are straightened")
        .range(0, 1)
        .param<double>("tilt_threshold", 1.0, "column edges tilted more than this (degrees) are straightened")
        .range(0, 90)
        .param<std::int64_t>("reach", 3, "rings of nodes around those quads that move")
        .range(0, 1e6)
        .param<std::int64_t>("rounds", 3, "landings on the horizon (relinearisations)")
        .range(1, 1000)
        .param<std::int64_t>("max_iterations", 30, "descent steps per round")
        .range(1, 1e7)
        .param<bool>("lift", true,
                     "after the descent, each movable corner of the quads it held (the worst, and those within a "
                     "tenth of the way from the worst to 1) moves to where the quads around it are best, their "
                     "worst first: the descent's sum cannot raise the minimum")
        .param<bool>("guard", true,
                     "the grid measures analyzers.quality reports (orthogonality's worst quad, 5th percentile and "
                     "mean; column tilt's mean and 95th percentile) never get worse: no quad above the input's 5th "
                     "percentile may fall below it nor a column edge under its 95th rise past it (an element at its "
                     "bound is held, the rest moves on), the lift spends only what the descent gained, and the last "
                     "round, or a lift, that leaves a measure worse is undone. false: the plain descent, which "
                     "trades them beside dipping faults");
  }

  void run(RunContext& ctx) override {
    const auto& p = ctx.params();
    OrthogonalitySettings settings;
    settings.verticality = p.real("verticality");
    settings.stiffness = p.real("stiffness");
    settings.exponent = p.real("exponent");
    settings.epsilon = p.real("epsilon");
    settings.tilt_epsilon = p.real("tilt_epsilon");
    settings.per_quad = p.choice("corners", corner_choices()) == Corners::quad;
    const Neighbours neighbours = p.choice("fault_neighbours", neighbour_choices());
    const auto& in = *ctx.in<GridStack>("grids");
    settings.free_fault_neighbours =
        neighbours == Neighbours::free || (neighbours == Neighbours::automatic && fault_walls_move(in));
    settings.threshold = p.real("threshold");
    settings.tilt_threshold = p.real("tilt_threshold");
    settings.reach = static_cast<int>(p.integer("reach"));
    settings.rounds = static_cast<int>(p.integer("rounds"));
    settings.max_iterations = static_cast<int>(p.integer("max_iterations"));
    settings.lift = p.boolean("lift");
    settings.guard = p.boolean("guard");
    settings.threads = ctx.threads();
    OrthogonalityReport report;
    auto grids = optimize_orthogonality(in, settings, report);
    char sums[160];
    std::snprintf(sums, sizeof sums, "sum of corner terms %.6g -> %.6g, of column terms %.6g -> %.6g",
                  report.corners_before, report.corners_after, report.columns_before, report.columns_after);
    ctx.info(std::to_string(report.free) + " free nodes, " + sums + " (" + std::to_string(report.iterations) +
             " steps, " + std::to_string(report.halvings) + " step halvings, " + std::to_string(report.holds) +
             " elements held at their bounds, " + std::to_string(report.undone) + " rounds undone, " +
             std::to_string(report.guarded) + " by the guard, " + std::to_string(report.kept) + " landings refused" +
             (report.bounded ? "; the descent bounded by the input's quantiles: the plain one traded" : "") + ")");
    if (settings.lift) {
      char lift[200];
      std::snprintf(lift, sizeof lift, "%zu worst quads lifted in %zu node moves: worst orthogonality %.4f -> %.4f%s",
                    report.lift.quads, report.lift.moves, report.lift.worst_before, report.lift.worst_after,
                    report.lift.undone ? " (undone: a grid measure got worse)" : "");
      ctx.info(lift);
    }
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::optimization

BASINMESH_PLUGIN(optimizers_orthogonality, "1.0", basinmesh::optimization::OrthogonalityOptimizer)
