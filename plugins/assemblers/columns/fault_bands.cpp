#include "fault_bands.hpp"

#include "fault_surface.hpp"

#include "triangle_obstacles.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace basinmesh::assembly {
namespace {

// How far into the band the apex of a pyramid on a column cell's face goes, as a fraction of the
// face's shortest edge (the band's tetrahedra fill around it).
constexpr double kPyramidDepth = 0.35;

constexpr std::array<std::array<int, 2>, 8> kDirection{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};  // E NE N NW W SW S SE

int direction(const GridStack& grids, std::size_t from, std::size_t to) {
  const auto di = static_cast<int>(to % grids.ni) - static_cast<int>(from % grids.ni);
  const auto dj = static_cast<int>(to / grids.ni) - static_cast<int>(from / grids.ni);
  for (int d = 0; d < 8; ++d)
    if (kDirection[d][0] == di && kDirection[d][1] == dj) return d;
  throw std::logic_error("grid nodes that are not neighbours");
}

std::string where(const GridStack& grids, std::size_t h, std::int16_t f) {
  return "fault " + grids.model->faults[static_cast<std::size_t>(f)].name + " on horizon " +
         grids.model->horizons[h].name;
}

// The fault's walls on a horizon as one chain of nodes, end to end (an end may lie inside the horizon).
std::vector<std::size_t> chain(const GridStack& grids, std::size_t h, std::int16_t f) {
  const HorizonGrid& g = grids.horizons[h];
  std::map<std::size_t, std::vector<std::size_t>> next;
  for (std::uint32_t j = 0; j < grids.nj; ++j)
    for (std::uint32_t i = 0; i < grids.ni; ++i) {
      const std::size_t n = grids.node(i, j);
      const std::array<std::size_t, 4> to{grids.node(std::min(i + 1, grids.ni - 1), j),
                                          grids.node(i, std::min(j + 1, grids.nj - 1)),
                                          grids.node(std::min(i + 1, grids.ni - 1), std::min(j + 1, grids.nj - 1)), 0};
      for (int e = 0; e < 4; ++e) {
        if (g.edge_fault[n][e] != f) continue;
        std::size_t a = n, b = to[e];
        if (e == kAntiDiagonal) {
          a = grids.node(i + 1, j);
          b = grids.node(i, j + 1);
        }
        next[a].push_back(b);
        next[b].push_back(a);
      }
    }
  if (next.empty()) return {};  // the fault ends inside the model above or below the horizon
  std::vector<std::size_t> ends;
  for (const auto& [n, to] : next) {
    if (to.size() > 2)
      throw std::invalid_argument(where(grids, h, f) +
                                  ": its walls branch (faults that meet?), not supported in fault bands yet");
    if (to.size() == 1) ends.push_back(n);
  }
  if (ends.size() != 2)
    throw std::invalid_argument(where(grids, h, f) + ": its walls are not one chain, not supported yet");
  std::vector<std::size_t> out{ends[0]};
  std::size_t previous = ends[0];
  while (out.size() < next.size()) {
    const auto& to = next[out.back()];
    const std::size_t n = to[0] != previous || to.size() == 1 ? to[0] : to[1];
    previous = out.back();
    out.push_back(n);
  }
  if (out.back() != ends[1])
    throw std::invalid_argument(where(grids, h, f) + ": its walls are not one chain, not supported yet");
  return out;
}

Lip lip_of(const GridStack& grids, const PointIndex& index, std::size_t h, std::int16_t f,
           const std::vector<std::size_t>& nodes) {
  Lip lip;
  lip.nodes = nodes;
  const HorizonGrid& g = grids.horizons[h];
  for (std::size_t t = 0; t < nodes.size(); ++t) {
    const std::size_t u = nodes[t];
    // Sector s lies between directions s and s + 1; per side, the sector next to the edge from
    // the previous node and the one next to the edge to the next node.
    std::array<std::array<int, 2>, 2> sector{};
    const int ahead = t + 1 < nodes.size() ? direction(grids, u, nodes[t + 1]) : -1;
    const int behind = t > 0 ? direction(grids, u, nodes[t - 1]) : -1;
    sector[0] = {behind >= 0 ? (behind + 7) % 8 : ahead, ahead >= 0 ? ahead : (behind + 7) % 8};
    sector[1] = {behind >= 0 ? behind : (ahead + 7) % 8, ahead >= 0 ? (ahead + 7) % 8 : behind};
    const auto i = static_cast<std::uint32_t>(u % grids.ni), j = static_cast<std::uint32_t>(u / grids.ni);
    try {
      for (const int side : {0, 1}) {
        const auto& [before, after] = sector[static_cast<std::size_t>(side)];
        const std::array<std::uint8_t, 2> copies{node_copy(grids, g, i, j, before), node_copy(grids, g, i, j, after)};
        lip.copy[side].push_back(copies);
        lip.point[side].push_back(index.id(h, i, j, before));
        if (copies[1] != copies[0]) lip.point[side].push_back(index.id(h, i, j, after));
      }
    } catch (const std::out_of_range&) {
      throw std::invalid_argument(where(grids, h, f) + ": the fault runs along the box side, not supported yet");
    }
  }
  return lip;
}

// Per quad: 0 left of the fault's chain on this horizon, 1 right, -1 unknown (cut by it).
std::vector<std::int8_t> sides(const GridStack& grids, std::size_t h, std::int16_t f, const Lip& lip) {
  const HorizonGrid& g = grids.horizons[h];
  const std::size_t n = grids.nodes_per_horizon();
  std::vector<std::int32_t> component(n, -1);
  auto quad = [&](std::uint32_t i, std::uint32_t j) { return i + 1 < grids.ni && j + 1 < grids.nj; };
  auto cut = [&](std::size_t q) { return g.edge_fault[q][kDiagonal] == f || g.edge_fault[q][kAntiDiagonal] == f; };
  std::int32_t components = 0;
  std::vector<std::size_t> stack;
  for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
    for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
      const std::size_t q0 = grids.node(i, j);
      if (component[q0] >= 0 || cut(q0)) continue;
      component[q0] = components;
      stack.push_back(q0);
      while (!stack.empty()) {
        const std::size_t q = stack.back();
        stack.pop_back();
        const auto qi = static_cast<std::uint32_t>(q % grids.ni), qj = static_cast<std::uint32_t>(q / grids.ni);
        // Neighbours across the quad's four edges, unless the edge is one of the fault's walls.
        const std::array<std::array<std::int64_t, 3>, 4> across{{
            {qi + 1, qj, static_cast<std::int64_t>(g.edge_fault[grids.node(qi + 1, qj)][kNorth])},
            {qi, qj + 1, static_cast<std::int64_t>(g.edge_fault[grids.node(qi, qj + 1)][kEast])},
            {static_cast<std::int64_t>(qi) - 1, qj, static_cast<std::int64_t>(g.edge_fault[q][kNorth])},
            {qi, static_cast<std::int64_t>(qj) - 1, static_cast<std::int64_t>(g.edge_fault[q][kEast])},
        }};
        for (const auto& [ni, nj, wall] : across) {
          if (ni < 0 || nj < 0 || wall == f) continue;
          const auto ii = static_cast<std::uint32_t>(ni), jj = static_cast<std::uint32_t>(nj);
          if (!quad(ii, jj)) continue;
          const std::size_t m = grids.node(ii, jj);
          if (component[m] >= 0 || cut(m)) continue;
          component[m] = components;
          stack.push_back(m);
        }
      }
      ++components;
    }
  // A component's side: the lip copy its quads use at the chain's nodes.
  std::vector<std::int8_t> side_of(static_cast<std::size_t>(components), -1);
  constexpr std::array<std::array<int, 3>, 4> kCorner{{{0, 0, 0}, {-1, 0, 2}, {-1, -1, 4}, {0, -1, 6}}};
  for (std::size_t t = 0; t < lip.nodes.size(); ++t) {
    const auto i = static_cast<std::int64_t>(lip.nodes[t] % grids.ni);
    const auto j = static_cast<std::int64_t>(lip.nodes[t] / grids.ni);
    for (const auto& [di, dj, sector] : kCorner) {  // the quads around the node and the sector each holds
      if (i + di < 0 || j + dj < 0 || !quad(static_cast<std::uint32_t>(i + di), static_cast<std::uint32_t>(j + dj)))
        continue;
      const std::size_t q = grids.node(static_cast<std::uint32_t>(i + di), static_cast<std::uint32_t>(j + dj));
      if (component[q] < 0) continue;
      const std::uint8_t c = node_copy(grids, g, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), sector);
      auto& s = side_of[static_cast<std::size_t>(component[q])];
      auto on = [&](int side) {
        const auto& copies = lip.copy[static_cast<std::size_t>(side)][t];
        return c == copies[0] || c == copies[1];
      };
      const std::int8_t here = on(0) ? 0 : on(1) ? 1 : -1;
      s = s == -1 ? here : s == here ? s : std::int8_t{-2};
    }
  }
  std::vector<std::int8_t> out(n, -1);
  for (std::size_t q = 0; q < n; ++q)
    if (component[q] >= 0) out[q] = std::max<std::int8_t>(-1, side_of[static_cast<std::size_t>(component[q])]);
  return out;
}

}  // namespace

