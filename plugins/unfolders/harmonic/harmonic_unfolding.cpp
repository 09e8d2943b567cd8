#include "harmonic_unfolding.hpp"

#include "horizon_sewing.hpp"
#include "mean_value_embedding.hpp"
#include "projected_embedding.hpp"

#include <basinmesh/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace basinmesh::unfolding {
namespace {

constexpr std::size_t kReferenceSamples = 513;
constexpr int kUntangleRings = 8;  // the widest patch the projection's folds are placed again in

std::string at(const Vec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  return buffer;
}

struct Box {
  double x0 = std::numeric_limits<double>::max(), x1 = -std::numeric_limits<double>::max();
  double y0 = std::numeric_limits<double>::max(), y1 = -std::numeric_limits<double>::max();
  [[nodiscard]] std::array<Vec2, 4> corners() const { return {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}}; }
  // The nearest point of the box outline.
  [[nodiscard]] Vec2 onto_border(const Vec2& p) const {
    const double x = std::clamp(p[0], x0, x1);
    const double y = std::clamp(p[1], y0, y1);
    const std::array<double, 4> d{x - x0, x1 - x, y - y0, y1 - y};
    switch (std::min_element(d.begin(), d.end()) - d.begin()) {
      case 0:
        return {x0, y};
      case 1:
        return {x1, y};
      case 2:
        return {x, y0};
      default:
        return {x, y1};
    }
  }
};

Vec2 lerp(const Vec2& a, const Vec2& b, double t) { return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}; }

// A path's point at normalised parameter s (piecewise linear in its vertices' t).
Vec2 at_parameter(const std::vector<Vec2>& points, const std::vector<double>& t, double s) {
  const auto it = std::upper_bound(t.begin(), t.end(), s);
  if (it == t.begin()) return points.front();
  if (it == t.end()) return points.back();
  const auto k = static_cast<std::size_t>(it - t.begin());
  const double span = t[k] - t[k - 1];
  return lerp(points[k - 1], points[k], span > 0 ? (s - t[k - 1]) / span : 0.0);
}

struct Work {
  SewnHorizon sewn;
  std::array<std::size_t, 4> corners{};  // positions in sewn.border
  std::string where;
};

// The border loop positions nearest to the box corners, the loop rotated to start at SW.
void find_corners(Work& w, const Box& box) {
  auto& border = w.sewn.border;
  const auto targets = box.corners();
  std::array<std::size_t, 4> at_corner{};
  for (int c = 0; c < 4; ++c) {
    double best = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k < border.size(); ++k) {
      const Vec3& p = w.sewn.vertex_xyz[border[k]];
      if (const double d = std::hypot(p[0] - targets[c][0], p[1] - targets[c][1]); d < best) {
        best = d;
        at_corner[c] = k;
      }
    }
  }
  const std::size_t shift = at_corner[0];
  std::rotate(border.begin(), border.begin() + static_cast<std::ptrdiff_t>(shift), border.end());
  std::rotate(w.sewn.border_length.begin(), w.sewn.border_length.begin() + static_cast<std::ptrdiff_t>(shift),
              w.sewn.border_length.end());
  const std::size_t n = border.size();
  for (int c = 0; c < 4; ++c) w.corners[c] = (at_corner[c] + n - shift) % n;
  if (!(w.corners[1] > 0 && w.corners[2] > w.corners[1] && w.corners[3] > w.corners[2]))
    throw std::invalid_argument(w.where +
                                ": its border does not pass near the box corners SW, SE, NE, NW in "
                                "counter-clockwise order (is the horizon bounded by the box sides?)");
}

// Border positions: the given fixed loop positions, the rest by 3D arc length between them.
void place_border(const Work& w, const std::vector<std::pair<std::size_t, Vec2>>& anchors,
                  std::vector<std::optional<Vec2>>& fixed) {
  const auto& border = w.sewn.border;
  const std::size_t n = border.size();
  for (std::size_t a = 0; a < anchors.size(); ++a) {
    const auto& [from, p] = anchors[a];
    const auto& [to_raw, q] = anchors[(a + 1) % anchors.size()];
    const std::size_t to = a + 1 == anchors.size() ? to_raw + n : to_raw;
    double total = 0;
    for (std::size_t k = from; k < to; ++k) total += w.sewn.border_length[k % n];
    double run = 0;
    for (std::size_t k = from; k < to; ++k) {
      fixed[border[k % n]] = lerp(p, q, total > 0 ? run / total : 0.0);
      run += w.sewn.border_length[k % n];
    }
  }
}

