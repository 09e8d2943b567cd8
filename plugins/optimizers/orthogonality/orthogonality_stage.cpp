// optimizers.orthogonality: every horizon grid made more orthogonal in 3D (seed 001's steepest descent).
#include "orthogonality_optimizer.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>

namespace basinmesh::optimization {

class OrthogonalityOptimizer final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("optimizers.orthogonality",
                           "Grid orthogonality by steepest descent with the Armijo rule (seed 001)")
        .describe(
            "Moves the free nodes (not on the border, a fault path or a split; beside a fault path only if "
            "fault_neighbours is free; at most `reach` rings from a quad whose orthogonality is below "
            "`threshold`) in plan to lower the sum over the corners of every grid quad of "
            "cos^2 of the corner's 3D angle (to the power `exponent`), plus `stiffness` times the squared "
            "move in units of the mean edge length, which keeps aligned columns together. Steepest descent "
            "with the Armijo rule, the gradient by forward-mode automatic differentiation; a step that "
            "would fold a quad in plan is halved like one that does not lower the objective. After each "
            "round the nodes land on their own horizon inside their own fault block and the heights are "
            "linearised again; a round that is not better once landed is undone, so the output is never "
            "worse than the input by the objective, and never folded. Horizons run in parallel; the result "
            "does not depend on the thread count. Put it after smoothers.laplacian: the smoother aligns "
            "columns, this straightens the corners the matched fault nodes bent.")
        .input<GridStack>("grids", "grids mapped to 3D")
        .output<GridStack>("grids", "the same grids, interiors moved")
        .param<double>("stiffness", 1e-3, "pull towards the start, per squared mean edge length")
        .range(0, 1e6)
        .param<double>("exponent", 1.0, "each corner counts (cos^2)^exponent; above 1 the worst corners weigh more")
        .range(0.5, 8)
        .param<std::string>("fault_neighbours", "fixed",
                            "the nodes beside a fault path: fixed (safe: the cut cells and the fault bands keep their "
                            "corners) or free (on modelA2 per_horizon the worst quad goes from 0.37 to 0.55, but a "
                            "synthetic oblique fault then gets an inverted pyramid, which the assembler refuses)")
        .choices({"fixed", "free"})
        .param<double>("threshold", 0.9,
                       "quads whose orthogonality (worst corner, 1 - |θ - 90°|/90°) is below this are straightened")
        .range(0, 1)
        .param<std::int64_t>("reach", 3, "rings of nodes around those quads that move")
        .range(0, 1e6)
        .param<std::int64_t>("rounds", 3, "landings on the horizon (relinearisations)")
        .range(1, 1000)
        .param<std::int64_t>("max_iterations", 30, "descent steps per round")
        .range(1, 1e7);
  }

  void run(RunContext& ctx) override {
    const auto& p = ctx.params();
    OrthogonalitySettings settings;
    settings.stiffness = p.real("stiffness");
    settings.exponent = p.real("exponent");
    settings.free_fault_neighbours = p.string("fault_neighbours") == "free";
    settings.threshold = p.real("threshold");
    settings.reach = static_cast<int>(p.integer("reach"));
    settings.rounds = static_cast<int>(p.integer("rounds"));
    settings.max_iterations = static_cast<int>(p.integer("max_iterations"));
    settings.threads = ctx.threads();
    OrthogonalityReport report;
    auto grids = optimize_orthogonality(*ctx.in<GridStack>("grids"), settings, report);
    char sums[96];
    std::snprintf(sums, sizeof sums, "sum of corner terms %.6g -> %.6g", report.before, report.after);
    ctx.info(std::to_string(report.free) + " free nodes, " + sums + " (" + std::to_string(report.iterations) +
             " steps, " + std::to_string(report.halvings) + " step halvings, " + std::to_string(report.undone) +
             " rounds undone, " + std::to_string(report.kept) + " landings refused)");
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::optimization

BASINMESH_PLUGIN(optimizers_orthogonality, "1.0", basinmesh::optimization::OrthogonalityOptimizer)
