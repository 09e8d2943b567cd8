// triangulators.delaunay: points and segments to their constrained Delaunay triangulation.
#include "triangulate.hpp"

#include <basinmesh/plugin.hpp>

namespace basinmesh::delaunay {

const EnumChoices<Region>& region_choices() {
  static const EnumChoices<Region> choices{{"hull", Region::hull}, {"parity", Region::parity}};
  return choices;
}

class DelaunayTriangulator final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("triangulators.delaunay", "Points and segments to their constrained Delaunay triangulation")
        .describe(
            "Inserts the points one by one in a biased randomised order sorted along a Hilbert curve, each by a "
            "walk from the last and Lawson flips, the outside of the hull held by ghost triangles; then makes "
            "every segment an edge by flipping the edges it crosses (Sloan) and restores the Delaunay property "
            "around it. Orientation and in-circle tests are exact (a floating-point filter, then expansion "
            "arithmetic), so the result does not depend on rounding: every edge that is no segment has an "
            "empty circumcircle. A point equal to an earlier one is merged into it; a segment through a point "
            "is cut there; a segment given twice is kept once (each counted in the report); segments that "
            "cross are refused, naming both. The triangles around each hole seed, up to the segments, are "
            "removed, and so are the points no triangle keeps (point arrays follow the points).")
        .input<TriangleMesh2D>("graph", "points, segments with their labels, hole seeds")
        .output<TriangleMesh2D>("mesh", "the triangles, counter-clockwise, and the segments as edges")
        .choice_param("region", region_choices(), Region::hull,
                      "hull: the convex hull; parity: the inside of an odd number of closed segment loops (a "
                      "border keeps its inside, a loop within it is a hole without a seed)");
  }

  void run(RunContext& ctx) override {
    TriangulateReport report;
    auto mesh = triangulate(*ctx.in<TriangleMesh2D>("graph"), ctx.params().choice("region", region_choices()), report);
    const auto& r = report.insertion;
    ctx.info(std::to_string(mesh.triangle_count()) + " triangles, " + std::to_string(mesh.point_count()) + " points, " +
             std::to_string(mesh.segment_count()) + " segment edges; " + std::to_string(r.duplicates) +
             " duplicate points merged, " + std::to_string(r.segment_splits) + " segment cuts at points on them, " +
             std::to_string(r.duplicate_segments) + " repeated or empty segments, " + std::to_string(report.carved) +
             " triangles carved, " + std::to_string(report.unused_points) + " points unused");
    if (report.stray_holes > 0)
      ctx.warn(std::to_string(report.stray_holes) + " hole seeds outside the convex hull were ignored");
    ctx.out("mesh", std::move(mesh));
  }
};

}  // namespace basinmesh::delaunay

BASINMESH_PLUGIN(triangulators_delaunay, "1.0", basinmesh::delaunay::DelaunayTriangulator)
