#include "metric.hpp"

#include <algorithm>
#include <cmath>

namespace basinmesh::adaptation {

double Metric::length(double dx, double dy) const {
  return std::sqrt(std::max(0.0, a * dx * dx + 2 * b * dx * dy + c * dy * dy));
}

Eigen2 eigen(double a, double b, double c) {
  const double mean = (a + c) / 2, radius = std::hypot((a - c) / 2, b);
  Eigen2 e{mean - radius, mean + radius, {1, 0}};
  if (b != 0 || a > c) {
    // (A - l1 I) v = 0: v = (b, l1 - a) or (l1 - c, b), whichever is longer (the better conditioned).
    const double vx1 = b, vy1 = e.l1 - a, vx2 = e.l1 - c, vy2 = b;
    const bool first = vx1 * vx1 + vy1 * vy1 >= vx2 * vx2 + vy2 * vy2;
    const double vx = first ? vx1 : vx2, vy = first ? vy1 : vy2, n = std::hypot(vx, vy);
    if (n > 0) e.v1 = {vx / n, vy / n};
  }
  return e;
}

namespace {

Metric compose(double m1, double m2, const std::array<double, 2>& v1) {
  // R diag(m1, m2) R^T with R = [v1, v2], v2 = (-v1y, v1x).
  const double x = v1[0], y = v1[1];
  return {m1 * x * x + m2 * y * y, (m1 - m2) * x * y, m1 * y * y + m2 * x * x};
}

}  // namespace

Metric hessian_metric(double hxx, double hxy, double hyy, const MetricBounds& bounds) {
  const Eigen2 e = eigen(hxx, hxy, hyy);
  const double lo = 1 / (bounds.h_max * bounds.h_max), hi = 1 / (bounds.h_min * bounds.h_min);
  double scale = 1 / bounds.error;
  if (bounds.lp > 0) {
    // det|H| with each eigenvalue kept above the one the clamps allow, so a flat region stays finite.
    const double floor = lo * bounds.error;
    const double det = std::max(std::abs(e.l1), floor) * std::max(std::abs(e.l2), floor);
    scale *= std::pow(det, -1 / (2 * bounds.lp + 2));
  }
  const auto clamp = [&](double l) { return std::min(std::max(std::abs(l) * scale, lo), hi); };
  return compose(clamp(e.l1), clamp(e.l2), e.v1);
}

Metric intersect(const Metric& m1, const Metric& m2) {
  // N = M1^-1 M2; its eigenvectors P diagonalise both. Here through M1^-1/2 M2 M1^-1/2, symmetric.
  const Eigen2 e1 = eigen(m1.a, m1.b, m1.c);
  const double s1 = 1 / std::sqrt(e1.l1), s2 = 1 / std::sqrt(e1.l2);
  const Metric s = compose(s1, s2, e1.v1);  // S = M1^-1/2
  // T = S M2 S.
  const double sa = s.a, sb = s.b, sc = s.c;
  const double ma = m2.a * sa + m2.b * sb, mb = m2.a * sb + m2.b * sc, mc = m2.b * sa + m2.c * sb,
               md = m2.b * sb + m2.c * sc;  // M2 S = [[ma, mb], [mc, md]]
  const Metric t{sa * ma + sb * mc, sa * mb + sb * md, sb * mb + sc * md};
  const Eigen2 et = eigen(t.a, t.b, t.c);
  // In the basis of T's eigenvectors M1 is the identity and M2 is diag(et): keep the larger of 1 and each.
  const Metric kept = compose(std::max(1.0, et.l1), std::max(1.0, et.l2), et.v1);
  // Back: M = S^-1 kept S^-1, S^-1 = M1^1/2.
  const Metric r = compose(1 / s1, 1 / s2, e1.v1);
  const double ka = kept.a * r.a + kept.b * r.b, kb = kept.a * r.b + kept.b * r.c, kc = kept.b * r.a + kept.c * r.b,
               kd = kept.b * r.b + kept.c * r.c;
  return {r.a * ka + r.b * kc, r.a * kb + r.b * kd, r.b * kb + r.c * kd};
}

Metric intersect_seed_rule(const Metric& m1, const Metric& m2) {
  const Eigen2 e = eigen(m1.a, m1.b, m1.c);
  const std::array<double, 2> v2{-e.v1[1], e.v1[0]};
  const auto weight = [](const Metric& m, const std::array<double, 2>& v) {
    return m.a * v[0] * v[0] + 2 * m.b * v[0] * v[1] + m.c * v[1] * v[1];
  };
  return compose(std::max(e.l1, weight(m2, e.v1)), std::max(e.l2, weight(m2, v2)), e.v1);
}

}  // namespace basinmesh::adaptation
