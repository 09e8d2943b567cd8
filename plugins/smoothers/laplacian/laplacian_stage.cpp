// smoothers.laplacian: every horizon's interior smoothed in plan, put back on its own horizon.
#include "laplacian_smoothing.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>

namespace basinmesh::smoothing {

const EnumChoices<Weights>& weight_choices() {
  static const EnumChoices<Weights> choices{
      {"uniform", Weights::uniform}, {"cotangent", Weights::cotangent}, {"mean_value", Weights::mean_value}};
  return choices;
}

const EnumChoices<Solver>& solver_choices() {
  static const EnumChoices<Solver> choices{{"direct", Solver::direct},
                                           {"gauss_seidel", Solver::gauss_seidel},
                                           {"conjugate_gradient", Solver::conjugate_gradient},
                                           {"multigrid", Solver::multigrid},
                                           {"eigen_ldlt", Solver::eigen_ldlt}};
  return choices;
}

enum class Neighbours : std::uint8_t { fixed, free };
const EnumChoices<Neighbours>& neighbour_choices() {
  static const EnumChoices<Neighbours> choices{{"fixed", Neighbours::fixed}, {"free", Neighbours::free}};
  return choices;
}

class LaplacianSmoother final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("smoothers.laplacian",
                           "Harmonic smoothing of every horizon grid in plan (Yahiaoui et al., §1.2)")
        .describe(
            "Interior nodes (not on the border, a fault path or a split) move in plan (xy) to the solution of "
            "the Dirichlet Laplace problem whose weights come from the grid's reference triangulation in 3D: "
            "uniform (the 4 grid neighbours, 1 each), cotangent (½ cot of the opposite angles, Yahiaoui et al. "
            "eq. 17-21, assembled per triangle) or mean_value (tan(α/2)/|e|, always positive, not symmetric). "
            "Each quad is triangulated both ways and averaged (both_diagonals), so no diagonal is favoured; "
            "on a rectangular grid the diagonals' cotangent weights are exactly 0 and turn negative with the "
            "slightest shear: clamp_negative sets them to 0 (counted either way). Then every node is put back "
            "straight above or below its new plan position on its own horizon, inside its own fault block. A "
            "step that folds a quad in plan is halved until none does (counted). Solved in plan, not in the "
            "unfolded plane, because the same weights and fixed nodes then give the same plan positions on "
            "every horizon: vertical columns. Solvers: direct (CHOLMOD supernodal Cholesky, LU for "
            "mean_value), eigen_ldlt (Eigen's simplicial LDLT), gauss_seidel (the paper's, stopped on the true "
            "residual), conjugate_gradient (incomplete Cholesky preconditioner; BiCGSTAB for mean_value) and "
            "multigrid (conjugate gradients preconditioned by a geometric multigrid V-cycle on the grid's "
            "9-point stencil, BiCGSTAB for mean_value; the fastest). Horizons are smoothed in parallel.")
        .input<GridStack>("grids", "grids mapped to 3D")
        .output<GridStack>("grids", "the same grids, interiors smoothed")
        .choice_param("weights", weight_choices(), Weights::cotangent, "edge weights")
        .choice_param("solver", solver_choices(), Solver::multigrid,
                      "linear solver (multigrid: the fastest, deterministic by construction; it falls back to "
                      "direct on a horizon where it does not converge)")
        .param<bool>("clamp_negative", true, "set negative cotangent weights to 0")
        .param<bool>("both_diagonals", true, "average each quad's two triangulations")
        .choice_param("fault_neighbours", neighbour_choices(), Neighbours::fixed,
                      "the nodes beside a fault path: fixed (safe: the cut cells keep their inner corners) or "
                      "free (smoothed too; on modelA2 the worst hexahedron goes from 0.038 to 0.059)")
        .param<double>("tolerance", 1e-8, "relative residual the iterative solvers reach")
        .range(1e-14, 1e-1)
        .param<std::int64_t>("max_sweeps", 100000, "Gauss-Seidel sweeps at most")
        .range(1, 1e9);
  }

  void run(RunContext& ctx) override {
    const auto& p = ctx.params();
    SmoothSettings settings;
    settings.weights = p.choice("weights", weight_choices());
    settings.solver = p.choice("solver", solver_choices());
    settings.clamp_negative = p.boolean("clamp_negative");
    settings.both_diagonals = p.boolean("both_diagonals");
    settings.free_fault_neighbours = p.choice("fault_neighbours", neighbour_choices()) == Neighbours::free;
    settings.tolerance = p.real("tolerance");
    settings.max_sweeps = static_cast<int>(p.integer("max_sweeps"));
    settings.threads = ctx.threads();
    SmoothReport report;
    auto grids = smooth_laplacian(*ctx.in<GridStack>("grids"), settings, report);
    char residual[32];
    std::snprintf(residual, sizeof residual, "%.3g", report.residual);
    ctx.info(std::to_string(report.moved) + " nodes smoothed (" + p.string("weights") + ", " + p.string("solver") +
             ", " + std::to_string(report.iterations) + " iterations, relative residual " + residual +
             (report.fallbacks ? ", " + std::to_string(report.fallbacks) + " horizons solved directly instead" : "") +
             "), " + std::to_string(report.negative_weights) + " negative weights" +
             (settings.clamp_negative ? " clamped" : " kept") + ", " + std::to_string(report.backtracks) +
             " step halvings, " + std::to_string(report.kept) + " nodes left in place (off their block)");
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::smoothing

BASINMESH_PLUGIN(smoothers_laplacian, "1.0", basinmesh::smoothing::LaplacianSmoother)
