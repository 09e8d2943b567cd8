// adapters.metric (a planar mesh adapted to functions of x and y by the seed's Hessian metric) and
// adapters.horizon (a horizon's triangulation adapted to its own curvature).
#include "adaptation.hpp"
#include "expression.hpp"
#include "horizon_adaptation.hpp"
#include "p1_error.hpp"

#include <basinmesh/plugin.hpp>

#include <cstdio>
#include <sstream>

namespace basinmesh::adaptation {

const EnumChoices<Intersection>& intersection_choices() {
  static const EnumChoices<Intersection> choices{{"reduction", Intersection::reduction},
                                                 {"seed_rule", Intersection::seed_rule}};
  return choices;
}

class MetricAdapter final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("adapters.metric", "A planar mesh adapted to functions of x and y (Hessian metric)")
        .describe(
            "On each pass every function is sampled at the points, its Hessian recovered (a least-squares "
            "quadratic over each point's ring, or two rings where the ring is short), and the seed's metric made "
            "of it: M = R diag(m) R^T with m_i = min(max(|lambda_i| / error, 1 / h_max^2), 1 / h_min^2), so that "
            "an edge of length 1 in M has an interpolation error about `error`. The metrics of several functions "
            "are intersected (`intersection`). The domain is then remeshed in the metric: its boundary, from "
            "corner to corner (label changes and turns over 20 degrees), divided anew into pieces of metric "
            "length 1; every edge longer than sqrt(2) in the metric split at its midpoint unless a point is "
            "nearer than 1/sqrt(2); edges swapped to the Delaunay property of the metric; splitting and swapping "
            "once more. The output carries each function at its points (point array f, or f1, f2, ...); the "
            "report gives points and triangles per pass and, with error_grid, the L2 error of the P1 field "
            "against the function on that grid of the mesh's bounding square.")
        .input<TriangleMesh2D>("mesh", "a triangle mesh of the domain, its boundary as segments")
        .output<TriangleMesh2D>("mesh", "the adapted mesh, the functions at its points")
        .param<std::string>("function", "", "the function of x and y; several separated by ';'")
        .param<double>("error", 0.01, "the interpolation error an edge of metric length 1 makes")
        .range(1e-12, 1e12)
        .param<double>("h_min", 1e-4, "the smallest edge length the metric asks for")
        .range(1e-12, 1e12)
        .param<double>("h_max", 1.0, "the largest edge length the metric asks for")
        .range(1e-12, 1e12)
        .param<double>("lp", 0,
                       "0: the seed's metric (|H| / error, the L-infinity one); p > 0: |H| det|H|^(-1/(2p+2)) / error, "
                       "the metric that minimises the Lp norm of the error for its number of points (error then sets "
                       "the density, no longer the error)")
        .range(0, 100)
        .param<std::int64_t>("passes", 4, "adaptation passes")
        .range(1, 100)
        .choice_param("intersection", intersection_choices(), Intersection::reduction,
                      "reduction: the largest ellipse inside each metric's unit ellipse (simultaneous reduction); "
                      "seed_rule: on the first metric's axes, the larger weight of each (the seed's min rule on sizes)")
        .param<std::int64_t>("error_grid", 0, "cells per side of the grid the L2 error is reported on (0: none)")
        .range(0, 10000);
  }

  void run(RunContext& ctx) override {
    const auto& p = ctx.params();
    AdaptSettings settings;
    std::istringstream functions(p.string("function"));
    for (std::string f; std::getline(functions, f, ';');)
      if (f.find_first_not_of(" \t") != std::string::npos) settings.functions.push_back(f);
    settings.bounds = {p.real("error"), p.real("h_min"), p.real("h_max"), p.real("lp")};
    settings.passes = static_cast<int>(p.integer("passes"));
    settings.intersection = p.choice("intersection", intersection_choices());
    std::vector<AdaptPass> passes;
    auto mesh = adapt(*ctx.in<TriangleMesh2D>("mesh"), settings, passes);
    for (std::size_t k = 0; k < passes.size(); ++k)
      ctx.info("pass " + std::to_string(k + 1) + ": " + std::to_string(passes[k].points) + " points, " +
               std::to_string(passes[k].triangles) + " triangles (" + std::to_string(passes[k].remesh.boundary_points) +
               " on the boundary, " + std::to_string(passes[k].remesh.midpoints) + " midpoints, " +
               std::to_string(passes[k].remesh.swaps) + " swaps)");
    if (const auto cells = static_cast<int>(p.integer("error_grid")); cells > 0) {
      double lo = mesh.points[0], hi = mesh.points[0];
      for (double v : mesh.points) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      for (std::size_t k = 0; k < settings.functions.size(); ++k) {
        const double error =
            p1_l2_error(mesh, mesh.point_data[k].values, Expression(settings.functions[k]), lo, hi, cells);
        char line[160];
        std::snprintf(line, sizeof line, "%s: L2 error %.6g on a %d x %d grid", mesh.point_data[k].name.c_str(), error,
                      cells, cells);
        ctx.info(line);
      }
    }
    ctx.out("mesh", std::move(mesh));
  }
};

