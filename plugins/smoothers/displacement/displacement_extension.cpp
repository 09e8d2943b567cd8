#include "displacement_extension.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace basinmesh::smoothing {

std::vector<double> extend_displacement(const TriangleMesh2D& mesh, const std::vector<double>& displacement,
                                        const std::vector<std::uint8_t>& fixed, double lambda,
                                        DisplacementReport& report) {
  const auto n = mesh.point_count();
  if (displacement.size() != 2 * n || fixed.size() != n)
    throw std::invalid_argument("a displacement needs 2 values and a fixed flag per point (" + std::to_string(n) +
                                " points)");
  report = {};
  // Every connected part of the mesh needs a fixed point, else its system is singular.
  std::vector<std::int64_t> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = static_cast<std::int64_t>(i);
  const auto find = [&](std::int64_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 1; k < 3; ++k) root[find(mesh.triangles[3 * t + k])] = find(mesh.triangles[3 * t]);
  std::vector<std::uint8_t> anchored(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i] != 0) anchored[find(static_cast<std::int64_t>(i))] = 1;
  for (std::size_t i = 0; i < n; ++i)
    if (anchored[find(static_cast<std::int64_t>(i))] == 0)
      throw std::invalid_argument("point " + std::to_string(i) +
                                  " is in a part of the mesh where no displacement is given: nothing holds it");
  // Unknowns: the two components of every free point, numbered in point order.
  std::vector<std::int64_t> unknown(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i] == 0) unknown[i] = static_cast<std::int64_t>(report.free++);
  report.fixed = n - report.free;
  std::vector<double> v = displacement;
  if (report.free > 0) {
    // The matrix in compressed columns built in place: column 2u + s holds, for every free neighbour u'
    // of free point u (itself included, sorted), rows 2u' and 2u' + 1. Triplets would take 36 per
    // triangle: 340 MB at 290,000 points.
    std::vector<std::vector<std::int32_t>> near(report.free);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int i = 0; i < 3; ++i) {
        const std::int64_t u = unknown[mesh.triangles[3 * t + i]];
        if (u < 0) continue;
        for (int j = 0; j < 3; ++j)
          if (const std::int64_t w = unknown[mesh.triangles[3 * t + j]]; w >= 0)
            near[u].push_back(static_cast<std::int32_t>(w));
      }
    const auto size = static_cast<Eigen::Index>(2 * report.free);
    std::vector<Eigen::Index> outer(static_cast<std::size_t>(size) + 1, 0);
    for (std::size_t u = 0; u < report.free; ++u) {
      std::sort(near[u].begin(), near[u].end());
      near[u].erase(std::unique(near[u].begin(), near[u].end()), near[u].end());
      for (int column = 0; column < 2; ++column)
        outer[2 * u + column + 1] = outer[2 * u + column] + static_cast<Eigen::Index>(2 * near[u].size());
    }
    std::vector<Eigen::Index> inner(static_cast<std::size_t>(outer.back()));
    std::vector<double> values(inner.size(), 0.0);
    for (std::size_t u = 0; u < report.free; ++u)
      for (int column = 0; column < 2; ++column)
        for (std::size_t k = 0; k < near[u].size(); ++k)
          for (int row = 0; row < 2; ++row)
            inner[static_cast<std::size_t>(outer[2 * u + column]) + 2 * k + row] = 2 * near[u][k] + row;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const std::int32_t* p = &mesh.triangles[3 * t];
      const Vec2 a = mesh.point(p[0]), b = mesh.point(p[1]), c = mesh.point(p[2]);
      const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (twice <= 0) throw std::invalid_argument("triangle " + std::to_string(t) + " is not counter-clockwise");
      // Gradients of the three barycentric functions (constant on the triangle).
      const double g[3][2] = {{(b[1] - c[1]) / twice, (c[0] - b[0]) / twice},
                              {(c[1] - a[1]) / twice, (a[0] - c[0]) / twice},
                              {(a[1] - b[1]) / twice, (b[0] - a[0]) / twice}};
      const double area = twice / 2;
      for (int j = 0; j < 3; ++j)
        for (int s = 0; s < 2; ++s) {
          const std::int64_t column = unknown[p[j]];
          for (int i = 0; i < 3; ++i)
            for (int r = 0; r < 2; ++r) {
              const std::int64_t row = unknown[p[i]];
              if (row < 0) continue;
              // grad(phi_i e_r) : grad(phi_j e_s) + lambda div(phi_i e_r) div(phi_j e_s)
              const double k =
                  area * ((r == s ? g[i][0] * g[j][0] + g[i][1] * g[j][1] : 0.0) + lambda * g[i][r] * g[j][s]);
              if (column < 0) {
                rhs(static_cast<Eigen::Index>(2 * row + r)) -= k * displacement[2 * static_cast<std::size_t>(p[j]) + s];
                continue;
              }
              const auto& list = near[column];
              const auto at = std::lower_bound(list.begin(), list.end(), static_cast<std::int32_t>(row)) - list.begin();
              values[static_cast<std::size_t>(outer[2 * column + s]) + 2 * static_cast<std::size_t>(at) + r] += k;
            }
        }
    }
    const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::ColMajor, Eigen::Index>> mapped(
        size, size, outer.back(), outer.data(), inner.data(), values.data());
    const Eigen::SparseMatrix<double> matrix = mapped;
    // CHOLMOD's supernodal Cholesky, as smoothers.laplacian's direct solver.
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver(matrix);
    if (solver.info() != Eigen::Success) throw std::runtime_error("the displacement system could not be factorised");
    const Eigen::VectorXd x = solver.solve(rhs);
    for (std::size_t i = 0; i < n; ++i)
      if (unknown[i] >= 0) {
        v[2 * i] = x(static_cast<Eigen::Index>(2 * unknown[i]));
        v[2 * i + 1] = x(static_cast<Eigen::Index>(2 * unknown[i] + 1));
      }
  }
  // How the triangles fare when moved: the smallest ratio of new to old area.
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::int32_t* p = &mesh.triangles[3 * t];
    Vec2 q[3];
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::size_t>(p[k]);
      q[k] = {mesh.points[2 * i] + v[2 * i], mesh.points[2 * i + 1] + v[2 * i + 1]};
    }
    const Vec2 a = mesh.point(p[0]), b = mesh.point(p[1]), c = mesh.point(p[2]);
    const double before = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    const double after = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    if (after / before < report.min_area_ratio) {
      report.min_area_ratio = after / before;
      report.worst_triangle = static_cast<std::int64_t>(t);
    }
  }
  return v;
}

}  // namespace basinmesh::smoothing
