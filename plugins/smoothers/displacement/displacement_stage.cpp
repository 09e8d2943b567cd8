// smoothers.displacement: a planar mesh moved by a displacement given on some of its points, extended
// to the others by the elastic system of seed 001.
#include "displacement_extension.hpp"

#include <basinmesh/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace basinmesh::smoothing {

class DisplacementSmoother final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("smoothers.displacement",
                           "A planar mesh moved by a displacement given on its moving boundary")
        .describe(
            "The point array `array` (2 components) gives the displacement where it is finite (the moving "
            "boundary, or any points held) and NaN where it is to be found. The free points' displacement v "
            "solves -Laplace(v) - lambda grad(div v) = 0 (seed 001 section 3.1; P1 finite elements, a sparse "
            "Cholesky solve): lambda 0 moves each component harmonically, larger values resist compression as "
            "an elastic body does. The points are moved by v and the array holds v everywhere. A displacement "
            "that would turn a triangle over is refused, naming the triangle: nothing is moved.")
        .input<TriangleMesh2D>("mesh", "the mesh, with the displacement array")
        .output<TriangleMesh2D>("mesh", "the mesh moved, the displacement filled in")
        .param<std::string>("array", "displacement", "the point array holding the displacement")
        .param<double>("lambda", 1.0, "the weight of grad(div v)")
        .range(0, 1e9);
  }

  void run(RunContext& ctx) override {
    auto mesh = *ctx.in<TriangleMesh2D>("mesh");
    const auto& name = ctx.params().string("array");
    const auto array = std::find_if(mesh.point_data.begin(), mesh.point_data.end(),
                                    [&](const NamedArray& a) { return a.name == name; });
    if (array == mesh.point_data.end() || array->components != 2)
      throw std::invalid_argument("the mesh has no point array '" + name + "' of 2 components");
    std::vector<std::uint8_t> fixed(mesh.point_count());
    std::vector<double> given = array->values;
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      fixed[i] = std::isfinite(given[2 * i]) && std::isfinite(given[2 * i + 1]) ? 1 : 0;
      if (fixed[i] == 0) given[2 * i] = given[2 * i + 1] = 0;
    }
    DisplacementReport report;
    const auto v = extend_displacement(mesh, given, fixed, ctx.params().real("lambda"), report);
    if (report.min_area_ratio <= 0) {
      const std::int32_t* p = &mesh.triangles[3 * static_cast<std::size_t>(report.worst_triangle)];
      char where[120];
      std::snprintf(where, sizeof where, "(%.6g, %.6g)",
                    (mesh.point(p[0])[0] + mesh.point(p[1])[0] + mesh.point(p[2])[0]) / 3,
                    (mesh.point(p[0])[1] + mesh.point(p[1])[1] + mesh.point(p[2])[1]) / 3);
      throw std::invalid_argument("the displacement turns triangle " + std::to_string(report.worst_triangle) + " at " +
                                  where + " over: nothing was moved (a smaller step, or more lambda)");
    }
    for (std::size_t i = 0; i < mesh.points.size(); ++i) mesh.points[i] += v[i];
    array->values = v;
    char ratio[80];
    std::snprintf(ratio, sizeof ratio, "%.4g", report.min_area_ratio);
    ctx.info(std::to_string(report.free) + " points moved by the extension, " + std::to_string(report.fixed) +
             " given; the smallest triangle area ratio, new over old, " + ratio);
    ctx.out("mesh", std::move(mesh));
  }
};

}  // namespace basinmesh::smoothing

BASINMESH_PLUGIN(smoothers_displacement, "1.0", basinmesh::smoothing::DisplacementSmoother)