std::vector<Vec2> path_points(const UnfoldedHorizon& h, const FaultPath& path) {
  std::vector<Vec2> out;
  out.reserve(path.vertices.size());
  for (const auto v : path.vertices) out.push_back(h.uv[v]);
  return out;
}

// A triangle whose three vertices are all held (border or fault path) is
// squeezed flat when they are laid on one line or curve. Flipping its free
// edge towards a free vertex gives two triangles with a free corner each.
std::size_t flip_held_triangles(SewnHorizon& sewn) {
  UnfoldedHorizon& h = sewn.horizon;
  std::vector<bool> held(sewn.vertex_xyz.size(), false);
  std::set<std::pair<std::uint32_t, std::uint32_t>> path_edges;
  for (const auto v : sewn.border) held[v] = true;
  for (const auto& path : h.fault_paths)
    for (std::size_t k = 0; k < path.vertices.size(); ++k) {
      held[path.vertices[k]] = true;
      if (k + 1 < path.vertices.size()) path_edges.insert(std::minmax(path.vertices[k], path.vertices[k + 1]));
    }
  auto key = [](std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32U) | b; };
  std::unordered_map<std::uint64_t, std::size_t> owner;
  for (std::size_t t = 0; t < h.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) owner[key(h.triangles[t][k], h.triangles[t][(k + 1) % 3])] = t;
  std::size_t flips = 0;
  for (std::size_t t = 0; t < h.triangles.size(); ++t) {
    const auto tri = h.triangles[t];
    if (!(held[tri[0]] && held[tri[1]] && held[tri[2]])) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], c = tri[(k + 1) % 3], b = tri[(k + 2) % 3];  // edge a->c, apex b
      if (path_edges.count(std::minmax(a, c))) continue;
      const auto it = owner.find(key(c, a));
      if (it == owner.end()) continue;
      const std::size_t u = it->second;
      const auto& other = h.triangles[u];
      int m = 0;
      while (other[m] == a || other[m] == c) ++m;
      const std::uint32_t d = other[m];
      if (held[d]) continue;
      // (a, c, b) and (c, a, d) become (b, a, d) and (b, d, c), xyz corners carried along.
      auto xyz_of = [&](std::size_t tt, std::uint32_t v) {
        for (int q = 0; q < 3; ++q)
          if (h.triangles[tt][q] == v) return h.triangle_xyz[tt][q];
        return h.triangle_xyz[tt][0];
      };
      const std::array<std::uint32_t, 3> first{b, a, d}, second{b, d, c};
      const std::array<std::uint32_t, 3> first_xyz{xyz_of(t, b), xyz_of(t, a), xyz_of(u, d)};
      const std::array<std::uint32_t, 3> second_xyz{xyz_of(t, b), xyz_of(u, d), xyz_of(t, c)};
      owner.erase(key(a, c));
      owner.erase(key(c, a));
      h.triangles[t] = first;
      h.triangles[u] = second;
      h.triangle_xyz[t] = first_xyz;
      h.triangle_xyz[u] = second_xyz;
      for (const std::size_t tt : {t, u})
        for (int q = 0; q < 3; ++q) owner[key(h.triangles[tt][q], h.triangles[tt][(q + 1) % 3])] = tt;
      ++flips;
      break;
    }
  }
  return flips;
}

