#include "fault_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace basinmesh::assembly {
namespace {

using Chains = std::vector<std::array<std::vector<std::int64_t>, 2>>;  // per horizon and side, a lip's points
using JunctionPoints = std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::int64_t>>;

// A fault's lips against the junction line of a fault that ends on it (in its strike s and
// height): where a lip crosses the line, a point on both, which cuts the horizon faces on that
// lip edge too; where a line edge is a lip's jump (the two copies of the junction node), the
// lip gets the points on it as well. Returns the line with its new points.
template <class Strike>
std::vector<std::int64_t> meet_junction(const std::vector<std::int64_t>& line, Chains& chains, const Strike& s_of,
                                        VolumeMesh& mesh, FaultSurface& out, JunctionPoints& junction_points) {
  const std::size_t edges = line.size() - 1;
  std::vector<std::vector<std::pair<double, std::int64_t>>> along(edges);  // per line edge: (position, point)
  auto sz = [&](std::int64_t v) {
    const Vec3 p = mesh.point(v);
    return std::array<double, 2>{s_of(p), p[2]};
  };
  for (auto& sides : chains)
    for (auto& c : sides) {
      if (c.empty()) continue;
      std::vector<std::int64_t> crossed{c.front()};
      for (std::size_t t = 0; t + 1 < c.size(); ++t) {
        const auto P = sz(c[t]), Q = sz(c[t + 1]);
        std::vector<std::tuple<double, std::size_t, double>> hits;  // (along the lip edge, line edge, along it)
        for (std::size_t k = 0; k < edges; ++k) {
          if (c[t] == line[k] || c[t] == line[k + 1] || c[t + 1] == line[k] || c[t + 1] == line[k + 1]) continue;
          const auto A = sz(line[k]), B = sz(line[k + 1]);
          const double d1s = Q[0] - P[0], d1z = Q[1] - P[1], d2s = B[0] - A[0], d2z = B[1] - A[1];
          const double den = d1s * d2z - d1z * d2s;
          if (den == 0) continue;
          const double es = A[0] - P[0], ez = A[1] - P[1];
          const double u = (es * d2z - ez * d2s) / den, w = (es * d1z - ez * d1s) / den;
          if (u > 0 && u < 1 && w > 0 && w < 1) hits.emplace_back(u, k, w);
        }
        std::sort(hits.begin(), hits.end());
        for (const auto& [u, k, w] : hits) {
          const Vec3 p = mesh.point(c[t]), q = mesh.point(c[t + 1]);
          const auto x = static_cast<std::int64_t>(mesh.point_count());
          mesh.add_point({p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1]), p[2] + u * (q[2] - p[2])});
          out.splits.push_back({c[t], c[t + 1], x});
          along[k].emplace_back(w, x);
          crossed.push_back(x);
        }
        crossed.push_back(c[t + 1]);
      }
      c = std::move(crossed);
    }
  std::vector<std::int64_t> met;
  for (std::size_t k = 0; k < line.size(); ++k) {
    met.push_back(line[k]);
    if (k == edges || along[k].empty()) continue;
    std::sort(along[k].begin(), along[k].end());
    std::vector<std::int64_t> points;
    for (const auto& [w, x] : along[k]) points.push_back(x);
    junction_points[{line[k], line[k + 1]}] = points;
    met.insert(met.end(), points.begin(), points.end());
    for (auto& sides : chains)
      for (auto& c : sides)
        for (std::size_t t = 0; t + 1 < c.size(); ++t) {
          if (c[t] == line[k] && c[t + 1] == line[k + 1]) {
            c.insert(c.begin() + static_cast<std::ptrdiff_t>(t) + 1, points.begin(), points.end());
            break;
          }
          if (c[t] == line[k + 1] && c[t + 1] == line[k]) {
            c.insert(c.begin() + static_cast<std::ptrdiff_t>(t) + 1, points.rbegin(), points.rend());
            break;
          }
        }
  }
  return met;
}