FaultLips fault_lips(const GridStack& grids, const PointIndex& index) {
  const std::size_t nf = grids.model->faults.size();
  FaultLips lips(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    std::optional<Vec3> strike;
    for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
      auto nodes = chain(grids, h, static_cast<std::int16_t>(f));
      if (nodes.empty()) {
        lips[f].emplace_back();
        continue;
      }
      const auto& xyz = grids.horizons[h].xyz;
      const Vec3 along{xyz[nodes.back()][0] - xyz[nodes.front()][0], xyz[nodes.back()][1] - xyz[nodes.front()][1], 0};
      if (!strike) strike = along;
      if (along[0] * (*strike)[0] + along[1] * (*strike)[1] < 0) std::reverse(nodes.begin(), nodes.end());
      lips[f].push_back(lip_of(grids, index, h, static_cast<std::int16_t>(f), nodes));
    }
  }
  return lips;
}

namespace {

class Surface {
 public:
  Surface(VolumeMesh& mesh, BandSurface& out) : mesh_(mesh), out_(out) {}

  [[nodiscard]] Vec3 point(std::int64_t id) const { return mesh_.point(id); }
  void add(std::vector<std::int64_t> polygon, std::int32_t tag, bool emit, std::int32_t horizon = -1,
           std::int32_t block = -1) {
    std::vector<std::int64_t> clean;  // consecutive repeats dropped (copies that coincide)
    for (const auto v : polygon)
      if (clean.empty() || clean.back() != v) clean.push_back(v);
    while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
    if (clean.size() < 3) return;
    if (clean.size() == 3)  // a triangle on an edge where two lips cross: in two, at the crossing
      for (int k = 0; k < 3; ++k) {
        const std::int64_t u = clean[k], v = clean[(k + 1) % 3], w = clean[(k + 2) % 3];
        const auto split = splits_.find({std::min(u, v), std::max(u, v)});
        if (split == splits_.end()) continue;
        add({u, split->second, w}, tag, emit, horizon, block);
        add({split->second, v, w}, tag, emit, horizon, block);
        return;
      }
    out_.facets.push_back({std::move(clean), tag, emit, horizon, block, layers_});
  }
  // Triangles added from now on with the edge (u, v) are cut in two at point x (on that edge).
  void split_edge(std::int64_t u, std::int64_t v, std::int64_t x) { splits_[{std::min(u, v), std::max(u, v)}] = x; }
  // The layers of the facets added from now on (CavityFacet::layers).
  void in_layers(std::int32_t a, std::int32_t b = -1) { layers_ = {a, b}; }
  // What the pyramids of add_shared_quad must not cross.
  void avoid(TriangleObstacles obstacles) { obstacles_ = std::move(obstacles); }
  // A quad as two triangles (cut along the diagonal split_quad gives).
  void add_quad(const std::array<std::int64_t, 4>& q, std::int32_t tag, bool emit, std::int32_t horizon = -1,
                std::int32_t block = -1) {
    for (const auto& t : split_quad(q)) add({t[0], t[1], t[2]}, tag, emit, horizon, block);
  }
  // A quad face of a column cell: a pyramid on it inside the band (apex `depth` from its centre
  // towards `inside`), whose four triangles the fill meets; where that pyramid would be poor or
  // cross the fault, the column cell is cut from its centre instead and the fill meets the
  // quad's two triangles.
  // `tag`: the face's own tag, written by the bands when `emit`; `horizon`: see CavityFacet.
  void add_shared_quad(const std::array<std::int64_t, 4>& q, const Vec3& inside, double depth, std::int32_t layer,
                       std::int32_t block, std::int32_t tag, bool emit, std::int32_t horizon = -1) {
    Vec3 centre{0, 0, 0};
    for (const auto v : q)
      for (int d = 0; d < 3; ++d) centre[d] += point(v)[d] / 4;
    Vec3 toward{inside[0] - centre[0], inside[1] - centre[1], inside[2] - centre[2]};
    const double length = std::hypot(toward[0], toward[1], toward[2]);
    const Vec3 apex{centre[0] + toward[0] / length * depth, centre[1] + toward[1] / length * depth,
                    centre[2] + toward[2] / length * depth};
    std::array<Vec3, 5> p{point(q[0]), point(q[1]), point(q[2]), point(q[3]), apex};
    std::array<std::int64_t, 4> base = q;
    if (cell_volume(CellType::pyramid, p) < 0) {
      std::swap(base[1], base[3]);
      std::swap(p[1], p[3]);
    }
    if (!(length > 0) || !(scaled_jacobian(CellType::pyramid, p) > kPoorPyramid) || obstacles_.crossed_by(base, apex)) {
      add_quad(q, tag, emit, horizon, block);
      out_.split_faces.insert(face_key(q));
      return;
    }
    const auto id = static_cast<std::int64_t>(mesh_.point_count());
    mesh_.add_point(apex);
    out_.pyramids.push_back({{base[0], base[1], base[2], base[3], id}, layer, block});
    for (int k = 0; k < 4; ++k) {
      add({base[k], base[(k + 1) % 4], id}, -1, false);
      obstacles_.add({base[k], base[(k + 1) % 4], id});
    }
    if (emit && tag >= 0) out_.quad_faces.push_back({q, tag});
  }

