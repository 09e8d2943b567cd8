#include "mesh_quality.hpp"

#include "surface_distance.hpp"

#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/grid_quality.hpp>
#include <basinmesh/data/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>
#include <unordered_map>

namespace basinmesh::quality {
namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

using vec3::dot, vec3::minus, vec3::norm;

// An interior face seen from the first of its two cells: Newell's normal (outward from that cell, twice
// the area) and the mean of its nodes.
struct Face {
  Vec3 normal, centre;

  // Degrees between the line joining the two cell centres and the face normal.
  [[nodiscard]] double non_orthogonality(const Vec3& from, const Vec3& to) const {
    const Vec3 d = minus(to, from);
    const double cosine = dot(d, normal) / (norm(d) * norm(normal));
    return std::acos(std::clamp(cosine, -1.0, 1.0)) * kDegree;
  }

  // The two-point flux approximation with half transmissibilities T_i = A n.(c_f - x_i) / |c_f - x_i|^2
  // and T = (1/T_i + 1/T_j)^-1 (what Eclipse-style simulators compute) against the exact flux A n.g of a
  // linear pressure field with gradient g: the error |g.(T d - A n)| / (A |g|), d = x_j - x_i, at its worst
  // over the directions of g, |T d - A n| / A. 0 on a K-orthogonal pair of cells, sin(shear) on a sheared
  // column; 1 when a centre lies beyond the face and the face carries nothing (T set to 0).
  [[nodiscard]] double two_point_flux_error(const Vec3& from, const Vec3& to) const {
    const double area = norm(normal) / 2;
    const Vec3 unit{normal[0] / (2 * area), normal[1] / (2 * area), normal[2] / (2 * area)};
    const Vec3 a = minus(centre, from), b = minus(centre, to), d = minus(to, from);
    const double half_from = area * dot(unit, a) / dot(a, a), half_to = -area * dot(unit, b) / dot(b, b);
    const double t = half_from > 0 && half_to > 0 ? 1 / (1 / half_from + 1 / half_to) : 0.0;
    return norm(Vec3{t * d[0] - area * unit[0], t * d[1] - area * unit[1], t * d[2] - area * unit[2]}) / area;
  }
};

void add(QualityReport& report, std::string name, std::string unit, std::vector<double> values, double low, double high,
         int bins) {
  Metric m{std::move(name), std::move(unit), std::move(values), {}};
  m.summary = QualityReport::summarize(m.values, low, high, bins);
  report.metrics.push_back(std::move(m));
}

}  // namespace