// Position along a fault's strike: along the chord of its top lip, in plan.
struct Strike {
  Vec3 a, b;
  double length;
  [[nodiscard]] double operator()(const Vec3& p) const {
    return ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / length;
  }
};

using LipId = std::pair<std::size_t, int>;  // (horizon, side)

// A slot of the fault from its top down: a chain of lip points, and from which strike on it
// follows whose lip (slots swap tails where lips cross).
struct Slot {
  std::vector<std::int64_t> points;
  std::vector<std::pair<double, LipId>> owner;
  [[nodiscard]] LipId at(double s) const {
    std::size_t k = 0;
    while (k + 1 < owner.size() && owner[k + 1].first <= s) ++k;
    return owner[k].second;
  }
};

// Where two chains overlap along the strike, z_p - z_q at a vertex v of either.
struct Gap {
  double s, gap;
  std::int64_t v;
};

// One fault rebuilt: its lips ordered down the fault into slots, the slots uncrossed, closed
// along the tip lines and zipped into triangles.
class FaultRebuild {
 public:
  FaultRebuild(const GridStack& grids, const FaultLips& lips, const std::vector<std::array<std::int32_t, 2>>& host,
               std::size_t fault, double tolerance, VolumeMesh& mesh, FaultSurface& out)
      : grids_(grids), lips_(lips), host_(host), f_(fault), tolerance_(tolerance), mesh_(mesh), out_(out) {
    for (std::size_t h = 0; h < grids.horizons.size(); ++h)
      if (!lips[fault][h].nodes.empty()) cut_.push_back(h);
    const Vec3 a = mesh.point(lips[fault][cut_[0]].point[0].front());
    const Vec3 b = mesh.point(lips[fault][cut_[0]].point[0].back());
    strike_ = {a, b, std::hypot(b[0] - a[0], b[1] - a[1])};
  }

  // junction: per host, the junction line of the fault that ends on it (this fault meets it, or,
  // if this fault ends on another, adds its own); junction_points: the points its lips add there.
  void run(std::map<std::size_t, std::vector<std::int64_t>>& junction, JunctionPoints& junction_points) {
    lip_points_.resize(grids_.horizons.size());
    for (const std::size_t h : cut_) lip_points_[h] = lips_[f_][h].point;
    if (const auto j = junction.find(f_); j != junction.end()) {
      const auto line = meet_junction(j->second, lip_points_, strike_, mesh_, out_, junction_points);
      for (std::size_t t = 0; t < line.size(); ++t) on_line_.emplace(line[t], t);
    }
    check_strike_order();
    auto slots = ordered_slots();
    uncross(slots);
    for (std::size_t m = 0; m + 1 < slots.size(); ++m) zip_strip(slots, m);
    record_traces(slots, junction);
  }

 private:
  [[nodiscard]] double s_id(std::int64_t v) const { return strike_(mesh_.point(v)); }
  [[nodiscard]] const std::string& name() const { return grids_.model->faults[f_].name; }

  // z of a lip at strike position s, interpolated (s increases along every lip: checked).
  double z_at(const std::vector<std::int64_t>& lip, double s, bool& inside) const {
    inside = false;
    for (std::size_t t = 0; t + 1 < lip.size(); ++t) {
      const Vec3 p = mesh_.point(lip[t]), q = mesh_.point(lip[t + 1]);
      const double sp = s_id(lip[t]), sq = s_id(lip[t + 1]);
      if (s < sp || s > sq || sq <= sp) continue;
      inside = true;
      return p[2] + (q[2] - p[2]) * (s - sp) / (sq - sp);
    }
    return 0.0;
  }