 private:
  static constexpr double kPoorPyramid = 0.05;
  VolumeMesh& mesh_;
  BandSurface& out_;
  std::array<std::int32_t, 2> layers_{-1, -1};
  TriangleObstacles obstacles_;
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> splits_;
};

// The column cells a rebuilt fault passes through, found in 3D: a fault triangle that spans a
// thick layer or fans out from a tip strays from the quads its lips' nodes span in (i,j) (the
// columns lean), and the band must hold it whole. Each triangle is sampled at a quarter of the
// grid step; a cell counts when its box holds a sample.
void mark_fault_cells(const GridStack& grids, const FaultSurface& faults, const VolumeMesh& mesh, FaultBands& bands) {
  const std::size_t nh = grids.horizons.size();
  struct Box {
    std::array<double, 3> low, high;
  };
  std::vector<std::pair<std::size_t, std::size_t>> cells;  // (layer, quad)
  std::vector<Box> boxes;
  constexpr double kBig = std::numeric_limits<double>::max();
  double x0 = kBig, y0 = kBig, x1 = -kBig, y1 = -kBig, step = 0;
  for (std::size_t k = 0; k + 1 < nh; ++k)
    for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
        Box b{{kBig, kBig, kBig}, {-kBig, -kBig, -kBig}};
        for (const std::size_t h : {k, k + 1})
          for (const auto n : {grids.node(i, j), grids.node(i + 1, j), grids.node(i, j + 1), grids.node(i + 1, j + 1)})
            for (int d = 0; d < 3; ++d) {
              b.low[d] = std::min(b.low[d], grids.horizons[h].xyz[n][d]);
              b.high[d] = std::max(b.high[d], grids.horizons[h].xyz[n][d]);
            }
        x0 = std::min(x0, b.low[0]);
        y0 = std::min(y0, b.low[1]);
        x1 = std::max(x1, b.high[0]);
        y1 = std::max(y1, b.high[1]);
        if (k == 0) step += std::hypot(b.high[0] - b.low[0], b.high[1] - b.low[1]) / std::sqrt(2.0);
        cells.emplace_back(k, grids.node(i, j));
        boxes.push_back(b);
      }
  step /= static_cast<double>((grids.ni - 1) * (grids.nj - 1));
  const double bucket = 2 * step;
  const auto nx = static_cast<std::size_t>((x1 - x0) / bucket) + 1,
             ny = static_cast<std::size_t>((y1 - y0) / bucket) + 1;
  auto column = [&](double x) { return std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, (x - x0) / bucket))); };
  auto row = [&](double y) { return std::min(ny - 1, static_cast<std::size_t>(std::max(0.0, (y - y0) / bucket))); };
  std::vector<std::vector<std::size_t>> buckets(nx * ny);
  for (std::size_t c = 0; c < boxes.size(); ++c)
    for (std::size_t v = row(boxes[c].low[1]); v <= row(boxes[c].high[1]); ++v)
      for (std::size_t u = column(boxes[c].low[0]); u <= column(boxes[c].high[0]); ++u)
        buckets[v * nx + u].push_back(c);
  const double spacing = step / 4;
  std::vector<std::uint8_t> found(cells.size(), 0);
  for (const auto& t : faults.triangles) {
    const Vec3 a = mesh.point(t.corners[0]), b = mesh.point(t.corners[1]), c = mesh.point(t.corners[2]);
    const double longest =
        std::max({std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]), std::hypot(c[0] - b[0], c[1] - b[1], c[2] - b[2]),
                  std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2])});
    const auto n = static_cast<std::size_t>(std::ceil(longest / spacing));
    for (std::size_t u = 0; u <= n; ++u)
      for (std::size_t v = 0; u + v <= n; ++v) {
        const double wu = static_cast<double>(u) / static_cast<double>(std::max<std::size_t>(n, 1));
        const double wv = static_cast<double>(v) / static_cast<double>(std::max<std::size_t>(n, 1));
        Vec3 p{};
        for (int d = 0; d < 3; ++d) p[d] = a[d] + wu * (b[d] - a[d]) + wv * (c[d] - a[d]);
        for (const std::size_t cell : buckets[row(p[1]) * nx + column(p[0])]) {
          const Box& box = boxes[cell];
          if (p[0] >= box.low[0] && p[0] <= box.high[0] && p[1] >= box.low[1] && p[1] <= box.high[1] &&
              p[2] >= box.low[2] && p[2] <= box.high[2])
            found[cell] = 1;
        }
      }
  }
  // A cell the lips' marking missed: the fault strays from the lips' quads there, and runs close
  // to the cell's sides; its ring of neighbours too gives TetGen room between the fault and the
  // pyramids on the band's sides (without it, TetGen fails on modelA4's F1 at 100 x 100).
  for (std::size_t cell = 0; cell < cells.size(); ++cell) {
    const auto [k, q] = cells[cell];
    if (!found[cell] || bands.quads[k][q] != 0) continue;
    bands.quads[k][q] = 1;
    const auto i = static_cast<std::int64_t>(q % grids.ni), j = static_cast<std::int64_t>(q / grids.ni);
    for (std::int64_t dj = -1; dj <= 1; ++dj)
      for (std::int64_t di = -1; di <= 1; ++di)
        if (i + di >= 0 && j + dj >= 0 && i + di + 1 < grids.ni && j + dj + 1 < grids.nj)
          bands.quads[k][grids.node(static_cast<std::uint32_t>(i + di), static_cast<std::uint32_t>(j + dj))] = 1;
  }
}

}  // namespace