void measure_mesh(const VolumeMesh& mesh, QualityReport& report, CellQuality& per_cell) {
  const std::size_t n = mesh.cell_count();
  per_cell.scaled_jacobian.assign(n, 0.0);
  per_cell.face_non_orthogonality.assign(n, 0.0);
  per_cell.tpfa_flux_error.assign(n, 0.0);
  std::map<CellType, std::vector<double>> by_type;
  std::map<CellType, double> volume_by_type;
  std::vector<Vec3> centre(n);
  std::size_t inverted = 0;
  double volume = 0;
  std::vector<Vec3> corners(8);
  for (std::size_t c = 0; c < n; ++c) {
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    const int k = node_count(type);
    Vec3 mid{0, 0, 0};
    for (int q = 0; q < k; ++q) {
      corners[static_cast<std::size_t>(q)] =
          mesh.point(mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c] + q)]);
      for (int d = 0; d < 3; ++d) mid[d] += corners[static_cast<std::size_t>(q)][d] / k;
    }
    centre[c] = mid;
    const std::span<const Vec3> view(corners.data(), static_cast<std::size_t>(k));
    const double sj = scaled_jacobian(type, view);
    const double v = cell_volume(type, view);
    per_cell.scaled_jacobian[c] = sj;
    by_type[type].push_back(sj);
    volume_by_type[type] += v;
    volume += v;
    if (!(sj > 0) || !(v > 0)) ++inverted;
  }
  report.scalars["cells"] = static_cast<double>(n);
  report.scalars["points"] = static_cast<double>(mesh.point_count());
  report.scalars["inverted_cells"] = static_cast<double>(inverted);
  report.scalars["volume"] = volume;
  // Counts under fixed bounds: two variants with the same minimum still differ in how many poor cells they have.
  for (const auto& [name, bound] : {std::pair{"0.2", 0.2}, {"0.3", 0.3}, {"0.5", 0.5}})
    report.scalars[std::string("cells_with_scaled_jacobian_below_") + name] =
        static_cast<double>(std::count_if(per_cell.scaled_jacobian.begin(), per_cell.scaled_jacobian.end(),
                                          [below = bound](double v) { return v < below; }));
  for (const auto& [type, values] : by_type) {
    const std::string name(to_string(type));
    report.scalars["cells." + name] = static_cast<double>(values.size());
    add(report, "scaled_jacobian." + name, "", values, -1.0, 1.0, 40);
  }
  const double hexes =
      by_type.count(CellType::hexahedron) ? static_cast<double>(by_type[CellType::hexahedron].size()) : 0;
  report.scalars["hex_fraction_by_count"] = n ? hexes / static_cast<double>(n) : 0.0;
  report.scalars["hex_fraction_by_volume"] = volume > 0 ? volume_by_type[CellType::hexahedron] / volume : 0.0;

  // Interior faces, matched by their sorted nodes: non-orthogonality and the two-point flux error.
  struct Seen {
    std::size_t cell;
    Vec3 normal, centre;
  };
  std::unordered_map<std::string, Seen> open;
  std::vector<double> non_orthogonality, flux_error;
  for (std::size_t c = 0; c < n; ++c) {
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    for (const auto& face : cell_faces(type)) {
      std::vector<std::int64_t> ids;
      Vec3 mid{0, 0, 0}, normal{0, 0, 0};
      for (const int q : face) ids.push_back(mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c] + q)]);
      for (std::size_t q = 0; q < ids.size(); ++q) {  // Newell's normal: any planar-ish polygon, twice its area
        const Vec3 a = mesh.point(ids[q]), b = mesh.point(ids[(q + 1) % ids.size()]);
        normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
        normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
        for (int d = 0; d < 3; ++d) mid[d] += a[d] / static_cast<double>(ids.size());
      }
      std::sort(ids.begin(), ids.end());
      std::string key(reinterpret_cast<const char*>(ids.data()), ids.size() * sizeof(std::int64_t));
      const auto it = open.find(key);
      if (it == open.end()) {
        open.emplace(std::move(key), Seen{c, normal, mid});
        continue;
      }
      const Face f{it->second.normal, it->second.centre};
      const double angle = f.non_orthogonality(centre[it->second.cell], centre[c]);
      non_orthogonality.push_back(angle);
      flux_error.push_back(f.two_point_flux_error(centre[it->second.cell], centre[c]));
      for (const std::size_t cell : {c, it->second.cell}) {
        per_cell.face_non_orthogonality[cell] = std::max(per_cell.face_non_orthogonality[cell], angle);
        per_cell.tpfa_flux_error[cell] = std::max(per_cell.tpfa_flux_error[cell], flux_error.back());
      }
      open.erase(it);
    }
  }
  add(report, "face_non_orthogonality", "deg", std::move(non_orthogonality), 0.0, 90.0, 18);
  add(report, "tpfa_flux_error", "", std::move(flux_error), 0.0, 1.0, 20);
}

void measure_grids(const GridStack& grids, QualityReport& report) {
  GridQuality q = grid_quality(grids);
  // Fidelity: every node and split copy against its own horizon's triangles (a node that left its horizon,
  // or landed on the other lip of a fault, shows here).
  std::vector<double> distance;
  if (grids.unfolded)
    for (std::size_t h = 0; h < grids.horizons.size() && h < grids.unfolded->horizons.size(); ++h) {
      const UnfoldedHorizon& u = grids.unfolded->horizons[h];
      const SurfaceDistance to_horizon(u.xyz, u.triangle_xyz);
      const HorizonGrid& g = grids.horizons[h];
      for (const auto& p : g.xyz) distance.push_back(to_horizon(p));
      for (const auto& copy : g.splits) distance.push_back(to_horizon(copy.xyz));
    }
  add(report, "orthogonality", "", std::move(q.orthogonality), 0.0, 1.0, 20);
  add(report, "xy_angle_deviation", "deg", std::move(q.xy_angle_deviation), 0.0, 90.0, 18);
  add(report, "column_tilt", "deg", std::move(q.column_tilt), 0.0, 90.0, 18);
  if (!distance.empty()) add(report, "node_to_horizon_distance", "m", std::move(distance), 0.0, 1.0, 20);
}

}  // namespace basinmesh::quality
