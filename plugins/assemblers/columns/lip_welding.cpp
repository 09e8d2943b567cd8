#include "lip_welding.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace basinmesh::assembly {

WeldReport weld_crossing_lips(std::vector<ColumnCell>& cells,
                              std::unordered_map<std::size_t, std::vector<std::int64_t>>& pillars, double tolerance,
                              VolumeMesh& mesh) {
  auto z = [&](std::int64_t id) { return mesh.points[static_cast<std::size_t>(id) * 3 + 2]; };
  std::vector<std::int64_t> lead(mesh.point_count());
  std::iota(lead.begin(), lead.end(), 0);
  auto find = [&](std::int64_t v) {
    while (lead[static_cast<std::size_t>(v)] != v) v = lead[static_cast<std::size_t>(v)];
    return v;
  };
  WeldReport report;
  for (const auto& [key, list] : wall_rungs(cells))
    for (std::size_t r = 0; r < list.size(); ++r)
      for (std::size_t s = r + 1; s < list.size(); ++s) {
        const auto& [a1, b1] = list[r];
        const auto& [a2, b2] = list[s];
        if (a1 == a2 || b1 == b2) continue;  // rungs that meet at a pillar do not cross
        if ((z(a1) - z(a2)) * (z(b1) - z(b2)) >= 0) continue;
        if (std::max(std::abs(z(a1) - z(a2)), std::abs(z(b1) - z(b2))) > tolerance) {
          char buffer[300];
          std::snprintf(buffer, sizeof buffer,
                        "two lips cross on a fault between grid nodes %zu and %zu (z %.6g then %.6g against %.6g then "
                        "%.6g), farther apart than the weld tolerance %.4g: the throw changes by more than a layer "
                        "over one cell; refine the grid (not supported yet otherwise)",
                        key.first, key.second, z(a1), z(b1), z(a2), z(b2), tolerance);
          throw std::invalid_argument(buffer);
        }
        for (const auto& [p, q] : {std::pair{a1, a2}, std::pair{b1, b2}}) {
          const std::int64_t x = find(p), y = find(q);
          if (x == y) continue;
          lead[static_cast<std::size_t>(std::max(x, y))] = std::min(x, y);
          ++report.pairs;
        }
      }
  if (report.pairs == 0) return report;
  // Every welded group at its mean.
  std::map<std::int64_t, std::vector<std::int64_t>> groups;
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(lead.size()); ++v)
    if (find(v) != v || lead[static_cast<std::size_t>(v)] != v) groups[find(v)].push_back(v);
  for (auto& [root, members] : groups) {
    members.push_back(root);
    Vec3 mean{0, 0, 0};
    for (const auto m : members)
      for (int d = 0; d < 3; ++d)
        mean[d] += mesh.points[static_cast<std::size_t>(m) * 3 + d] / static_cast<double>(members.size());
    for (const auto m : members) {
      const double* p = &mesh.points[static_cast<std::size_t>(m) * 3];
      report.largest_move = std::max(report.largest_move, std::hypot(p[0] - mean[0], p[1] - mean[1], p[2] - mean[2]));
    }
    for (int d = 0; d < 3; ++d) mesh.points[static_cast<std::size_t>(root) * 3 + d] = mean[d];
  }
  for (auto& c : cells)
    for (int k = 0; k < c.corners; ++k) {
      c.up[k] = find(c.up[k]);
      c.down[k] = find(c.down[k]);
    }
  for (auto& [n, ids] : pillars) {
    for (auto& id : ids) id = find(id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  }
  return report;
}

}  // namespace basinmesh::assembly