  // Where p and q overlap along the strike, z_p - z_q at every vertex of either, by strike (on a
  // jump, in the chain's order).
  [[nodiscard]] std::vector<Gap> gaps(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& q) const {
    std::vector<Gap> gap;
    for (const auto& [x, y, sign] : {std::tuple{&p, &q, 1.0}, std::tuple{&q, &p, -1.0}})
      for (const auto v : *x) {
        bool inside = false;
        const double z = z_at(*y, s_id(v), inside);
        if (inside) gap.push_back({s_id(v), sign * (mesh_.point(v)[2] - z), v});
      }
    std::stable_sort(gap.begin(), gap.end(), [](const Gap& l, const Gap& r) { return l.s < r.s; });
    return gap;
  }

  // Matched nodes may step back a little along the strike; half a grid step is the limit.
  void check_strike_order() const {
    for (const std::size_t h : cut_)
      for (const auto& lip : lips_[f_][h].point) {
        const double step = (s_id(lip.back()) - s_id(lip.front())) / static_cast<double>(lip.size() - 1);
        for (std::size_t t = 0; t + 1 < lip.size(); ++t)
          if (s_id(lip[t + 1]) < s_id(lip[t]) - 0.5 * step)
            throw std::invalid_argument("fault " + name() + " on horizon " + grids_.model->horizons[h].name +
                                        ": its trace turns back along the strike, not supported in fault bands yet");
      }
  }

  // The lips as slots from the top of the fault down: the two sides merged, the left lip of
  // horizon l above the right lip of horizon r where they start to overlap along the strike.
  [[nodiscard]] std::vector<Slot> ordered_slots() const {
    auto above = [&](std::size_t l, std::size_t r) {
      for (const auto& g : gaps(lip_points_[l][0], lip_points_[r][1]))
        if (std::abs(g.gap) > tolerance_) return g.gap > 0;
      return true;
    };
    std::vector<Slot> slots;
    std::size_t l = 0, r = 0;
    const std::size_t nc = cut_.size();
    while (l < nc || r < nc) {
      const bool left = r == nc || (l < nc && above(cut_[l], cut_[r]));
      const LipId lip{left ? cut_[l++] : cut_[r++], left ? 0 : 1};
      slots.push_back({lip_points_[lip.first][static_cast<std::size_t>(lip.second)], {{-1e300, lip}}});
    }
    return slots;
  }

  // Where the throw grows past a layer's thickness, a lip crosses one of the other side (modelA4's
  // F1): both get a point at the crossing and the two slots swap their tails there, so that slots
  // never cross and the lips touch at that point (the two horizons meet on the fault).
  void uncross(std::vector<Slot>& slots) {
    const std::size_t nh = grids_.horizons.size();
    for (std::size_t pass = 0, swapped = 1; swapped > 0; ++pass) {
      if (pass > 4 * nh * nh)
        throw std::invalid_argument("fault " + name() +
                                    ": its lips cross too often to be sorted, not supported in fault bands yet");
      swapped = 0;
      for (std::size_t m = 0; m + 1 < slots.size(); ++m)
        if (swap_tails(slots[m], slots[m + 1])) {
          ++swapped;
          ++out_.crossings;
        }
    }
  }

  // The segment of a chain that spans strike s.
  [[nodiscard]] std::size_t segment(const std::vector<std::int64_t>& chain, double s) const {
    for (std::size_t t = 0; t + 2 < chain.size(); ++t)
      if (s_id(chain[t + 1]) >= s) return t;
    return chain.size() - 2;
  }

