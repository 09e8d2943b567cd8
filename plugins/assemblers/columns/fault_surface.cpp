#include "fault_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace basinmesh::assembly {

FaultSurface rebuild_faults(const GridStack& grids, const FaultLips& lips, VolumeMesh& mesh) {
  FaultSurface out;
  const std::size_t nh = grids.horizons.size(), nf = grids.model->faults.size();
  double extent = 0;
  for (const double v : mesh.points) extent = std::max(extent, std::abs(v));
  const double tolerance = 1e-7 * extent;
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& fault_lips = lips[f];
    const Vec3 a = mesh.point(fault_lips[0].point[0].front()), b = mesh.point(fault_lips[0].point[0].back());
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    auto s_of = [&](const Vec3& p) { return ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / length; };
    // z of a lip at strike position s, interpolated (s increases along every lip: checked).
    auto z_at = [&](const std::vector<std::int64_t>& lip, double s, bool& inside) {
      inside = false;
      for (std::size_t t = 0; t + 1 < lip.size(); ++t) {
        const Vec3 p = mesh.point(lip[t]), q = mesh.point(lip[t + 1]);
        const double sp = s_of(p), sq = s_of(q);
        if (s < sp || s > sq || sq <= sp) continue;
        inside = true;
        return p[2] + (q[2] - p[2]) * (s - sp) / (sq - sp);
      }
      return 0.0;
    };
    // Matched nodes may step back a little along the strike; half a grid step is the limit.
    for (std::size_t h = 0; h < nh; ++h)
      for (const auto& lip : fault_lips[h].point) {
        const double step =
            (s_of(mesh.point(lip.back())) - s_of(mesh.point(lip.front()))) / static_cast<double>(lip.size() - 1);
        for (std::size_t t = 0; t + 1 < lip.size(); ++t)
          if (s_of(mesh.point(lip[t + 1])) < s_of(mesh.point(lip[t])) - 0.5 * step)
            throw std::invalid_argument("fault " + grids.model->faults[f].name + " on horizon " +
                                        grids.model->horizons[h].name +
                                        ": its trace turns back along the strike, not supported in fault bands yet");
      }
    // Where p and q overlap along the strike, z_p - z_q at every vertex of either, by strike.
    auto gaps = [&](const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& q) {
      std::vector<std::pair<double, double>> gap;
      for (const auto& [x, y, sign] : {std::tuple{&p, &q, 1.0}, std::tuple{&q, &p, -1.0}})
        for (const auto v : *x) {
          bool inside = false;
          const Vec3 pv = mesh.point(v);
          const double z = z_at(*y, s_of(pv), inside);
          if (inside) gap.emplace_back(s_of(pv), sign * (pv[2] - z));
        }
      std::sort(gap.begin(), gap.end());
      return gap;
    };
    // The left lip of horizon l above the right lip of horizon r where they start to overlap
    // along the strike (lips that cross further on swap their tails there, below).
    auto above = [&](std::size_t l, std::size_t r) {
      for (const auto& [at, gap] : gaps(fault_lips[l].point[0], fault_lips[r].point[1]))
        if (std::abs(gap) > tolerance) return gap > 0;
      return true;
    };
    std::vector<std::pair<std::size_t, int>> order;  // (horizon, side) from the top of the fault down
    std::size_t l = 0, r = 0;
    while (l < nh || r < nh) {
      if (r == nh || (l < nh && above(l, r)))
        order.emplace_back(l++, 0);
      else
        order.emplace_back(r++, 1);
    }
    // The fault as slots from its top down, each a chain of lip points. Where the throw grows
    // past a layer's thickness, a lip crosses one of the other side (modelA4's F1): both get a
    // point at the crossing and the two slots swap their tails there, so that slots never cross
    // and the lips touch at that point (the two horizons meet on the fault).
    using LipId = std::pair<std::size_t, int>;  // (horizon, side)
    struct Slot {
      std::vector<std::int64_t> points;
      std::vector<std::pair<double, LipId>> owner;  // from strike s on, whose lip the slot follows
      [[nodiscard]] LipId at(double s) const {
        std::size_t k = 0;
        while (k + 1 < owner.size() && owner[k + 1].first <= s) ++k;
        return owner[k].second;
      }
    };
    std::vector<Slot> slots;
    for (const auto& [h, side] : order)
      slots.push_back({fault_lips[h].point[static_cast<std::size_t>(side)], {{-1e300, LipId{h, side}}}});
    // The segment of a chain that spans strike s.
    auto segment = [&](const std::vector<std::int64_t>& chain, double s) {
      for (std::size_t t = 0; t + 2 < chain.size(); ++t)
        if (s_of(mesh.point(chain[t + 1])) >= s) return t;
      return chain.size() - 2;
    };
    for (std::size_t pass = 0, swapped = 1; swapped > 0; ++pass) {
      if (pass > 4 * nh * nh)
        throw std::invalid_argument("fault " + grids.model->faults[f].name +
                                    ": its lips cross too often to be sorted, not supported in fault bands yet");
      swapped = 0;
      for (std::size_t m = 0; m + 1 < slots.size(); ++m) {
        Slot& upper = slots[m];
        Slot& lower = slots[m + 1];
        // The first point where the upper slot goes below the lower one, and the last before it.
        const auto gap = gaps(upper.points, lower.points);
        std::size_t k = 0;
        while (k < gap.size() && gap[k].second >= -tolerance) ++k;
        if (k == gap.size() || k == 0) continue;
        const auto [s0, g0] = gap[k - 1];
        const auto [s1, g1] = gap[k];
        const double s = g0 > 0 ? s0 + (s1 - s0) * g0 / (g0 - g1) : s0;
        const LipId one = upper.at(s), other = lower.at(s);
        const std::size_t i = segment(upper.points, s), j = segment(lower.points, s);
        if (one.second == other.second) {
          const Vec3 near = mesh.point(upper.points[i]);
          char at[120];
          std::snprintf(at, sizeof at, " near (%.0f, %.0f, %.0f)", near[0], near[1], near[2]);
          throw std::invalid_argument("fault " + grids.model->faults[f].name + ": the lips of horizons " +
                                      grids.model->horizons[one.first].name + " and " +
                                      grids.model->horizons[other.first].name + " on the same side cross" + at +
                                      " (horizons that cross), not supported");
        }
        // The crossing: on each chain's segment at strike s, the point between the two.
        auto on = [&](const std::vector<std::int64_t>& chain, std::size_t t) {
          const Vec3 p = mesh.point(chain[t]), q = mesh.point(chain[t + 1]);
          const double sp = s_of(p), sq = s_of(q);
          const double w = sq > sp ? std::clamp((s - sp) / (sq - sp), 0.0, 1.0) : 0.0;
          return Vec3{p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1]), p[2] + w * (q[2] - p[2])};
        };
        const Vec3 pu = on(upper.points, i), pl = on(lower.points, j);
        const auto x = static_cast<std::int64_t>(mesh.point_count());
        mesh.add_point({(pu[0] + pl[0]) / 2, (pu[1] + pl[1]) / 2, (pu[2] + pl[2]) / 2});
        out.splits.push_back({upper.points[i], upper.points[i + 1], x});
        out.splits.push_back({lower.points[j], lower.points[j + 1], x});
        auto joined = [&](const Slot& head, std::size_t h, const Slot& tail, std::size_t t) {
          Slot slot;
          slot.points.assign(head.points.begin(), head.points.begin() + static_cast<std::ptrdiff_t>(h) + 1);
          slot.points.push_back(x);
          slot.points.insert(slot.points.end(), tail.points.begin() + static_cast<std::ptrdiff_t>(t) + 1,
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
        ++swapped;
        ++out.crossings;
      }
    }
    // Whether a slot's first (or last) point is a tip of its lip (not on the box's side).
    auto at_tip = [&](const Slot& slot, bool last) {
      const auto [h, side] = last ? slot.owner.back().second : slot.owner.front().second;
      const std::size_t n = last ? lips[f][h].nodes.back() : lips[f][h].nodes.front();
      const std::size_t i = n % grids.ni, j = n / grids.ni;
      return i > 0 && j > 0 && i + 1 < grids.ni && j + 1 < grids.nj;
    };
    // Where one chain of a strip ends at its tip well before the other, the fault's tip line runs
    // from that tip to the other chain's end: the strip is closed along it, with a point on it
    // across every point of the other chain, instead of a fan of needles from the tip (on
    // modelA4 a fan 3 km long and 90 m wide, which TetGen failed on).
    auto close_along_tips = [&](const Slot& upper, const Slot& lower, std::vector<std::int64_t>& p,
                                std::vector<std::int64_t>& q) {
      for (const bool last : {false, true})
        for (const bool p_short : {true, false}) {
          std::vector<std::int64_t>& shorter = p_short ? p : q;
          const std::vector<std::int64_t>& longer = p_short ? q : p;
          if (!at_tip(p_short ? upper : lower, last)) continue;
          const Vec3 tip = mesh.point(last ? shorter.back() : shorter.front());
          const Vec3 end = mesh.point(last ? longer.back() : longer.front());
          const double s_tip = s_of(tip), s_end = s_of(end);
          std::vector<std::int64_t> line;  // along the tip line, from the tip's side outwards
          for (std::size_t k = 1; k + 1 < longer.size(); ++k) {
            const std::int64_t v = last ? longer[k] : longer[longer.size() - 1 - k];
            const double s = s_of(mesh.point(v));
            if (last ? s <= s_tip : s >= s_tip) continue;
            const double w = (s - s_tip) / (s_end - s_tip);
            const auto id = static_cast<std::int64_t>(mesh.point_count());
            mesh.add_point(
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
          out.tip_points += line.size() - 1;
        }
    };
    // Each pair of slots zipped along the strike. A triangle's layers on each side: below the
    // deepest lip of that side among the slots above it, at the triangle's strike.
    for (std::size_t m = 0; m + 1 < slots.size(); ++m) {
      std::vector<std::int64_t> p = slots[m].points, q = slots[m + 1].points;
      close_along_tips(slots[m], slots[m + 1], p, q);
      auto emit = [&](std::int64_t u, std::int64_t v, std::int64_t w) {
        const double s = (s_of(mesh.point(u)) + s_of(mesh.point(v)) + s_of(mesh.point(w))) / 3;
        std::array<std::int32_t, 2> side_layer{-1, -1};
        for (std::size_t k = 0; k <= m; ++k) {
          const auto [h, side] = slots[k].at(s);
          side_layer[static_cast<std::size_t>(side)] = h + 1 < nh ? static_cast<std::int32_t>(h) : -1;
        }
        const std::array<std::int32_t, 2> layers{side_layer[0], side_layer[1] != side_layer[0] ? side_layer[1] : -1};
        out.triangles.push_back({{u, v, w}, layers, static_cast<std::int32_t>(nh + f)});
      };
      std::size_t x = 0, y = 0;
      while (x + 1 < p.size() || y + 1 < q.size()) {
        const bool advance_p =
            y + 1 == q.size() || (x + 1 < p.size() && s_of(mesh.point(p[x + 1])) <= s_of(mesh.point(q[y + 1])));
        if (advance_p) {
          emit(p[x], p[x + 1], q[y]);
          ++x;
        } else {
          emit(p[x], q[y + 1], q[y]);
          ++y;
        }
      }
    }
    for (const bool last : {false, true}) {
      std::vector<std::int64_t> trace;
      for (const Slot& slot : slots) {
        const std::int64_t v = last ? slot.points.back() : slot.points.front();
        if (trace.empty() || trace.back() != v) trace.push_back(v);
      }
      for (std::size_t t = 0; t < trace.size(); ++t)
        out.trace_position.emplace(trace[t], std::pair{out.traces.size(), t});
      out.traces.push_back(std::move(trace));
    }
  }
  return out;
}

}  // namespace basinmesh::assembly