// For the projection the Coons corners are where the border turns most seen from above (the box's
// corners, whether or not its sides run along x and y), the first the one nearest the xy box's SW.
void find_turning_corners(Work& w, const Box& box) {
  auto& border = w.sewn.border;
  const std::size_t n = border.size();
  if (n < 4) throw std::invalid_argument(w.where + ": its border has fewer than four corners");
  auto xy = [&](std::size_t k) {
    const Vec3& p = w.sewn.vertex_xyz[border[k % n]];
    return Vec2{p[0], p[1]};
  };
  std::vector<std::pair<double, std::size_t>> turn;  // (minus the turning angle, position)
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = xy(k + n - 1), o = xy(k), b = xy(k + 1);
    const double ux = o[0] - a[0], uy = o[1] - a[1], vx = b[0] - o[0], vy = b[1] - o[1];
    turn.emplace_back(-std::atan2(ux * vy - uy * vx, ux * vx + uy * vy), k);
  }
  std::sort(turn.begin(), turn.end());
  std::vector<std::size_t> picked;
  for (std::size_t c = 0; c < 4; ++c) picked.push_back(turn[c].second);
  std::sort(picked.begin(), picked.end());
  const auto sw = box.corners()[0];
  std::size_t first = 0;
  for (std::size_t c = 1; c < picked.size(); ++c)
    if (std::hypot(xy(picked[c])[0] - sw[0], xy(picked[c])[1] - sw[1]) <
        std::hypot(xy(picked[first])[0] - sw[0], xy(picked[first])[1] - sw[1]))
      first = c;
  const std::size_t shift = picked[first];
  std::rotate(border.begin(), border.begin() + static_cast<std::ptrdiff_t>(shift), border.end());
  std::rotate(w.sewn.border_length.begin(), w.sewn.border_length.begin() + static_cast<std::ptrdiff_t>(shift),
              w.sewn.border_length.end());
  for (int c = 0; c < 4; ++c) w.corners[c] = (picked[(first + c) % 4] + n - shift) % n;
}

// Where the projection folds triangles (slivers beside a sewn lip), the free vertices within a few
// rings of them are placed again by the mean-value embedding, everything else where it is: a
// convex combination of neighbours inside a patch, one ring wider each time it still folds.
void untangle(UnfoldedHorizon& h, std::size_t n, const std::vector<std::optional<Vec2>>& fixed) {
  std::vector<std::vector<std::uint32_t>> next(n);
  for (const auto& t : h.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]].push_back(t[(k + 1) % 3]), next[t[(k + 1) % 3]].push_back(t[k]);
  for (int rings = 2; rings <= kUntangleRings; ++rings) {
    const auto folded = folded_triangles(h);
    if (folded.empty()) return;
    std::vector<std::uint8_t> patch(n, 0);
    for (const auto t : folded)
      for (const auto v : h.triangles[t]) patch[v] = 1;
    for (int r = 0; r < rings; ++r) {
      std::vector<std::uint8_t> grown = patch;
      for (std::size_t v = 0; v < n; ++v)
        if (patch[v])
          for (const auto u : next[v]) grown[u] = 1;
      patch = std::move(grown);
    }
    std::vector<std::optional<Vec2>> held(n);
    for (std::size_t v = 0; v < n; ++v)
      if (!patch[v] || fixed[v]) held[v] = fixed[v] ? *fixed[v] : h.uv[v];
    h.uv = mean_value_embedding(h, n, held);
  }
}

void embed(Work& w, const std::vector<std::optional<Vec2>>& fixed, const std::string& advice, bool projection) {
  UnfoldedHorizon& h = w.sewn.horizon;
  h.uv = projection ? projected_embedding(h, w.sewn.vertex_xyz.size(), fixed)
                    : mean_value_embedding(h, w.sewn.vertex_xyz.size(), fixed);
  if (projection) untangle(h, w.sewn.vertex_xyz.size(), fixed);
  if (const auto folded = folded_triangles(h); !folded.empty()) {
    std::string corners;
    for (const auto v : h.triangles[folded.front()]) {
      char b[64];
      std::snprintf(b, sizeof b, " (%.6g, %.6g)", h.uv[v][0], h.uv[v][1]);
      corners += b;
    }
    throw std::invalid_argument(w.where + ": the unfolding folds " + std::to_string(folded.size()) +
                                " triangles, the first at " + at(h.xyz[h.triangle_xyz[folded.front()][0]]) +
                                " (unfolded corners" + corners + ")" + advice);
  }
}

}  // namespace