  // The point of a chain's segment t at strike s.
  [[nodiscard]] Vec3 on(const std::vector<std::int64_t>& chain, std::size_t t, double s) const {
    const Vec3 p = mesh_.point(chain[t]), q = mesh_.point(chain[t + 1]);
    const double sp = s_id(chain[t]), sq = s_id(chain[t + 1]);
    const double w = sq > sp ? std::clamp((s - sp) / (sq - sp), 0.0, 1.0) : 0.0;
    return Vec3{p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1]), p[2] + w * (q[2] - p[2])};
  }

  // Swaps the tails of two neighbouring slots at the first point where the upper one goes below
  // the lower one; false where it never does.
  bool swap_tails(Slot& upper, Slot& lower) {
    const auto gap = gaps(upper.points, lower.points);
    std::size_t k = 0;
    while (k < gap.size() && gap[k].gap >= -tolerance_) ++k;
    if (k == gap.size() || k == 0) return false;
    const auto [s0, g0, v0] = gap[k - 1];
    const auto [s1, g1, v1] = gap[k];
    const double s = g0 > 0 ? s0 + (s1 - s0) * g0 / (g0 - g1) : s0;
    const LipId one = upper.at(s), other = lower.at(s);
    // Crossing at a point both chains hold (where a lip crosses a junction line, below it the
    // other side's lip jumps): no new point.
    const auto iu = std::find(upper.points.begin(), upper.points.end(), v0);
    const auto il = std::find(lower.points.begin(), lower.points.end(), v0);
    const bool shared = g0 <= tolerance_ && iu != upper.points.end() && il != lower.points.end() &&
                        iu != upper.points.begin() && il != lower.points.begin();
    const std::size_t i = shared ? static_cast<std::size_t>(iu - upper.points.begin()) - 1 : segment(upper.points, s);
    const std::size_t j = shared ? static_cast<std::size_t>(il - lower.points.begin()) - 1 : segment(lower.points, s);
    if (one.second == other.second) {
      const Vec3 near = mesh_.point(upper.points[i]);
      char at[120];
      std::snprintf(at, sizeof at, " near (%.0f, %.0f, %.0f)", near[0], near[1], near[2]);
      throw std::invalid_argument("fault " + name() + ": the lips of horizons " +
                                  grids_.model->horizons[one.first].name + " and " +
                                  grids_.model->horizons[other.first].name + " on the same side cross" + at +
                                  " (horizons that cross), not supported");
    }
    auto x = v0;
    if (!shared) {  // the crossing: between the two chains' points at strike s
      const Vec3 pu = on(upper.points, i, s), pl = on(lower.points, j, s);
      x = static_cast<std::int64_t>(mesh_.point_count());
      mesh_.add_point({(pu[0] + pl[0]) / 2, (pu[1] + pl[1]) / 2, (pu[2] + pl[2]) / 2});
      out_.splits.push_back({upper.points[i], upper.points[i + 1], x});
      out_.splits.push_back({lower.points[j], lower.points[j + 1], x});
    }
    const std::size_t skip = shared ? 2 : 1;  // past x in the tail
    auto joined = [&](const Slot& head, std::size_t h, const Slot& tail, std::size_t t) {
      Slot slot;
      slot.points.assign(head.points.begin(), head.points.begin() + static_cast<std::ptrdiff_t>(h) + 1);
      slot.points.push_back(x);
      slot.points.insert(slot.points.end(), tail.points.begin() + static_cast<std::ptrdiff_t>(t + skip),
                         tail.points.end());
      for (const auto& o : head.owner)
        if (o.first < s) slot.owner.push_back(o);
      slot.owner.emplace_back(s, tail.at(s));
      for (const auto& o : tail.owner)
        if (o.first > s) slot.owner.push_back(o);
      return slot;
    };
    Slot swapped_upper = joined(upper, i, lower, j), swapped_lower = joined(lower, j, upper, i);
    upper = std::move(swapped_upper);
    lower = std::move(swapped_lower);
    return true;
  }

  // Whether a slot's first (or last) point is a tip of its lip (not on the box's side nor on
  // another fault).
  [[nodiscard]] bool at_tip(const Slot& slot, bool last) const {
    if (host_[f_][last ? 1 : 0] >= 0) return false;
    const auto [h, side] = last ? slot.owner.back().second : slot.owner.front().second;
    const std::size_t n = last ? lips_[f_][h].nodes.back() : lips_[f_][h].nodes.front();
    const std::size_t i = n % grids_.ni, j = n / grids_.ni;
    return i > 0 && j > 0 && i + 1 < grids_.ni && j + 1 < grids_.nj;
  }

  // Where one chain of a strip ends at its tip well before the other, the fault's tip line runs
  // from that tip to the other chain's end: the strip is closed along it, with a point on it
  // across every point of the other chain, instead of a fan of needles from the tip (on
  // modelA4 a fan 3 km long and 90 m wide, which TetGen failed on).
  void close_along_tips(const Slot& upper, const Slot& lower, std::vector<std::int64_t>& p,
                        std::vector<std::int64_t>& q) {
    for (const bool last : {false, true})
      for (const bool p_short : {true, false}) {
        std::vector<std::int64_t>& shorter = p_short ? p : q;
        const std::vector<std::int64_t>& longer = p_short ? q : p;
        if (!at_tip(p_short ? upper : lower, last)) continue;
        const Vec3 tip = mesh_.point(last ? shorter.back() : shorter.front());
        const Vec3 end = mesh_.point(last ? longer.back() : longer.front());
        const double s_tip = strike_(tip), s_end = strike_(end);
        std::vector<std::int64_t> line;  // along the tip line, from the tip's side outwards
        for (std::size_t k = 1; k + 1 < longer.size(); ++k) {
          const std::int64_t v = last ? longer[k] : longer[longer.size() - 1 - k];
          const double s = s_id(v);
          if (last ? s <= s_tip : s >= s_tip) continue;
          const double w = (s - s_tip) / (s_end - s_tip);
          const auto id = static_cast<std::int64_t>(mesh_.point_count());
          mesh_.add_point(
              {tip[0] + w * (end[0] - tip[0]), tip[1] + w * (end[1] - tip[1]), tip[2] + w * (end[2] - tip[2])});
          line.push_back(id);
        }
        if (line.empty()) continue;
        line.push_back(last ? longer.back() : longer.front());
        if (last) {
          shorter.insert(shorter.end(), line.begin(), line.end());
        } else {
          std::reverse(line.begin(), line.end());
          shorter.insert(shorter.begin(), line.begin(), line.end());
        }
        out_.tip_points += line.size() - 1;
      }
  }

  // Slots m and m + 1 zipped along the strike. A triangle's layers on each side: below the deepest
  // lip of that side among the slots above it, at the triangle's strike. A strip the junction line
  // crosses is zipped on each side of it, from the upper chain's lowest point on the line to the
  // lower chain's highest: that edge is the line's.
  void zip_strip(const std::vector<Slot>& slots, std::size_t m) {
    const std::size_t nh = grids_.horizons.size();
    std::vector<std::int64_t> p = slots[m].points, q = slots[m + 1].points;
    close_along_tips(slots[m], slots[m + 1], p, q);
    auto emit = [&](std::int64_t u, std::int64_t v, std::int64_t w) {
      const double s = (s_id(u) + s_id(v) + s_id(w)) / 3;
      std::array<std::int32_t, 2> side_layer{-1, -1};
      for (std::size_t k = 0; k <= m; ++k) {
        const auto [h, side] = slots[k].at(s);
        side_layer[static_cast<std::size_t>(side)] = h + 1 < nh ? static_cast<std::int32_t>(h) : -1;
      }
      const std::array<std::int32_t, 2> layers{side_layer[0], side_layer[1] != side_layer[0] ? side_layer[1] : -1};
      out_.triangles.push_back({{u, v, w}, layers, static_cast<std::int32_t>(nh + f_)});
    };
    std::vector<double> ps(p.size()), qs(q.size());
    for (std::size_t t = 0; t < p.size(); ++t) ps[t] = s_id(p[t]);
    for (std::size_t t = 0; t < q.size(); ++t) qs[t] = s_id(q[t]);
    auto zip = [&](std::size_t x, std::size_t p_end, std::size_t y, std::size_t q_end) {
      for (const auto& t : zip_by_strike(ps, qs, x, p_end, y, q_end))
        emit(t[0] < 0 ? q[static_cast<std::size_t>(-t[0] - 1)] : p[static_cast<std::size_t>(t[0])],
             t[1] < 0 ? q[static_cast<std::size_t>(-t[1] - 1)] : p[static_cast<std::size_t>(t[1])],
             q[static_cast<std::size_t>(-t[2] - 1)]);
    };
    std::size_t ip = p.size(), iq = q.size();
    for (std::size_t t = 0; t < p.size(); ++t)
      if (const auto it = on_line_.find(p[t]); it != on_line_.end() && (ip == p.size() || it->second > on_line_[p[ip]]))
        ip = t;
    for (std::size_t t = 0; t < q.size(); ++t)
      if (const auto it = on_line_.find(q[t]); it != on_line_.end() && (iq == q.size() || it->second < on_line_[q[iq]]))
        iq = t;
    if (ip < p.size() && iq < q.size()) {
      zip(0, ip, 0, iq);
      zip(ip, p.size() - 1, iq, q.size() - 1);
    } else {
      zip(0, p.size() - 1, 0, q.size() - 1);
    }
  }

  // The fault's two end traces (its slots' first and last points, from the top down); an end on a
  // host is the junction line the host meets.
  void record_traces(const std::vector<Slot>& slots, std::map<std::size_t, std::vector<std::int64_t>>& junction) {
    for (const bool last : {false, true}) {
      std::vector<std::int64_t> trace;
      for (const Slot& slot : slots) {
        const std::int64_t v = last ? slot.points.back() : slot.points.front();
        if (trace.empty() || trace.back() != v) trace.push_back(v);
      }
      for (std::size_t t = 0; t < trace.size(); ++t)
        out_.trace_position.emplace(trace[t], std::pair{out_.traces.size(), t});
      if (const auto g = host_[f_][last ? 1 : 0]; g >= 0) {
        if (!junction.emplace(static_cast<std::size_t>(g), trace).second)
          throw std::invalid_argument("two faults end on fault " +
                                      grids_.model->faults[static_cast<std::size_t>(g)].name +
                                      ", not supported in fault bands yet");
      }
      out_.traces.push_back(std::move(trace));
    }
  }

  const GridStack& grids_;
  const FaultLips& lips_;
  const std::vector<std::array<std::int32_t, 2>>& host_;
  std::size_t f_;
  double tolerance_;
  VolumeMesh& mesh_;
  FaultSurface& out_;
  std::vector<std::size_t> cut_;  // the horizons the fault cuts, from the top down
  Strike strike_{};
  Chains lip_points_;  // per horizon and side, with the points where a lip crosses a junction line
  std::map<std::int64_t, std::size_t> on_line_;  // a junction line's points -> their positions on it
};

}  // namespace