FaultBands find_fault_bands(const GridStack& grids, const FaultLips& lips, const FaultSurface& faults,
                            const VolumeMesh& mesh) {
  const std::size_t nh = grids.horizons.size(), nq = grids.nodes_per_horizon();
  FaultBands bands;
  bands.quads.assign(nh - 1, std::vector<std::uint8_t>(nq, 0));
  auto mark = [&](std::vector<std::uint8_t>& band, std::int64_t i, std::int64_t j) {
    if (i >= 0 && j >= 0 && i + 1 < grids.ni && j + 1 < grids.nj)
      band[grids.node(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j))] = 1;
  };
  for (std::size_t f = 0; f < lips.size(); ++f) {
    const auto& fault = lips[f];
    // Where the chains cross the horizons, the quads whose side of the fault changes.
    std::vector<std::vector<std::int8_t>> side;
    for (std::size_t h = 0; h < nh; ++h) side.push_back(sides(grids, h, static_cast<std::int16_t>(f), fault[h]));
    for (std::size_t k = 0; k + 1 < nh; ++k)
      for (std::size_t q = 0; q < nq; ++q)
        if (side[k][q] >= 0 && side[k + 1][q] >= 0 && side[k][q] != side[k + 1][q]) bands.quads[k][q] = 1;
    std::size_t top = 0;  // the first horizon the fault cuts
    while (fault[top].nodes.empty()) ++top;
    const auto& first = grids.horizons[top].xyz;
    const Vec3 a = first[fault[top].nodes.front()], b = first[fault[top].nodes.back()];
    auto s_of = [&](std::size_t h, std::size_t n) {
      const Vec3& p = grids.horizons[h].xyz[n];
      return (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1]);
    };
    for (std::size_t k = 0; k + 1 < nh; ++k) {
      auto& band = bands.quads[k];
      for (const std::size_t h : {k, k + 1})
        for (const std::size_t n : fault[h].nodes)  // the (up to four) quads around every lip node
          for (std::int64_t dj = 0; dj < 2; ++dj)
            for (std::int64_t di = 0; di < 2; ++di)
              mark(band, static_cast<std::int64_t>(n % grids.ni) - di, static_cast<std::int64_t>(n / grids.ni) - dj);
      // The quads the fault sweeps between the two horizons (also where it ends inside): the two
      // chains zipped along the strike, each triangle rasterised in grid (i,j) space (a quad
      // counts when its centre or a corner lies inside).
      const auto& p = fault[k].nodes;
      const auto& q = fault[k + 1].nodes;
      if (p.empty() || q.empty()) continue;  // it ends inside the layer: its lips' quads hold it
      auto ij = [&](std::size_t n) {
        return std::array<double, 2>{static_cast<double>(n % grids.ni), static_cast<double>(n / grids.ni)};
      };
      auto triangle = [&](std::size_t u, std::size_t v, std::size_t w) {
        const auto A = ij(u), B = ij(v), C = ij(w);
        const double area = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
        if (std::abs(area) < 1e-12) return;
        auto inside = [&](double x, double y) {
          const double l1 = ((B[0] - x) * (C[1] - y) - (B[1] - y) * (C[0] - x)) / area;
          const double l2 = ((C[0] - x) * (A[1] - y) - (C[1] - y) * (A[0] - x)) / area;
          return l1 > 1e-9 && l2 > 1e-9 && 1 - l1 - l2 > 1e-9;
        };
        const auto i0 = static_cast<std::int64_t>(std::floor(std::min({A[0], B[0], C[0]}))) - 1;
        const auto i1 = static_cast<std::int64_t>(std::ceil(std::max({A[0], B[0], C[0]})));
        const auto j0 = static_cast<std::int64_t>(std::floor(std::min({A[1], B[1], C[1]}))) - 1;
        const auto j1 = static_cast<std::int64_t>(std::ceil(std::max({A[1], B[1], C[1]})));
        for (std::int64_t j = j0; j <= j1; ++j)
          for (std::int64_t i = i0; i <= i1; ++i) {
            const auto x = static_cast<double>(i), y = static_cast<double>(j);
            if (inside(x + 0.5, y + 0.5) || inside(x, y) || inside(x + 1, y) || inside(x, y + 1) ||
                inside(x + 1, y + 1))
              mark(band, i, j);
          }
      };
      std::size_t x = 0, y = 0;
      while (x + 1 < p.size() || y + 1 < q.size()) {
        if (y + 1 == q.size() || (x + 1 < p.size() && s_of(k, p[x + 1]) <= s_of(k + 1, q[y + 1]))) {
          triangle(p[x], p[x + 1], q[y]);
          ++x;
        } else {
          triangle(p[x], q[y + 1], q[y]);
          ++y;
        }
      }
    }
  }
  mark_fault_cells(grids, faults, mesh, bands);
  return bands;
}

