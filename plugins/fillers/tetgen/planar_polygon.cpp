#include "planar_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace basinmesh::filling {

std::vector<std::array<std::int64_t, 3>> triangulate_planar(const std::vector<std::int64_t>& polygon,
                                                            const VolumeMesh& mesh) {
  const std::size_t n = polygon.size();
  if (n == 3) return {{polygon[0], polygon[1], polygon[2]}};
  // Newell's normal; the polygon is seen along its largest component, (u, v, dropped) right-handed.
  Vec3 normal{0, 0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 a = mesh.point(polygon[k]), b = mesh.point(polygon[(k + 1) % n]);
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  std::size_t drop = 0;
  for (std::size_t d = 1; d < 3; ++d)
    if (std::abs(normal[d]) > std::abs(normal[drop])) drop = d;
  const std::size_t u = (drop + 1) % 3, v = (drop + 2) % 3;
  const double sign = normal[drop] > 0 ? 1.0 : -1.0;
  std::vector<Vec2> q(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 p = mesh.point(polygon[k]);
    q[k] = {p[u], p[v]};
  }
  // Twice the signed area of (a, b, c), positive counter-clockwise as the polygon runs.
  auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    return sign * ((q[b][0] - q[a][0]) * (q[c][1] - q[a][1]) - (q[b][1] - q[a][1]) * (q[c][0] - q[a][0]));
  };
  auto angle = [&](std::size_t at, std::size_t b, std::size_t c) {
    const double x0 = q[b][0] - q[at][0], y0 = q[b][1] - q[at][1], x1 = q[c][0] - q[at][0], y1 = q[c][1] - q[at][1];
    return std::atan2(std::abs(x0 * y1 - y0 * x1), x0 * x1 + y0 * y1);
  };
  // A corner that turns by less than kFlat (radians) is flat: never an ear's tip (a sliver on
  // the box side, its tip a millimetre off the border, on modelA5 at 200 x 200), and a corner that
  // close to an ear's new edge blocks it.
  constexpr double kFlat = 1e-3;
  auto length = [&](std::size_t a, std::size_t b) { return std::hypot(q[b][0] - q[a][0], q[b][1] - q[a][1]); };
  auto left_of = [&](std::size_t a, std::size_t b, std::size_t w) {  // w left of (a, b), or near it
    return cross(a, b, w) >= -kFlat * length(a, b) * length(a, w);
  };
  std::vector<std::size_t> ring(n);
  for (std::size_t k = 0; k < n; ++k) ring[k] = k;
  std::vector<std::array<std::int64_t, 3>> out;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    std::size_t best = m;
    double best_angle = -1;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
      if (!(cross(a, b, c) > kFlat * length(a, b) * length(b, c))) continue;  // reflex or flat: no ear
      bool empty = true;  // no other corner inside the ear or near its new edge (c, a)
      for (const std::size_t w : ring)
        if (w != a && w != b && w != c && left_of(a, b, w) && left_of(b, c, w) && left_of(c, a, w)) {
          empty = false;
          break;
        }
      if (!empty) continue;
      const double smallest = std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
      if (smallest > best_angle) {
        best_angle = smallest;
        best = k;
      }
    }
    if (best == m) throw std::invalid_argument("a fault band's polygon on a box side is not simple");
    out.push_back({polygon[ring[(best + m - 1) % m]], polygon[ring[best]], polygon[ring[(best + 1) % m]]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
  }
  out.push_back({polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]});
  return out;
}

}  // namespace basinmesh::filling
