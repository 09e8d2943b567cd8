// triangulators.delaunay (points and segments to their constrained Delaunay triangulation) and
// triangulators.from_boundary (a mesh of the region a boundary bounds, sized by it).
#include "boundary_mesh.hpp"
#include "horizon_triangulation.hpp"

#include <basinmesh/plugin.hpp>

#include <cmath>
#include <cstdio>

namespace basinmesh::delaunay {

const EnumChoices<Region>& region_choices() {
  static const EnumChoices<Region> choices{{"hull", Region::hull}, {"parity", Region::parity}};
  return choices;
}

// The hole seeds that carved nothing, as both carving stages report them.
void warn_about_seeds(RunContext& ctx, const TriangulateReport& report) {
  if (report.stray_holes > 0)
    ctx.warn(std::to_string(report.stray_holes) + " hole seeds outside the convex hull were ignored");
  if (report.seeds_on_segments > 0)
    ctx.warn(std::to_string(report.seeds_on_segments) +
             " hole seeds on a segment were ignored (which side is the hole?)");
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
    warn_about_seeds(ctx, report);
    ctx.out("mesh", std::move(mesh));
  }
};

class BoundaryMesher final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("triangulators.from_boundary",
                           "A triangle mesh of the region a boundary bounds, sized by the boundary's points")
        .describe(
            "The automatic triangulation of Pironneau and Hecht: the boundary points and segments are "
            "triangulated (as triangulators.delaunay does), each boundary point weighs the mean length of its "
            "segments, and every edge of the region longer than split_ratio times the mean weight of its ends "
            "gets its midpoint, weighing that mean, unless a point is nearer to it than half that length; again "
            "until no edge is split (or a pass adds fewer than 0.1 % of the points: edges whose midpoints would "
            "crowd a point). Then each inserted point moves, `smoothing` times, to the mean of its neighbours "
            "when no triangle around it would turn, and the triangles whose smallest angle is below min_angle "
            "get their circumcentre (up to 8 rounds; a circumcentre outside the region is left out). The "
            "boundary is kept as given: no point is added on a segment. The point array `h` is each point's "
            "weight; the report gives the smallest angle and how many triangles are below the target.")
        .input<TriangleMesh2D>("graph", "boundary points and segments, with their labels, and hole seeds")
        .output<TriangleMesh2D>("mesh", "the mesh, the boundary's segments as edges")
        .choice_param("region", region_choices(), Region::parity,
                      "parity: the inside of an odd number of closed segment loops; hull: the convex hull (then "
                      "hole seeds mark the holes)")
        .param<double>("split_ratio", std::sqrt(2.0),
                       "an edge longer than this times its ends' mean weight is split: 1 is the seed's rule (edges "
                       "between half the weight and the weight, about twice the points), sqrt(2) bamg's bound on a "
                       "unit edge (edges about one weight long: the unit square with 500 points per side gets "
                       "290,481 points, FreeFEM's buildmesh 297,290)")
        .range(1, 4)
        .param<std::int64_t>("smoothing", 3, "passes of moving each inserted point to the mean of its neighbours")
        .range(0, 100)
        .param<double>("min_angle", 20, "triangles with a smaller angle get their circumcentre")
        .range(0, 30)
        .unit("degrees");
  }

  void run(RunContext& ctx) override {
    const auto& p = ctx.params();
    BoundaryMeshSettings settings;
    settings.split_ratio = p.real("split_ratio");
    settings.smoothing = static_cast<int>(p.integer("smoothing"));
    settings.min_angle = p.real("min_angle");
    BoundaryMeshReport report;
    auto mesh =
        mesh_from_boundary(*ctx.in<TriangleMesh2D>("graph"), p.choice("region", region_choices()), settings, report);
    char angle[64];
    std::snprintf(angle, sizeof angle, "%.2f", report.min_angle);
    ctx.info(std::to_string(mesh.triangle_count()) + " triangles, " + std::to_string(mesh.point_count()) + " points (" +
             std::to_string(report.midpoints) + " midpoints in " + std::to_string(report.split_passes) + " passes, " +
             std::to_string(report.circumcentres) + " circumcentres); smallest angle " + angle + " degrees");
    warn_about_seeds(ctx, report.triangulation);
    if (report.below_angle > 0)
      ctx.warn(std::to_string(report.below_angle) + " triangles have an angle below " +
               std::to_string(static_cast<int>(settings.min_angle)) +
               " degrees (their circumcentres fell outside the region)");
    ctx.out("mesh", std::move(mesh));
  }
};

class HorizonTriangulator final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("triangulators.horizon",
                           "A horizon triangulated anew from its nodes, with closed fault polygons as holes")
        .describe(
            "The horizon's nodes (a surface grid's, from readers.irap_binary and the other grid readers) and the "
            "vertices of every closed polygon (fault polygons: the heave outline on the horizon) form a "
            "constrained Delaunay triangulation whose segments are the horizon's border and the polygons; a node "
            "opposite a polygon edge and nearer to it than `clearance` times the node's mean spacing is left out "
            "(it would make a sliver), and the triangles inside a polygon are removed. The polygon vertices "
            "take the horizon's z, linear in its own triangles; their own z is only compared. Open polylines are "
            "skipped (counted). Polygons that cross each other or the border are cut where they cross; a "
            "crossing too flat to cut, or a polygon point outside the horizon's triangles, is refused, naming "
            "the polygon. Other surfaces pass through; the horizon's vertex properties are "
            "dropped (its nodes are no longer all there).")
        .input<BasinModel>("model", "the model holding the horizon")
        .input<PolylineSet>("polygons", "closed fault polygons on the horizon (readers.polygons_*)")
        .output<BasinModel>("model", "the model, the horizon triangulated with the polygons as holes")
        .param<std::int64_t>("horizon", 0, "the horizon, by its index top to bottom")
        .range(0, 1e6)
        .param<double>("clearance", 0.5, "nodes nearer a polygon edge than this times their spacing are dropped")
        .range(0, 10);
  }

  void run(RunContext& ctx) override {
    auto model = std::make_shared<BasinModel>(*ctx.in<BasinModel>("model"));
    HorizonTriangulationReport report;
    auto& horizon = model->horizon(ctx.params().integer("horizon"));
    triangulate_horizon(horizon, *ctx.in<PolylineSet>("polygons"), ctx.params().real("clearance"), report);
    char numbers[200];
    std::snprintf(
        numbers, sizeof numbers,
        "smallest angle in plan %.2f degrees; dropped nodes at most %.3g from the surface; the polygons' own z "
        "up to %.3g from the horizon's",
        report.min_angle, report.max_vertical_distance, report.max_polygon_z_offset);
    ctx.info("horizon " + horizon.name + ": " + std::to_string(horizon.mesh.n_vertices()) + " vertices, " +
             std::to_string(horizon.mesh.n_faces()) + " triangles, " + std::to_string(report.polygons) +
             " polygons as holes (" + std::to_string(report.nodes_in_holes) + " nodes inside them, " +
             std::to_string(report.nodes_dropped) + " beside them dropped); " + numbers);
    if (report.skipped_open > 0) ctx.warn(std::to_string(report.skipped_open) + " open polylines were skipped");
    ctx.out("model", std::shared_ptr<const BasinModel>(std::move(model)));
  }
};

}  // namespace basinmesh::delaunay

BASINMESH_PLUGIN(triangulators_delaunay, "1.0", basinmesh::delaunay::DelaunayTriangulator,
                 basinmesh::delaunay::BoundaryMesher, basinmesh::delaunay::HorizonTriangulator)
