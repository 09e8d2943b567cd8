#include "displacement_extension.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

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
    const auto size = static_cast<Eigen::Index>(2 * report.free);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(mesh.triangle_count() * 36);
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
      for (int i = 0; i < 3; ++i)
        for (int r = 0; r < 2; ++r) {
          const std::int64_t row = unknown[p[i]];
          if (row < 0) continue;
          for (int j = 0; j < 3; ++j)
            for (int s = 0; s < 2; ++s) {
              // grad(phi_i e_r) : grad(phi_j e_s) + lambda div(phi_i e_r) div(phi_j e_s)
              const double k =
                  area * ((r == s ? g[i][0] * g[j][0] + g[i][1] * g[j][1] : 0.0) + lambda * g[i][r] * g[j][s]);
              const std::int64_t column = unknown[p[j]];
              if (column >= 0)
                entries.emplace_back(static_cast<Eigen::Index>(2 * row + r), static_cast<Eigen::Index>(2 * column + s),
                                     k);
              else
                rhs(static_cast<Eigen::Index>(2 * row + r)) -= k * displacement[2 * static_cast<std::size_t>(p[j]) + s];
            }
        }
    }
    Eigen::SparseMatrix<double> matrix(size, size);
    matrix.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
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