std::string counts(const UnfoldedModel& unfolded) {
  std::size_t triangles = 0, paths = 0;
  for (const auto& h : unfolded.horizons) {
    triangles += h.triangles.size();
    paths += h.fault_paths.size();
  }
  return std::to_string(triangles) + " triangles, " + std::to_string(paths) + " fault paths";
}

UnfoldedModel unfold_harmonic(const std::shared_ptr<const BasinModel>& model, const HarmonicSettings& settings,
                              const Progress& progress) {
  if (model->horizons.empty()) throw std::invalid_argument("the model has no horizon to unfold");
  if (settings.projection && settings.shared_fault_paths)
    throw std::invalid_argument(
        "the projection keeps each horizon's own fault traces: shared fault paths need the "
        "mean-value flattening (unfolders.harmonic)");
  Box box;
  for (const auto& s : model->horizons)
    for (const auto v : s.mesh.vertices()) {
      const auto& p = s.mesh.point(v);
      box.x0 = std::min(box.x0, p[0]);
      box.x1 = std::max(box.x1, p[0]);
      box.y0 = std::min(box.y0, p[1]);
      box.y1 = std::max(box.y1, p[1]);
    }
  std::vector<std::string> fault_names;
  for (const auto& f : model->faults) fault_names.push_back(f.name);
  const auto corners = box.corners();
  const std::size_t nh = model->horizons.size();
  const double steps = settings.shared_fault_paths ? 2.0 * static_cast<double>(nh) : static_cast<double>(nh);

  std::vector<Work> work(nh);
  std::mutex reporting;
  std::size_t unfolded = 0;
  parallel_for(nh, settings.threads, [&](std::size_t k) {
    Work& w = work[k];
    w.where = "horizon " + model->horizons[k].name;
    w.sewn = sew_horizon(model->horizons[k], w.where, fault_names);
    if (settings.projection)
      find_turning_corners(w, box);
    else
      find_corners(w, box);
    flip_held_triangles(w.sewn);
    std::vector<std::optional<Vec2>> fixed(w.sewn.vertex_xyz.size());
    if (settings.projection) {
      for (const auto v : w.sewn.border) fixed[v] = Vec2{w.sewn.vertex_xyz[v][0], w.sewn.vertex_xyz[v][1]};
      embed(w, fixed,
            ": the projection is not one-to-one here (a horizon not single-valued in xy, or a fault gap wider than "
            "the triangles around it can close); try unfolders.harmonic",
            true);
    } else {
      std::vector<std::pair<std::size_t, Vec2>> anchors;
      for (int c = 0; c < 4; ++c) anchors.emplace_back(w.corners[c], corners[c]);
      place_border(w, anchors, fixed);
      embed(w, fixed, "", false);
    }
    const std::lock_guard<std::mutex> lock(reporting);
    if (progress) progress(static_cast<double>(++unfolded) / steps);
  });

  if (settings.shared_fault_paths) {
    // Orient every trace of a fault like its first one, then average them.
    std::map<std::int32_t, std::vector<std::pair<std::size_t, std::size_t>>> traces;  // fault -> (horizon, path)
    for (std::size_t k = 0; k < nh; ++k)
      for (std::size_t p = 0; p < work[k].sewn.horizon.fault_paths.size(); ++p)
        traces[work[k].sewn.horizon.fault_paths[p].fault].emplace_back(k, p);
    std::map<std::int32_t, std::vector<Vec2>> reference;
    for (auto& [f, list] : traces) {
      const auto& first = work[list.front().first].sewn;
      const auto ref = path_points(first.horizon, first.horizon.fault_paths[list.front().second]);
      std::vector<Vec2> mean(kReferenceSamples, Vec2{0, 0});
      for (const auto& [k, p] : list) {
        auto& sewn = work[k].sewn;
        auto& path = sewn.horizon.fault_paths[p];
        if (path.ends_on != BorderTag::kNone || path.starts_on != BorderTag::kNone)
          throw std::invalid_argument(work[k].where + ": fault " + fault_names.at(static_cast<std::size_t>(f)) +
                                      " ends on fault " + fault_names.at(static_cast<std::size_t>(path.ends_on)) +
                                      ": fault_paths: shared does not place faults that meet yet (use own)");
        auto& t = sewn.path_t[p];
        auto points = path_points(sewn.horizon, path);
        auto d = [](const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); };
        if ((!path.ends_inside || path.starts_inside) &&
            d(points.front(), ref.back()) + d(points.back(), ref.front()) <
                d(points.front(), ref.front()) + d(points.back(), ref.back())) {
          std::reverse(path.vertices.begin(), path.vertices.end());
          std::reverse(points.begin(), points.end());
          std::reverse(t.begin(), t.end());
          for (double& s : t) s = 1.0 - s;
        }
        for (std::size_t m = 0; m < kReferenceSamples; ++m) {
          const Vec2 q = at_parameter(points, t, static_cast<double>(m) / (kReferenceSamples - 1));
          mean[m][0] += q[0] / static_cast<double>(list.size());
          mean[m][1] += q[1] / static_cast<double>(list.size());
        }
      }
      const auto& first_path = work[list.front().first].sewn.horizon.fault_paths[list.front().second];
      for (const auto& [k, p] : list)
        if (const auto& other = work[k].sewn.horizon.fault_paths[p];
            other.ends_inside != first_path.ends_inside || other.starts_inside != first_path.starts_inside)
          throw std::invalid_argument(work[k].where + ": fault " + fault_names.at(static_cast<std::size_t>(f)) +
                                      " ends inside this horizon where it does not on horizon " +
                                      model->horizons[list.front().first].name +
                                      ": fault_paths: shared cannot average such traces (use own)");
      if (!first_path.starts_inside) mean.front() = box.onto_border(mean.front());
      if (!first_path.ends_inside) mean.back() = box.onto_border(mean.back());
      reference[f] = std::move(mean);
    }
    std::vector<double> samples(kReferenceSamples);
    for (std::size_t m = 0; m < kReferenceSamples; ++m) samples[m] = static_cast<double>(m) / (kReferenceSamples - 1);
    for (std::size_t k = 0; k < nh; ++k) {
      Work& w = work[k];
      auto& h = w.sewn.horizon;
      std::vector<std::optional<Vec2>> fixed(w.sewn.vertex_xyz.size());
      std::vector<std::pair<std::size_t, Vec2>> anchors;
      for (int c = 0; c < 4; ++c) anchors.emplace_back(w.corners[c], corners[c]);
      for (std::size_t p = 0; p < h.fault_paths.size(); ++p) {
        const auto& path = h.fault_paths[p];
        const auto& ref = reference.at(path.fault);
        const auto& t = w.sewn.path_t[p];
        for (std::size_t v = 0; v < path.vertices.size(); ++v)
          fixed[path.vertices[v]] = at_parameter(ref, samples, t[v]);
        for (const std::size_t end : {std::size_t{0}, path.vertices.size() - 1}) {
          if ((end > 0 && path.ends_inside) || (end == 0 && path.starts_inside)) continue;
          const auto it = std::find(w.sewn.border.begin(), w.sewn.border.end(), path.vertices[end]);
          if (it == w.sewn.border.end())
            throw std::invalid_argument(w.where + ": fault " + fault_names.at(static_cast<std::size_t>(path.fault)) +
                                        " does not reach the border at " + at(w.sewn.vertex_xyz[path.vertices[end]]));
          anchors.emplace_back(static_cast<std::size_t>(it - w.sewn.border.begin()), *fixed[path.vertices[end]]);
        }
      }
      std::sort(anchors.begin(), anchors.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      place_border(w, anchors, fixed);
      embed(w, fixed, ": with every fault on one shared path the unfolding is not one-to-one; try fault_paths: own",
            false);
      if (progress) progress(static_cast<double>(nh + k + 1) / steps);
    }
  }

  UnfoldedModel out;
  out.model = model;
  out.horizons.reserve(nh);
  for (auto& w : work) {
    UnfoldedHorizon& h = w.sewn.horizon;
    h.border.closed = true;
    for (const auto v : w.sewn.border) h.border.points.push_back(h.uv[v]);
    h.border_corners = w.corners;
    for (auto& path : h.fault_paths) path.path.points = path_points(h, path);
    out.horizons.push_back(std::move(h));
  }
  return out;
}

}  // namespace basinmesh::unfolding
