// aligners.relaxation: border nodes of each column relaxed towards the column's mean plan position.
#include "border_relaxation.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>

namespace basinmesh::alignment {

const EnumChoices<StepRule>& step_rules() {
  static const EnumChoices<StepRule> rules{{"constant", StepRule::constant}, {"dichotomy", StepRule::dichotomy}};
  return rules;
}

class RelaxationAligner final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("aligners.relaxation", "Border nodes aligned across horizons (Yahiaoui et al., §1.3)")
        .describe(
            "For each column of border nodes (node (i,j) of every horizon), the mean plan position over the "
            "horizons; each node moves a fraction `step` (q) of the way to the point of its own horizon's "
            "border nearest that mean, sliding along the border between its neighbours, and the relaxation "
            "repeats (all columns at once) until no node moves more than `tolerance` of a cell. Box corners, "
            "fault junctions and the border nodes beside a junction stay where they are. Reports the iterations and "
            "the border "
            "columns' tilt from vertical before and after. Only border nodes move: the smoother places the "
            "interior.")
        .input<GridStack>("grids", "grids mapped to 3D")
        .output<GridStack>("grids", "the same grids, border columns aligned")
        .choice_param("step_rule", step_rules(), StepRule::constant,
                      "constant: the paper's fixed q; dichotomy: the variable step its conclusion proposes "
                      "(per column the whole way, halved until the column's spread shrinks)")
        .param<double>("step", 0.5, "q: the fraction of the way to the column's mean taken per iteration (constant)")
        .range(0.01, 1)
        .param<double>("tolerance", 1e-3, "stop when no node moves more than this fraction of a cell")
        .range(1e-12, 1)
        .param<std::int64_t>("max_iterations", 200, "iterations at most")
        .range(1, 100000);
  }

  void run(RunContext& ctx) override {
    AlignSettings settings;
    settings.rule = ctx.params().choice("step_rule", step_rules());
    settings.step = ctx.params().real("step");
    settings.tolerance = ctx.params().real("tolerance");
    settings.max_iterations = static_cast<int>(ctx.params().integer("max_iterations"));
    AlignReport report;
    auto grids = align_borders(*ctx.in<GridStack>("grids"), settings, report);
    char buffer[240];
    std::snprintf(buffer, sizeof buffer,
                  "%d iterations (last largest move %.3g m); border column tilt max %.3f -> %.3f deg, mean %.3f -> "
                  "%.3f deg",
                  report.iterations, report.largest_move, report.tilt_before_max, report.tilt_after_max,
                  report.tilt_before_mean, report.tilt_after_mean);
    ctx.info(buffer);
    ctx.out("grids", std::move(grids));
  }
};

}  // namespace basinmesh::alignment

BASINMESH_PLUGIN(aligners_relaxation, "1.0", basinmesh::alignment::RelaxationAligner)