std::vector<std::array<std::int32_t, 2>> fault_hosts(const FaultLips& lips) {
  const std::size_t nf = lips.size();
  std::vector<std::array<std::int32_t, 2>> host(nf, {-1, -1});
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t h = 0; h < lips[f].size(); ++h) {
      if (lips[f][h].nodes.empty()) continue;
      for (const int end : {0, 1}) {
        const std::size_t n = end == 0 ? lips[f][h].nodes.front() : lips[f][h].nodes.back();
        for (std::size_t g = 0; g < nf; ++g)
          if (g != f && std::find(lips[g][h].nodes.begin(), lips[g][h].nodes.end(), n) != lips[g][h].nodes.end())
            host[f][static_cast<std::size_t>(end)] = static_cast<std::int32_t>(g);
      }
    }
  return host;
}

std::vector<std::array<std::int32_t, 3>> zip_by_strike(const std::vector<double>& p, const std::vector<double>& q,
                                                       std::size_t x, std::size_t p_end, std::size_t y,
                                                       std::size_t q_end) {
  std::vector<std::array<std::int32_t, 3>> triangles;
  auto qi = [](std::size_t t) { return -static_cast<std::int32_t>(t) - 1; };
  while (x < p_end || y < q_end) {
    if (y == q_end || (x < p_end && p[x + 1] <= q[y + 1])) {
      triangles.push_back({static_cast<std::int32_t>(x), static_cast<std::int32_t>(x + 1), qi(y)});
      ++x;
    } else {
      triangles.push_back({static_cast<std::int32_t>(x), qi(y + 1), qi(y)});
      ++y;
    }
  }
  return triangles;
}

