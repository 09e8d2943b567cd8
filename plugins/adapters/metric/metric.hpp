#pragma once
// Riemannian metrics of the plane (symmetric positive definite 2 x 2 matrices) as mesh adaptation
// uses them (Pironneau and Hecht, seed 001 section 2.2; Frey and George): an edge e has length
// sqrt(e^T M e), and a mesh is adapted when every edge is about 1 long.
#include <array>

namespace basinmesh::adaptation {

struct Metric {
  double a = 1, b = 0, c = 1;  // [[a, b], [b, c]]

  [[nodiscard]] double length(double dx, double dy) const;
  [[nodiscard]] Metric operator+(const Metric& o) const { return {a + o.a, b + o.b, c + o.c}; }
  [[nodiscard]] Metric operator*(double s) const { return {a * s, b * s, c * s}; }
};

// The seed's metric of a Hessian H = R diag(l1, l2) R^T for an interpolation error `error`:
// R diag(m1, m2) R^T with mi = min(max(|li| / error, 1 / h_max^2), 1 / h_min^2), so that an edge of
// length 1 in it has h^T |H| h = error, clamped between h_min and h_max.
// With `lp` = p > 0, the Hessian is first scaled by det|H|^(-1/(2p+2)), the metric that minimises the
// Lp norm of the interpolation error for a number of points (Loseille and Alauzet): fewer points
// where the Hessian is huge (a front), more where it is moderate; `error` then sets the density.
struct MetricBounds {
  double error = 0.01;
  double h_min = 1e-4;
  double h_max = 1;
  double lp = 0;  // 0: the seed's (the L-infinity) metric
};
Metric hessian_metric(double hxx, double hxy, double hyy, const MetricBounds& bounds);

// The intersection of two metrics by simultaneous reduction: in the basis P that diagonalises both,
// the larger of the two lengths' weights on each axis (the metric whose unit ball is the largest
// ellipse inside both). The seed's rule, `smallest_sizes`, takes each metric's eigenvalues instead and
// keeps, axis by axis of the first, the larger: cheaper, exact when the two share their axes.
Metric intersect(const Metric& m1, const Metric& m2);
Metric intersect_seed_rule(const Metric& m1, const Metric& m2);

// Eigenvalues (ascending) and the unit eigenvector of the first.
struct Eigen2 {
  double l1, l2;
  std::array<double, 2> v1;
};
Eigen2 eigen(double a, double b, double c);

}  // namespace basinmesh::adaptation