class HorizonAdapter final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("adapters.horizon", "A horizon's triangulation adapted to its curvature")
        .describe(
            "The horizon in plan is remeshed as adapters.metric does, the field being its own height (linear in "
            "its triangles, its Hessian recovered from its nodes) and the metric the seed's: an edge of metric "
            "length 1 deviates about `error` (in z's unit) from the surface. The border and the holes' rims "
            "(fault polygons cut out by triangulators.horizon) are divided anew in the metric; every new point "
            "takes the horizon's height. The report gives the triangles before and after and the largest and "
            "the root-mean-square vertical distance between the new surface and the former nodes. Other "
            "surfaces pass through; the horizon's vertex properties are dropped.")
        .input<BasinModel>("model", "the model holding the horizon")
        .output<BasinModel>("model", "the model, the horizon adapted")
        .param<std::int64_t>("horizon", 0, "the horizon, by its index top to bottom")
        .range(0, 1e6)
        .param<double>("error", 1.0, "the vertical deviation an edge of metric length 1 makes, in z's unit")
        .range(1e-12, 1e12)
        .param<double>("h_min", 1.0, "the smallest edge length the metric asks for")
        .range(1e-12, 1e12)
        .param<double>("h_max", 1000.0, "the largest edge length the metric asks for")
        .range(1e-12, 1e12)
        .param<std::int64_t>("passes", 2, "adaptation passes")
        .range(1, 100);
  }

  void run(RunContext& ctx) override {
    const auto& p = ctx.params();
    auto model = std::make_shared<BasinModel>(*ctx.in<BasinModel>("model"));
    AdaptSettings settings;
    settings.bounds = {p.real("error"), p.real("h_min"), p.real("h_max"), 0};
    settings.passes = static_cast<int>(p.integer("passes"));
    HorizonAdaptReport report;
    auto& horizon = model->horizon(p.integer("horizon"));
    adapt_horizon(horizon, settings, report);
    char numbers[200];
    std::snprintf(numbers, sizeof numbers, "largest vertical distance to its former nodes %.4g, root mean square %.4g",
                  report.max_vertical_error, report.rms_vertical_error);
    ctx.info("horizon " + horizon.name + ": " + std::to_string(report.triangles_before) + " triangles -> " +
             std::to_string(report.triangles_after) + " (" + std::to_string(report.points_after) + " points); " +
             numbers);
    ctx.out("model", std::shared_ptr<const BasinModel>(std::move(model)));
  }
};

}  // namespace basinmesh::adaptation

BASINMESH_PLUGIN(adapters_metric, "1.0", basinmesh::adaptation::MetricAdapter, basinmesh::adaptation::HorizonAdapter)
