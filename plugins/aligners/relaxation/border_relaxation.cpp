#include "border_relaxation.hpp"

#include "triangle_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <tuple>

namespace basinmesh::alignment {
namespace {

constexpr double kDegree = 180.0 / 3.14159265358979323846;

// The border nodes, counter-clockwise from the SW corner.
std::vector<std::size_t> border_loop(const GridStack& grids) {
  std::vector<std::size_t> loop;
  const std::uint32_t ni = grids.ni, nj = grids.nj;
  for (std::uint32_t i = 0; i + 1 < ni; ++i) loop.push_back(grids.node(i, 0));
  for (std::uint32_t j = 0; j + 1 < nj; ++j) loop.push_back(grids.node(ni - 1, j));
  for (std::uint32_t i = ni - 1; i > 0; --i) loop.push_back(grids.node(i, nj - 1));
  for (std::uint32_t j = nj - 1; j > 0; --j) loop.push_back(grids.node(0, j));
  return loop;
}

// One horizon's unfolded border, by arc length from its SW corner, and the map to 3D.
class BorderCurve {
 public:
  explicit BorderCurve(const UnfoldedHorizon& h) : locator_(h) {
    const auto& p = h.border.points;
    const std::size_t start = h.border_corners[0];
    for (std::size_t k = 0; k <= p.size(); ++k) points_.push_back(p[(start + k) % p.size()]);
    s_.assign(points_.size(), 0.0);
    for (std::size_t k = 1; k < points_.size(); ++k)
      s_[k] = s_[k - 1] + std::hypot(points_[k][0] - points_[k - 1][0], points_[k][1] - points_[k - 1][1]);
  }
  [[nodiscard]] double length() const { return s_.back(); }
  [[nodiscard]] Vec2 at(double t) const {
    const auto it = std::upper_bound(s_.begin(), s_.end(), t);
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - s_.begin()), 1, s_.size() - 1);
    const double span = s_[k] - s_[k - 1];
    const double f = span > 0 ? std::clamp((t - s_[k - 1]) / span, 0.0, 1.0) : 0.0;
    return {points_[k - 1][0] + f * (points_[k][0] - points_[k - 1][0]),
            points_[k - 1][1] + f * (points_[k][1] - points_[k - 1][1])};
  }
  // Arc length of the border point nearest q, searched in [lo, hi].
  [[nodiscard]] double param(const Vec2& q, double lo, double hi) const {
    double best = std::numeric_limits<double>::max(), at = lo;
    for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
      if (s_[k + 1] < lo || s_[k] > hi) continue;
      const Vec2& a = points_[k];
      const Vec2 d{points_[k + 1][0] - a[0], points_[k + 1][1] - a[1]};
      const double len2 = d[0] * d[0] + d[1] * d[1];
      const double t = len2 > 0 ? std::clamp(((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
      if (const double e = std::hypot(q[0] - a[0] - t * d[0], q[1] - a[1] - t * d[1]); e < best) {
        best = e;
        at = s_[k] + t * (s_[k + 1] - s_[k]);
      }
    }
    return std::clamp(at, lo, hi);
  }
  [[nodiscard]] std::optional<Vec3> xyz(const Vec2& uv) const {
    const auto where = locator_.locate(uv, 1e-6);
    if (!where) return std::nullopt;
    return locator_.position(where->triangle, uv);
  }

 private:
  mapping::TriangleLocator locator_;
  std::vector<Vec2> points_;
  std::vector<double> s_;
};

// Tilt from vertical of every border column edge: (max, mean) in degrees.
std::pair<double, double> border_tilt(const GridStack& grids, const std::vector<std::size_t>& loop) {
  double worst = 0, sum = 0;
  std::size_t count = 0;
  for (std::size_t h = 0; h + 1 < grids.horizons.size(); ++h)
    for (const std::size_t n : loop) {
      const Vec3& a = grids.horizons[h].xyz[n];
      const Vec3& b = grids.horizons[h + 1].xyz[n];
      const double tilt = std::atan2(std::hypot(a[0] - b[0], a[1] - b[1]), std::abs(a[2] - b[2])) * kDegree;
      worst = std::max(worst, tilt);
      sum += tilt;
      ++count;
    }
  return {worst, count ? sum / static_cast<double>(count) : 0.0};
}

// The arc length, between node k's neighbours (a gap kept), of the border point nearest `mean`
// in plan: a coarse scan, then golden sections.
double nearest_to(const BorderCurve& curve, const Vec2& mean, const std::vector<double>& s,
                  const std::vector<double>& gap, std::size_t k) {
  const double lo = s[k - 1] + gap[k - 1];
  const double hi = (k + 1 < s.size() ? s[k + 1] : curve.length()) - gap[k];
  if (!(hi > lo)) return s[k];
  auto miss = [&](double t) {
    const auto x = curve.xyz(curve.at(t));
    return x ? std::hypot((*x)[0] - mean[0], (*x)[1] - mean[1]) : std::numeric_limits<double>::max();
  };
  double best_t = std::clamp(s[k], lo, hi), best = miss(best_t);
  constexpr int kSamples = 8;
  for (int q = 0; q <= kSamples; ++q)
    if (const double t = lo + (hi - lo) * q / kSamples, e = miss(t); e < best) {
      best = e;
      best_t = t;
    }
  double x0 = std::max(lo, best_t - (hi - lo) / kSamples);
  double x1 = std::min(hi, best_t + (hi - lo) / kSamples);
  double m1 = x1 - 0.618034 * (x1 - x0), m2 = x0 + 0.618034 * (x1 - x0);
  double f1 = miss(m1), f2 = miss(m2);
  for (int it = 0; it < 24; ++it) {  // golden sections: one new evaluation each
    if (f1 < f2) {
      x1 = m2;
      m2 = m1;
      f2 = f1;
      m1 = x1 - 0.618034 * (x1 - x0);
      f1 = miss(m1);
    } else {
      x0 = m1;
      m1 = m2;
      f1 = f2;
      m2 = x0 + 0.618034 * (x1 - x0);
      f2 = miss(m2);
    }
  }
  return miss(0.5 * (x0 + x1)) < best ? 0.5 * (x0 + x1) : best_t;
}

// Sum of squared plan distances of a column's nodes (at arc lengths s[h] of their horizons) to their mean.
double column_spread(const std::vector<std::unique_ptr<BorderCurve>>& curves, const std::vector<double>& s) {
  std::vector<Vec2> p;
  Vec2 mean{0, 0};
  for (std::size_t h = 0; h < curves.size(); ++h) {
    const auto x = curves[h]->xyz(curves[h]->at(s[h]));
    if (!x) return std::numeric_limits<double>::max();
    p.push_back({(*x)[0], (*x)[1]});
    mean[0] += (*x)[0] / static_cast<double>(curves.size());
    mean[1] += (*x)[1] / static_cast<double>(curves.size());
  }
  double sum = 0;
  for (const auto& q : p) sum += (q[0] - mean[0]) * (q[0] - mean[0]) + (q[1] - mean[1]) * (q[1] - mean[1]);
  return sum;
}

}  // namespace

GridStack align_borders(const GridStack& grids, const AlignSettings& settings, AlignReport& report) {
  GridStack out = grids;
  const std::size_t nh = out.horizons.size();
  const auto loop = border_loop(out);
  std::tie(report.tilt_before_max, report.tilt_before_mean) = border_tilt(out, loop);
  std::vector<std::unique_ptr<BorderCurve>> curves;
  std::vector<std::vector<double>> s(nh, std::vector<double>(loop.size()));
  for (std::size_t h = 0; h < nh; ++h) {
    curves.push_back(std::make_unique<BorderCurve>(grids.unfolded->horizons[h]));
    const double length = curves[h]->length();
    for (std::size_t k = 0; k < loop.size(); ++k) {
      // Search each node's parameter near its place along the loop, so the closing side wraps right.
      const double guess = length * static_cast<double>(k) / static_cast<double>(loop.size());
      s[h][k] = k == 0 ? 0.0
                       : curves[h]->param(out.horizons[h].uv[loop[k]], std::max(0.0, guess - 0.3 * length),
                                          std::min(length, guess + 0.3 * length));
    }
  }
  // No node comes closer to its neighbours than a quarter of its first spacing: columns that
  // cannot be aligned (beside a fault junction that leans) must not squeeze cells flat.
  std::vector<std::vector<double>> gap(nh, std::vector<double>(loop.size()));
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t k = 0; k < loop.size(); ++k)
      gap[h][k] = 0.25 * ((k + 1 < loop.size() ? s[h][k + 1] : curves[h]->length()) - s[h][k]);
  // Corners, fault junctions and their neighbours stay: the cells on a fault pillar are cut
  // into pieces whose shape the assembler checks, and moving their corners could fold them.
  std::vector<bool> fixed(loop.size(), false);
  for (std::size_t k = 0; k < loop.size(); ++k)
    for (const auto& g : out.horizons)
      for (const std::size_t q : {k, (k + 1) % loop.size(), (k + loop.size() - 1) % loop.size()}) {
        if (g.flags[loop[q]] & (kFaultPath | kRigid)) fixed[k] = true;
        if (q == k && (g.flags[loop[q]] & kCorner)) fixed[k] = true;
      }
  const Vec2& a = out.horizons[0].uv[out.node(0, 0)];
  const Vec2& b = out.horizons[0].uv[out.node(1, 0)];
  const double cell = std::hypot(a[0] - b[0], a[1] - b[1]);
  for (report.iterations = 1; report.iterations <= settings.max_iterations; ++report.iterations) {
    // Every column's mean first (a Jacobi step: the result does not depend on the node order).
    std::vector<Vec2> mean(loop.size(), Vec2{0, 0});
    for (std::size_t k = 0; k < loop.size(); ++k)
      for (const auto& g : out.horizons) {
        mean[k][0] += g.xyz[loop[k]][0] / static_cast<double>(nh);
        mean[k][1] += g.xyz[loop[k]][1] / static_cast<double>(nh);
      }
    // Where each node would go: the place on its stretch of border nearest its column's mean.
    std::vector<std::vector<double>> target = s;
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t k = 0; k < loop.size(); ++k)
        if (!fixed[k]) target[h][k] = nearest_to(*curves[h], mean[k], s[h], gap[h], k);
    double largest = 0;
    auto next_s = s;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      if (fixed[k]) continue;
      double q = settings.step;
      if (settings.rule == StepRule::dichotomy) {
        // The paper's variable step: the whole way first, halved until the column's spread
        // about its own new mean shrinks (it cannot grow: q -> 0 keeps it).
        std::vector<double> column(nh), trial(nh);
        for (std::size_t h = 0; h < nh; ++h) column[h] = s[h][k];
        const double before = column_spread(curves, column);
        for (q = 1.0;; q *= 0.5) {
          if (q < 1.0 / 1024) {
            q = 0;
            break;
          }
          for (std::size_t h = 0; h < nh; ++h) trial[h] = column[h] + q * (target[h][k] - column[h]);
          if (column_spread(curves, trial) < before) break;
        }
      }
      for (std::size_t h = 0; h < nh; ++h) next_s[h][k] = s[h][k] + q * (target[h][k] - s[h][k]);
    }
    for (std::size_t h = 0; h < nh; ++h) {
      HorizonGrid& g = out.horizons[h];
      for (std::size_t k = 0; k < loop.size(); ++k) {
        if (fixed[k] || next_s[h][k] == s[h][k]) continue;
        const Vec2 uv = curves[h]->at(next_s[h][k]);
        const auto x = curves[h]->xyz(uv);
        if (!x) continue;
        largest = std::max(largest, std::hypot((*x)[0] - g.xyz[loop[k]][0], (*x)[1] - g.xyz[loop[k]][1]));
        g.uv[loop[k]] = uv;
        g.xyz[loop[k]] = *x;
        s[h][k] = next_s[h][k];
      }
    }
    report.largest_move = largest;
    if (largest < settings.tolerance * cell) break;
  }
  report.iterations = std::min(report.iterations, settings.max_iterations);
  std::tie(report.tilt_after_max, report.tilt_after_mean) = border_tilt(out, loop);
  return out;
}

}  // namespace basinmesh::alignment