namespace {

// Builds the closed surface around the fault bands, part by part.
class BandSurfaceBuilder {
 public:
  BandSurfaceBuilder(const GridStack& grids, const PointIndex& index, const FaultSurface& faults,
                     const FaultBands& bands, const std::vector<std::uint8_t>& halved, SubLayerPoints* sublayers,
                     VolumeMesh& mesh)
      : grids_(grids),
        index_(index),
        faults_(faults),
        bands_(bands),
        halved_(halved),
        sublayers_(sublayers),
        mesh_(mesh),
        surface_(mesh, out_),
        nh_(grids.horizons.size()),
        nf_(grids.model->faults.size()) {}

  BandSurface build() {
    add_fault_obstacles();
    for (std::size_t h = 0; h < nh_; ++h) add_horizon_faces(h);
    for (std::size_t k = 0; k + 1 < nh_; ++k) add_column_faces(k);
    add_fault_triangles();
    add_box_sides();
    return std::move(out_);
  }

 private:
  [[nodiscard]] bool in_band(std::size_t layer, std::uint32_t i, std::uint32_t j) const {
    return layer < nh_ - 1 && i + 1 < grids_.ni && j + 1 < grids_.nj && bands_.contains(layer, grids_.node(i, j));
  }
  // A column cell's vertical edge: its top, the points that divide it, its bottom.
  std::vector<std::int64_t> vertical_edge(std::int32_t layer, std::int64_t up, std::int64_t down) {
    return sublayers_ ? sublayers_->chain(layer, up, down) : std::vector<std::int64_t>{up, down};
  }

  // The faults first, so that the pyramids on the faces shared with the column cells avoid them.
  void add_fault_obstacles() {
    for (const auto& [u, v, x] : faults_.splits) surface_.split_edge(u, v, x);
    std::vector<std::array<std::int64_t, 3>> triangles;
    for (const auto& t : faults_.triangles)
      if (const auto& c = t.corners; c[0] != c[1] && c[1] != c[2] && c[2] != c[0]) triangles.push_back(c);
    surface_.avoid(TriangleObstacles(mesh_, triangles));
  }

