#include "adaptation.hpp"

#include "expression.hpp"
#include "hessian_recovery.hpp"

#include <stdexcept>

namespace basinmesh::adaptation {

namespace {

std::vector<double> sample(const Field& f, const TriangleMesh2D& mesh) {
  std::vector<double> values(mesh.point_count());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = f(mesh.point(i)[0], mesh.point(i)[1]);
  return values;
}

}  // namespace

TriangleMesh2D adapt(const TriangleMesh2D& start, const AdaptSettings& settings, std::vector<AdaptPass>& passes) {
  std::vector<Field> fields;
  for (const auto& text : settings.functions) fields.emplace_back(Expression(text));
  return adapt(start, fields, settings, passes);
}

TriangleMesh2D adapt(const TriangleMesh2D& start, const std::vector<Field>& functions, const AdaptSettings& settings,
                     std::vector<AdaptPass>& passes) {
  if (functions.empty()) throw std::invalid_argument("no function to adapt to");
  if (start.triangle_count() == 0) throw std::invalid_argument("the start mesh has no triangles");
  if (start.segment_count() == 0) throw std::invalid_argument("the start mesh has no boundary segments");
  passes.clear();
  TriangleMesh2D mesh = start;
  for (int pass = 0; pass < settings.passes; ++pass) {
    std::vector<Metric> metric(mesh.point_count());
    for (std::size_t k = 0; k < functions.size(); ++k) {
      const auto hessians = recover_hessians(mesh, sample(functions[k], mesh));
      for (std::size_t i = 0; i < metric.size(); ++i) {
        const Metric m = hessian_metric(hessians[i][0], hessians[i][1], hessians[i][2], settings.bounds);
        metric[i] = k == 0                                             ? m
                    : settings.intersection == Intersection::reduction ? intersect(metric[i], m)
                                                                       : intersect_seed_rule(metric[i], m);
      }
    }
    AdaptPass record;
    auto next = remesh_in_metric(mesh, metric, record.remesh);
    next.crs = mesh.crs;
    mesh = std::move(next);
    record.points = mesh.point_count();
    record.triangles = mesh.triangle_count();
    passes.push_back(record);
  }
  mesh.point_data.clear();
  for (std::size_t k = 0; k < functions.size(); ++k)
    mesh.point_data.push_back(
        {functions.size() == 1 ? std::string("f") : "f" + std::to_string(k + 1), 1, sample(functions[k], mesh)});
  return mesh;
}

}  // namespace basinmesh::adaptation
