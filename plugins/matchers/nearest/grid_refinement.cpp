#include "grid_refinement.hpp"

#include <basinmesh/data/plane.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::matching {
namespace {

using plane::cross;
constexpr auto dist = plane::distance;

// The closed border as arc lengths: where p lies along it, and the point at arc length s.
class BorderArc {
 public:
  explicit BorderArc(const Polyline2& border) : p_(border.points), s_(p_.size() + 1, 0.0) {
    for (std::size_t k = 0; k < p_.size(); ++k) s_[k + 1] = s_[k] + dist(p_[k], p_[(k + 1) % p_.size()]);
  }
  [[nodiscard]] double length() const { return s_.back(); }
  [[nodiscard]] double along(const Vec2& q) const {
    double best = std::numeric_limits<double>::max(), at = 0;
    for (std::size_t k = 0; k < p_.size(); ++k) {
      const Vec2& a = p_[k];
      const Vec2& b = p_[(k + 1) % p_.size()];
      const Vec2 d{b[0] - a[0], b[1] - a[1]};
      const double len2 = d[0] * d[0] + d[1] * d[1];
      const double t = len2 > 0 ? std::clamp(((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
      if (const double e = dist(q, {a[0] + t * d[0], a[1] + t * d[1]}); e < best) {
        best = e;
        at = s_[k] + t * (s_[k + 1] - s_[k]);
      }
    }
    return at;
  }
  [[nodiscard]] Vec2 at(double s) const {
    s = std::fmod(std::fmod(s, length()) + length(), length());
    const auto k = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
    const std::size_t m = std::min(k, p_.size() - 1);
    const Vec2& a = p_[m];
    const Vec2& b = p_[(m + 1) % p_.size()];
    const double span = s_[m + 1] - s_[m];
    const double f = span > 0 ? std::clamp((s - s_[m]) / span, 0.0, 1.0) : 0.0;
    return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
  }
  // The middle of the border between a and b, the short way round.
  [[nodiscard]] Vec2 middle(const Vec2& a, const Vec2& b) const {
    const double sa = along(a);
    double sb = along(b);
    if (sb - sa > length() / 2) sb -= length();
    if (sa - sb > length() / 2) sb += length();
    return at((sa + sb) / 2);
  }

 private:
  const std::vector<Vec2>& p_;
  std::vector<double> s_;
};

// A line of nodes between grid lines `index` and `index + 1` of i (columns) or of j (rows).
GridStack insert_line(const GridStack& grids, bool column, std::uint32_t index) {
  if ((column ? grids.ni : grids.nj) < index + 2) throw std::logic_error("insert_line: no grid line after it");
  GridStack out = grids;
  out.ni = grids.ni + (column ? 1 : 0);
  out.nj = grids.nj + (column ? 0 : 1);
  for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
    const HorizonGrid& g = grids.horizons[h];
    if (!g.xyz.empty() || !g.splits.empty() ||
        std::any_of(g.flags.begin(), g.flags.end(), [](std::uint8_t f) { return (f & kFaultPath) != 0; }))
      throw std::logic_error("insert_line: only unmatched grids in the unfolded plane can be refined");
    const BorderArc border(grids.unfolded->horizons[h].border);
    HorizonGrid& r = out.horizons[h];
    r.uv.assign(out.nodes_per_horizon(), {});
    r.flags.assign(out.nodes_per_horizon(), 0);
    r.edge_fault.assign(out.nodes_per_horizon(), {-1, -1, -1, -1});
    for (std::uint32_t j = 0; j < out.nj; ++j)
      for (std::uint32_t i = 0; i < out.ni; ++i) {
        const std::uint32_t oi = column && i > index ? i - 1 : i;
        const std::uint32_t oj = !column && j > index ? j - 1 : j;
        const std::size_t n = out.node(i, j);
        if ((column ? i : j) != index + 1) {
          r.uv[n] = g.uv[grids.node(oi, oj)];
          r.flags[n] = g.flags[grids.node(oi, oj)];
          r.edge_fault[n] = g.edge_fault[grids.node(oi, oj)];
          continue;
        }
        const Vec2& a = g.uv[grids.node(oi, oj)];
        const Vec2& b = g.uv[column ? grids.node(oi + 1, oj) : grids.node(oi, oj + 1)];
        const bool on_border = column ? (j == 0 || j + 1 == out.nj) : (i == 0 || i + 1 == out.ni);
        r.uv[n] = on_border ? border.middle(a, b) : Vec2{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
        if (on_border) r.flags[n] = kBorder;
      }
    // The border's middle may stand off the chord: the quads beside it must stay convex.
    for (std::uint32_t j = 0; j + 1 < out.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < out.ni; ++i) {
        if (column ? (i != index && i != index + 1) : (j != index && j != index + 1)) continue;
        const Vec2& a = r.uv[out.node(i, j)];
        const Vec2& b = r.uv[out.node(i + 1, j)];
        const Vec2& c = r.uv[out.node(i + 1, j + 1)];
        const Vec2& d = r.uv[out.node(i, j + 1)];
        if (!(cross(a, b, d) > 0 && cross(b, c, a) > 0 && cross(c, d, b) > 0 && cross(d, a, c) > 0))
          throw std::invalid_argument("horizon " + grids.model->horizons[h].name + ": refining the grid at " +
                                      (column ? "column " : "row ") + std::to_string(index) +
                                      " + 1/2 folds a quad beside the border");
      }
  }
  return out;
}

}  // namespace

std::array<std::uint32_t, 2> cell_containing(const GridStack& grids, std::size_t h, const Vec2& p) {
  const HorizonGrid& g = grids.horizons[h];
  std::array<std::uint32_t, 2> nearest{0, 0};
  double d = std::numeric_limits<double>::max();
  for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
    for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
      const Vec2& a = g.uv[grids.node(i, j)];
      const Vec2& b = g.uv[grids.node(i + 1, j)];
      const Vec2& c = g.uv[grids.node(i + 1, j + 1)];
      const Vec2& e = g.uv[grids.node(i, j + 1)];
      if (cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, e, p) >= 0 && cross(e, a, p) >= 0) return {i, j};
      if (const double da = dist(a, p); da < d) {
        d = da;
        nearest = {i, j};
      }
    }
  return nearest;
}

GridStack insert_column(const GridStack& grids, std::uint32_t i) { return insert_line(grids, true, i); }
GridStack insert_row(const GridStack& grids, std::uint32_t j) { return insert_line(grids, false, j); }

}  // namespace basinmesh::matching