  // Horizon h's faces over the bands: the horizon's own diagonal wall cuts a quad, else the column
  // cells' halving; a band below labels the region under the face.
  void add_horizon_faces(std::size_t h) {
    const HorizonGrid& g = grids_.horizons[h];
    for (std::uint32_t j = 0; j + 1 < grids_.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids_.ni; ++i) {
        const bool above = h > 0 && in_band(h - 1, i, j), below = in_band(h, i, j);
        if (!above && !below) continue;
        surface_.in_layers(above ? static_cast<std::int32_t>(h) - 1 : -1, below ? static_cast<std::int32_t>(h) : -1);
        const std::size_t q = grids_.node(i, j);
        const bool column_neighbour = (h > 0 && !above) || (h + 1 < nh_ && !below);
        std::uint8_t cut = g.edge_fault[q][kDiagonal] >= 0       ? 1
                           : g.edge_fault[q][kAntiDiagonal] >= 0 ? 2
                           : column_neighbour                    ? halved_[q]
                                                                 : 3;
        if (cut == 3) {  // only bands meet it
          std::array<Vec3, 4> c{};
          for (int k = 0; k < 4; ++k)
            c[k] = surface_.point(index_.id(h, i + kWhole[k].di, j + kWhole[k].dj, kWhole[k].sector));
          cut = fuller_diagonal(c);
        }
        std::vector<Part> parts{kWhole};
        if (cut == 1) parts.assign(kDiagonalHalves.begin(), kDiagonalHalves.end());
        if (cut == 2) parts.assign(kAntiHalves.begin(), kAntiHalves.end());
        for (const Part& part : parts) {
          const int m = parts.size() == 1 ? 4 : 3;
          std::array<std::int64_t, 4> ring{};
          for (int c = 0; c < m; ++c) ring[c] = index_.id(h, i + part[c].di, j + part[c].dj, part[c].sector);
          const std::size_t n0 = grids_.node(i + part[0].di, j + part[0].dj);
          const std::int32_t block =
              copy_block(g, n0, node_copy(grids_, g, i + part[0].di, j + part[0].dj, part[0].sector));
          const auto tag = static_cast<std::int32_t>(h);
          const bool emit = h == 0 || above;
          const std::int32_t labels = below ? static_cast<std::int32_t>(h) : -1;
          if (m == 4 && column_neighbour) {
            const HorizonGrid& upper = grids_.horizons[below ? h : h - 1];
            const std::int32_t band_block =
                below ? block : copy_block(upper, q, node_copy(grids_, upper, i, j, kWhole[0].sector));
            add_horizon_quad_beside_column(h, i, j, below, ring, band_block, tag, emit, labels);
          } else if (m == 4) {
            surface_.add_quad(ring, tag, emit, labels, block);
          } else {
            surface_.add({ring[0], ring[1], ring[2]}, tag, emit, labels, block);
          }
        }
      }
  }