std::vector<FaultSurface::Triangle> split_on_edges(
    const std::vector<FaultSurface::Triangle>& triangles,
    const std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::int64_t>>& points) {
  std::vector<FaultSurface::Triangle> split;
  for (const auto& t : triangles) {
    bool done = false;
    for (int k = 0; k < 3 && !done; ++k) {
      const std::int64_t u = t.corners[k], v = t.corners[(k + 1) % 3], w = t.corners[(k + 2) % 3];
      auto it = points.find({u, v});
      bool reversed = false;
      if (it == points.end()) {
        it = points.find({v, u});
        reversed = true;
      }
      if (it == points.end()) continue;
      std::vector<std::int64_t> fan{u};
      if (reversed)
        fan.insert(fan.end(), it->second.rbegin(), it->second.rend());
      else
        fan.insert(fan.end(), it->second.begin(), it->second.end());
      fan.push_back(v);
      for (std::size_t e = 0; e + 1 < fan.size(); ++e) split.push_back({{fan[e], fan[e + 1], w}, t.layers, t.tag});
      done = true;
    }
    if (!done) split.push_back(t);
  }
  return split;
}

FaultSurface rebuild_faults(const GridStack& grids, const FaultLips& lips, VolumeMesh& mesh) {
  FaultSurface out;
  const std::size_t nf = grids.model->faults.size();
  double extent = 0;
  for (const double v : mesh.points) extent = std::max(extent, std::abs(v));
  const double tolerance = 1e-7 * extent;
  // Where a fault ends on another (modelA5's f3 on f1): its host. The host's lips on that side
  // jump there by the throw (two copies of the junction node); the fault's ends, from the top
  // down, are the junction line on the host, which both must share: the fault is rebuilt first,
  // its host then meets that line.
  const auto host = fault_hosts(lips);
  for (std::size_t f = 0; f < nf; ++f)
    for (const std::int32_t g : host[f])
      if (g >= 0 && (host[static_cast<std::size_t>(g)][0] >= 0 || host[static_cast<std::size_t>(g)][1] >= 0))
        throw std::invalid_argument("fault " + grids.model->faults[static_cast<std::size_t>(g)].name +
                                    " ends on a fault and another ends on it, not supported in fault bands yet");
  std::vector<std::size_t> sequence;  // faults that end on another first
  for (std::size_t f = 0; f < nf; ++f)
    if (host[f][0] >= 0 || host[f][1] >= 0) sequence.push_back(f);
  for (std::size_t f = 0; f < nf; ++f)
    if (host[f][0] < 0 && host[f][1] < 0) sequence.push_back(f);
  std::map<std::size_t, std::vector<std::int64_t>> junction;  // host -> the junction line, from the top down
  // Points a host's lips add on a junction line's edges (u, v), in order from u: the fault
  // that ends there splits its triangles on those edges once every fault is rebuilt.
  JunctionPoints junction_points;
  for (const std::size_t f : sequence)
    FaultRebuild(grids, lips, host, f, tolerance, mesh, out).run(junction, junction_points);
  if (!junction_points.empty()) out.triangles = split_on_edges(out.triangles, junction_points);
  return out;
}

}  // namespace basinmesh::assembly
