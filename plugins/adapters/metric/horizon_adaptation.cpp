#include "horizon_adaptation.hpp"

#include "planar_locator.hpp"

#include <cmath>
#include <stdexcept>

namespace basinmesh::adaptation {

namespace {

// The horizon in plan: counter-clockwise triangles, its border edges as segments, z per point.
TriangleMesh2D plan_of(const TriMesh& mesh, std::vector<double>& z) {
  TriangleMesh2D plan;
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    plan.points.insert(plan.points.end(), {p[0], p[1]});
    z.push_back(p[2]);
  }
  for (const auto f : mesh.faces()) {
    std::int32_t v[3];
    int k = 0;
    for (const auto h : mesh.fv_range(f)) v[k++] = h.idx();
    const Vec2 a = plan.point(static_cast<std::size_t>(v[0])), b = plan.point(static_cast<std::size_t>(v[1])),
               c = plan.point(static_cast<std::size_t>(v[2]));
    if ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0) std::swap(v[1], v[2]);
    plan.triangles.insert(plan.triangles.end(), {v[0], v[1], v[2]});
  }
  for (const auto h : mesh.halfedges())
    if (mesh.is_boundary(h))
      plan.segments.insert(plan.segments.end(), {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()});
  return plan;
}

}  // namespace

void adapt_horizon(Surface& horizon, const AdaptSettings& settings, HorizonAdaptReport& report) {
  report = {};
  std::vector<double> z;
  const TriangleMesh2D plan = plan_of(horizon.mesh, z);
  if (plan.triangle_count() == 0) throw std::invalid_argument("horizon " + horizon.name + " has no triangles");
  if (plan.segment_count() == 0) throw std::invalid_argument("horizon " + horizon.name + " has no border");
  report.triangles_before = plan.triangle_count();
  const delaunay::PlanarLocator on_horizon(plan.points, plan.triangles);
  const Field height = [&](double x, double y) { return on_horizon.interpolate({x, y}, z, true); };
  const auto adapted = adapt(plan, {height}, settings, report.passes);
  const auto& new_z = adapted.point_data[0].values;
  for (double v : new_z)
    if (std::isnan(v)) throw std::logic_error("adapters.horizon: a new point of horizon " + horizon.name + " left it");
  report.triangles_after = adapted.triangle_count();
  report.points_after = adapted.point_count();
  // The new surface against the former nodes.
  const delaunay::PlanarLocator on_adapted(adapted.points, adapted.triangles);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double s = on_adapted.interpolate(plan.point(i), new_z, true);
    if (std::isnan(s)) continue;  // a border node the new border cuts off, by rounding
    const double d = std::abs(s - z[i]);
    report.max_vertical_error = std::max(report.max_vertical_error, d);
    sum += d * d;
    ++count;
  }
  report.rms_vertical_error = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0;
  TriMesh out;
  std::vector<OpenMesh::VertexHandle> vertex(adapted.point_count());
  for (std::size_t i = 0; i < adapted.point_count(); ++i)
    vertex[i] = out.add_vertex({adapted.points[2 * i], adapted.points[2 * i + 1], new_z[i]});
  for (std::size_t t = 0; t < adapted.triangle_count(); ++t)
    out.add_face(vertex[adapted.triangles[3 * t]], vertex[adapted.triangles[3 * t + 1]],
                 vertex[adapted.triangles[3 * t + 2]]);
  horizon.mesh = out;
  horizon.face_part.assign(horizon.mesh.n_faces(), 0);
  horizon.edge_tag.assign(horizon.mesh.n_edges(), BorderTag{});
  horizon.vertex_arrays.clear();
}

}  // namespace basinmesh::adaptation