  // A horizon quad between a band and a column cell: a pyramid into the band's side of the face, along
  // its normal, up for a band above, down for one below. (Towards the same quad on the band's other
  // horizon can point sideways where that quad's corners are copies across a fault: on modelA4 at
  // 200 x 200 a pyramid stood 3 m on the wrong side of its face.)
  void add_horizon_quad_beside_column(std::size_t h, std::uint32_t i, std::uint32_t j, bool below,
                                      const std::array<std::int64_t, 4>& ring, std::int32_t band_block,
                                      std::int32_t tag, bool emit, std::int32_t labels) {
    const std::size_t other = below ? h + 1 : h - 1;
    Vec3 centre{0, 0, 0};
    double shortest = std::numeric_limits<double>::max();
    for (int c = 0; c < 4; ++c) {
      const Vec3 o = surface_.point(index_.id(other, i + kWhole[c].di, j + kWhole[c].dj, kWhole[c].sector));
      const Vec3 a = surface_.point(ring[c]), b = surface_.point(ring[(c + 1) % 4]);
      shortest = std::min({shortest, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]),
                           std::hypot(o[0] - a[0], o[1] - a[1], o[2] - a[2])});
      for (int d = 0; d < 3; ++d) centre[d] += a[d] / 4;
    }
    const Vec3 p0 = surface_.point(ring[0]), p1 = surface_.point(ring[1]);
    const Vec3 p2 = surface_.point(ring[2]), p3 = surface_.point(ring[3]);
    const Vec3 u{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]}, v{p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
    Vec3 normal{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double sign = (normal[2] < 0) == below ? 1.0 : -1.0;  // towards the band
    const double length = std::hypot(normal[0], normal[1], normal[2]);
    const Vec3 inside{centre[0] + sign * normal[0] / length * shortest,
                      centre[1] + sign * normal[1] / length * shortest,
                      centre[2] + sign * normal[2] / length * shortest};
    surface_.add_shared_quad(ring, inside, kPyramidDepth * shortest, static_cast<std::int32_t>(below ? h : h - 1),
                             band_block, tag, emit, labels);
  }

  // Layer k's faces shared with the column cells around a band (their nodes are not on any lip).
  void add_column_faces(std::size_t k) {
    const auto ni = grids_.ni, nj = grids_.nj;
    for (std::uint32_t j = 0; j + 1 < nj; ++j)
      for (std::uint32_t i = 0; i + 1 < ni; ++i) {
        if (!in_band(k, i, j)) continue;
        surface_.in_layers(static_cast<std::int32_t>(k));
        // The quad's sides: (corner a, corner b) of the quad, and the neighbour across.
        const std::array<std::array<std::int64_t, 6>, 4> sides{{
            {0, 0, 1, 0, static_cast<std::int64_t>(i), static_cast<std::int64_t>(j) - 1},
            {1, 0, 1, 1, static_cast<std::int64_t>(i) + 1, static_cast<std::int64_t>(j)},
            {1, 1, 0, 1, static_cast<std::int64_t>(i), static_cast<std::int64_t>(j) + 1},
            {0, 1, 0, 0, static_cast<std::int64_t>(i) - 1, static_cast<std::int64_t>(j)},
        }};
        for (const auto& [ai, aj, bi, bj, oi, oj] : sides) {
          if (oi < 0 || oj < 0 || oi + 1 >= ni || oj + 1 >= nj) continue;  // the box: below
          if (in_band(k, static_cast<std::uint32_t>(oi), static_cast<std::uint32_t>(oj))) continue;
          const auto ua = static_cast<std::uint32_t>(i + ai), va = static_cast<std::uint32_t>(j + aj);
          const auto ub = static_cast<std::uint32_t>(i + bi), vb = static_cast<std::uint32_t>(j + bj);
          auto id = [&](std::size_t h, std::uint32_t x, std::uint32_t y) {
            if (node_copy_count(grids_, grids_.horizons[h], x, y) != 1)
              throw std::invalid_argument(
                  "a fault band meets a split node at its edge (two faults close together?); "
                  "not supported yet");
            return index_.id(h, x, y, x + 1 < ni && y + 1 < nj ? 0 : x > 0 && y > 0 ? 4 : x > 0 ? 2 : 6);
          };
          // The face's two vertical edges, divided as the column cell beside divides them.
          const auto layer = static_cast<std::int32_t>(k);
          const std::vector<std::int64_t> edge_a = vertical_edge(layer, id(k, ua, va), id(k + 1, ua, va));
          const std::vector<std::int64_t> edge_b = vertical_edge(layer, id(k, ub, vb), id(k + 1, ub, vb));
          // Towards the band cell's centre, as far as a fraction of the face's width.
          Vec3 inside{0, 0, 0};
          for (const std::size_t h : {k, k + 1})
            for (const Corner& c : kWhole)
              for (int d = 0; d < 3; ++d)
                inside[d] += surface_.point(index_.id(h, i + c.di, j + c.dj, c.sector))[d] / 8;
          const auto neighbour = grids_.node(static_cast<std::uint32_t>(oi), static_cast<std::uint32_t>(oj));
          for (std::size_t s = 0; s + 1 < edge_a.size(); ++s) {
            const std::array<std::int64_t, 4> face{edge_a[s], edge_b[s], edge_b[s + 1], edge_a[s + 1]};
            const Vec3 a = surface_.point(face[0]), b = surface_.point(face[1]);
            surface_.add_shared_quad(face, inside, kPyramidDepth * std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]),
                                     layer, grids_.horizons[k].block[neighbour], -1, false);
          }
        }
      }
  }

  // The fault's triangles, added after the faces shared with the column cells (TetGen's result
  // depends on the order of its facets).
  void add_fault_triangles() {
    for (const auto& [c, layers, tag] : faults_.triangles) {
      surface_.in_layers(layers[0], layers[1]);
      const auto before = out_.facets.size();
      surface_.add({c[0], c[1], c[2]}, tag, true);
      out_.fault_triangles += out_.facets.size() - before;
    }
  }

  struct BorderEdge {
    std::uint32_t ui, uj, vi, vj, qi, qj;
    int d;  // direction from u to v
  };

  // The box sides around the bands, layer by layer: between the two horizons' traces on the side,
  // split where a fault crosses into one polygon per fault block, each closed along the fault's
  // trace by the lip ends between its two horizons.
  void add_box_sides() {
    const auto ni = grids_.ni, nj = grids_.nj;
    std::array<std::vector<BorderEdge>, 4> walls;  // south, east, north, west: counter-clockwise around the box
    for (std::uint32_t i = 0; i + 1 < ni; ++i) walls[0].push_back({i, 0, i + 1, 0, i, 0, 0});
    for (std::uint32_t j = 0; j + 1 < nj; ++j) walls[1].push_back({ni - 1, j, ni - 1, j + 1, ni - 2, j, 2});
    for (std::uint32_t i = ni - 1; i > 0; --i) walls[2].push_back({i, nj - 1, i - 1, nj - 1, i - 1, nj - 2, 4});
    for (std::uint32_t j = nj - 1; j > 0; --j) walls[3].push_back({0, j, 0, j - 1, 0, j - 1, 6});
    for (std::size_t k = 0; k + 1 < nh_; ++k)
      for (std::size_t w = 0; w < 4; ++w) {
        surface_.in_layers(static_cast<std::int32_t>(k));
        const auto& edges = walls[w];
        for (std::size_t e0 = 0; e0 < edges.size();) {
          if (!in_band(k, edges[e0].qi, edges[e0].qj)) {
            ++e0;
            continue;
          }
          std::size_t e1 = e0;
          while (e1 < edges.size() && in_band(k, edges[e1].qi, edges[e1].qj)) ++e1;
          add_box_side_run(k, w, edges, e0, e1);
          e0 = e1;
        }
      }
  }

  // The trace from point a down (or up) to point b, both excluded; refused where they are on two.
  std::vector<std::int64_t> along_trace(std::int64_t a, std::int64_t b, std::size_t w, std::size_t k) const {
    if (auto points = trace_between(faults_, a, b)) return std::move(*points);
    throw std::invalid_argument("the traces of two horizons on box side " + std::string(1, "SENW"[w]) +
                                " jump at different faults in layer " + std::to_string(k + 1) + "; not supported");
  }

  // Box side w's run of band quads from edge e0 to e1 in layer k, as one polygon per fault block.
  void add_box_side_run(std::size_t k, std::size_t w, const std::vector<BorderEdge>& edges, std::size_t e0,
                        std::size_t e1) {
    const auto tag = static_cast<std::int32_t>(nh_ + nf_ + w);
    // The run's two traces, and where each jumps across a fault (from one copy to the next).
    std::array<std::vector<std::int64_t>, 2> line;
    std::array<std::vector<std::size_t>, 2> jumps;
    for (std::size_t s = 0; s < 2; ++s) {
      const HorizonGrid& g = grids_.horizons[k + s];
      int last_copy = -1;  // the copy the previous edge ended on
      for (std::size_t e = e0; e < e1; ++e) {
        const BorderEdge& b = edges[e];
        const int cu = node_copy(grids_, g, b.ui, b.uj, b.d);
        // A jump where a fault's lip ends on the side, even where its two copies coincide (no throw).
        if (last_copy >= 0 && cu != last_copy) jumps[s].push_back(line[s].size() - 1);
        if (last_copy < 0 || cu != last_copy) line[s].push_back(index_.id(k + s, b.ui, b.uj, b.d));
        line[s].push_back(index_.id(k + s, b.vi, b.vj, (b.d + 3) % 8));
        last_copy = node_copy(grids_, g, b.vi, b.vj, (b.d + 3) % 8);
      }
    }
    // A fault that ends inside the layer jumps one horizon's trace only: that trace goes round the
    // jump along the fault's trace, and the layer's polygon stays whole there.
    auto trace_of = [&](std::int64_t v) {
      const auto it = faults_.trace_position.find(v);
      return it == faults_.trace_position.end() ? faults_.traces.size() : it->second.first;
    };
    for (std::size_t s = 0; s < 2; ++s) {
      std::set<std::size_t> crossing_both;
      for (const std::size_t t : jumps[1 - s]) crossing_both.insert(trace_of(line[1 - s][t]));
      std::vector<std::int64_t> round;
      std::vector<std::size_t> kept;
      for (std::size_t t = 0, next = 0; t < line[s].size(); ++t) {
        round.push_back(line[s][t]);
        if (next == jumps[s].size() || jumps[s][next] != t) continue;
        ++next;
        if (crossing_both.count(trace_of(line[s][t])) != 0) {
          kept.push_back(round.size() - 1);
        } else {
          const auto along = along_trace(line[s][t], line[s][t + 1], w, k);
          round.insert(round.end(), along.begin(), along.end());
        }
      }
      line[s] = std::move(round);
      jumps[s] = std::move(kept);
    }
    if (jumps[0].size() != jumps[1].size())
      throw std::invalid_argument("a fault crosses the box side " + std::string(1, "SENW"[w]) + " in layer " +
                                  std::to_string(k + 1) + " on one horizon and not on the other; not supported");
    const std::size_t pieces = jumps[0].size() + 1;
    for (std::size_t p = 0; p < pieces; ++p) {
      const std::size_t t0 = p == 0 ? 0 : jumps[0][p - 1] + 1, t1 = p + 1 == pieces ? line[0].size() - 1 : jumps[0][p];
      const std::size_t b0 = p == 0 ? 0 : jumps[1][p - 1] + 1, b1 = p + 1 == pieces ? line[1].size() - 1 : jumps[1][p];
      std::vector<std::int64_t> polygon(line[0].begin() + static_cast<std::ptrdiff_t>(t0),
                                        line[0].begin() + static_cast<std::ptrdiff_t>(t1) + 1);
      if (p + 1 < pieces) {
        const auto down = along_trace(line[0][t1], line[1][b1], w, k);
        polygon.insert(polygon.end(), down.begin(), down.end());
      } else if (e1 < edges.size()) {  // the run ends beside a column cell: its edge's points, going down
        const auto edge = vertical_edge(static_cast<std::int32_t>(k), line[0][t1], line[1][b1]);
        polygon.insert(polygon.end(), edge.begin() + 1, edge.end() - 1);
      }
      for (std::size_t t = b1 + 1; t-- > b0;) polygon.push_back(line[1][t]);
      if (p > 0) {
        const auto up = along_trace(line[1][b0], line[0][t0], w, k);
        polygon.insert(polygon.end(), up.begin(), up.end());
      } else if (e0 > 0) {  // the run starts beside a column cell: its edge's points, going up
        const auto edge = vertical_edge(static_cast<std::int32_t>(k), line[0][t0], line[1][b0]);
        polygon.insert(polygon.end(), edge.rbegin() + 1, edge.rend() - 1);
      }
      surface_.add(std::move(polygon), tag, true);
    }
  }

  const GridStack& grids_;
  const PointIndex& index_;
  const FaultSurface& faults_;
  const FaultBands& bands_;
  const std::vector<std::uint8_t>& halved_;
  SubLayerPoints* sublayers_;
  VolumeMesh& mesh_;
  BandSurface out_;
  Surface surface_;
  std::size_t nh_, nf_;
};

}  // namespace

