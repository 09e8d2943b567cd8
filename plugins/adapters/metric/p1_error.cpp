#include "p1_error.hpp"

#include "planar_locator.hpp"

#include <algorithm>
#include <cmath>

namespace basinmesh::adaptation {

double p1_l2_error(const TriangleMesh2D& mesh, const std::vector<double>& values, const Expression& f, double lo,
                   double hi, int cells) {
  const delaunay::PlanarLocator locator(mesh.points, mesh.triangles);
  const int n = cells + 1;
  const double h = (hi - lo) / cells;
  std::vector<double> e(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 p{lo + i * h, lo + j * h};
      const double exact = f(p[0], p[1]);
      const double field = locator.interpolate(p, values);
      e[static_cast<std::size_t>(j) * n + i] = std::isnan(field) ? exact : field - exact;  // outside: all of it
    }
  // Exact integral of the square of a linear function over a triangle: area / 6 (sum of squares and of products).
  const auto triangle = [](double a, double b, double c) { return a * a + b * b + c * c + a * b + b * c + c * a; };
  double sum = 0;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const double a = e[static_cast<std::size_t>(j) * n + i], b = e[static_cast<std::size_t>(j) * n + i + 1],
                   c = e[static_cast<std::size_t>(j + 1) * n + i + 1], d = e[static_cast<std::size_t>(j + 1) * n + i];
      sum += triangle(a, b, c) + triangle(a, c, d);
    }
  return std::sqrt(sum * (h * h / 2) / 6);
}

}  // namespace basinmesh::adaptation