std::uint8_t fuller_diagonal(const std::array<Vec3, 4>& c) {
  auto area = [&](int a, int b, int d) {
    return (c[b][0] - c[a][0]) * (c[d][1] - c[a][1]) - (c[b][1] - c[a][1]) * (c[d][0] - c[a][0]);
  };
  return std::min(area(0, 1, 2), area(0, 2, 3)) >= std::min(area(0, 1, 3), area(1, 2, 3)) ? 1 : 2;
}

std::optional<std::vector<std::int64_t>> trace_between(const FaultSurface& faults, std::int64_t a, std::int64_t b) {
  const auto pa = faults.trace_position.find(a), pb = faults.trace_position.find(b);
  if (pa == faults.trace_position.end() || pb == faults.trace_position.end() || pa->second.first != pb->second.first)
    return std::nullopt;
  const auto& trace = faults.traces[pa->second.first];
  std::vector<std::int64_t> points;
  const std::size_t x = pa->second.second, y = pb->second.second;
  if (x < y)
    for (std::size_t t = x + 1; t < y; ++t) points.push_back(trace[t]);
  else
    for (std::size_t t = x; t-- > y + 1;) points.push_back(trace[t]);
  return points;
}

BandSurface band_surface(const GridStack& grids, const PointIndex& index, const FaultSurface& faults,
                         const FaultBands& bands, const std::vector<std::uint8_t>& halved, SubLayerPoints* sublayers,
                         VolumeMesh& mesh) {
  return BandSurfaceBuilder(grids, index, faults, bands, halved, sublayers, mesh).build();
}

}  // namespace basinmesh::assembly
