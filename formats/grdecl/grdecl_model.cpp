#include "grdecl_model.hpp"

#include "corner_point.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace basinmesh::grdecl {

namespace {

constexpr std::int32_t kNoFault = -1;

// Triangles as collected from the grid, before they become a manifold OpenMesh surface.
struct Soup {
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
  std::vector<std::array<std::int32_t, 3>> edge_fault;  // per edge (v0v1, v1v2, v2v0): a fault index or kNoFault
  std::vector<std::int32_t> part;

  void add(std::array<std::int64_t, 3> t, std::array<std::int32_t, 3> faults, std::int32_t p) {
    triangles.push_back(t);
    edge_fault.push_back(faults);
    part.push_back(p);
  }
};

// Points per pillar and depth, z up (a pillar holds a few dozen depths: a short list each).
class SurfacePoints {
 public:
  SurfacePoints(const CornerPointGrid& grid, Soup& soup) : grid_(grid), soup_(soup), depths_(grid.pillar_count()) {}
  std::int64_t id(std::size_t pillar, double depth) {
    auto& list = depths_[pillar];
    for (const auto& [d, id] : list)
      if (d == depth) return id;
    const auto id = static_cast<std::int64_t>(soup_.points.size());
    auto p = grid_.on_pillar(pillar, depth);
    p[2] = 0.0 - depth;
    soup_.points.push_back(p);
    list.emplace_back(depth, id);
    return id;
  }

 private:
  const CornerPointGrid& grid_;
  Soup& soup_;
  std::vector<std::vector<std::pair<double, std::int64_t>>> depths_;
};

// The triangles at an undirected edge: the first two, and whether there were more.
struct EdgeUse {
  std::array<std::size_t, 2> triangle{};
  int count = 0;
};

std::uint64_t edge_key(std::int64_t a, std::int64_t b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;  // ids stay below 2^32 (ParseOptions::max_values bounds them)
}

// Whether triangle t runs a -> b (true) or b -> a along its edge {a, b}.
bool runs(const std::array<std::int64_t, 3>& t, std::int64_t a, std::int64_t b) {
  for (std::size_t e = 0; e < 3; ++e)
    if (t[e] == a && t[(e + 1) % 3] == b) return true;
  return false;
}

// Makes the soup a surface OpenMesh accepts: repeated triangles dropped; one orientation per
// connected piece, spread from triangle to triangle across shared edges (a FAULTS staircase mixes
// I and J faces whose listed sides disagree); triangles that cannot fit (a third one at an edge, or
// a piece that cannot be oriented) given their own vertices; vertices split where separate fans meet.
Surface make_surface(Soup soup, std::string name, SurfaceRole role, std::string type, ModelReport& report) {
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(2 * soup.triangles.size() + 16);
  Soup out;
  out.points = std::move(soup.points);
  out.triangles.reserve(soup.triangles.size());
  out.edge_fault.reserve(soup.triangles.size());
  out.part.reserve(soup.triangles.size());
  std::vector<std::uint8_t> alone;  // per kept triangle: a third one at one of its edges
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& tri = soup.triangles[t];
    // Repeated: the same three vertices as a triangle already at its first edge.
    bool repeated = false;
    if (const auto it = edges.find(edge_key(tri[0], tri[1])); it != edges.end())
      for (int n = 0; n < std::min(it->second.count, 2); ++n) {
        const auto& other = out.triangles[it->second.triangle[static_cast<std::size_t>(n)]];
        repeated = repeated || std::is_permutation(other.begin(), other.end(), tri.begin());
      }
    if (repeated) continue;
    const auto index = out.triangles.size();
    bool third = false;
    for (std::size_t e = 0; e < 3; ++e) {
      const auto& use = edges[edge_key(tri[e], tri[(e + 1) % 3])];
      third = third || use.count >= 2;
    }
    if (!third)
      for (std::size_t e = 0; e < 3; ++e) {
        auto& use = edges[edge_key(tri[e], tri[(e + 1) % 3])];
        use.triangle[static_cast<std::size_t>(use.count++)] = index;
      }
    alone.push_back(third ? 1 : 0);
    out.add(tri, soup.edge_fault[t], soup.part[t]);
  }

  // Orientation, piece by piece: a neighbour across an edge must run it the other way.
  const std::size_t kept = out.triangles.size();
  std::vector<std::int8_t> state(kept, 0);  // 0 not reached, 1 kept, -1 flipped
  std::vector<std::size_t> queue;
  const auto flip = [&](std::size_t t) {
    auto& v = out.triangles[t];
    std::swap(v[1], v[2]);
    auto& f = out.edge_fault[t];
    f = {f[2], f[1], f[0]};
  };
  for (std::size_t seed = 0; seed < kept; ++seed) {
    if (state[seed] != 0 || alone[seed]) continue;
    state[seed] = 1;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const auto t = queue.back();
      queue.pop_back();
      const auto tri = out.triangles[t];
      for (std::size_t e = 0; e < 3; ++e) {
        const auto a = tri[e], b = tri[(e + 1) % 3];
        const auto& use = edges.at(edge_key(a, b));
        if (use.count != 2) continue;
        const auto n = use.triangle[0] == t ? use.triangle[1] : use.triangle[0];
        if (state[n] == 0) {
          if (runs(out.triangles[n], a, b)) {
            flip(n);
            state[n] = -1;
          } else {
            state[n] = 1;
          }
          queue.push_back(n);
        } else if (runs(out.triangles[n], a, b)) {
          alone[n] = 1;  // cannot be oriented with the rest: on its own
        }
      }
    }
  }
  for (std::size_t t = 0; t < kept; ++t) {
    if (!alone[t]) continue;
    for (auto& v : out.triangles[t]) {  // its own vertices
      const auto copy_of = out.points[static_cast<std::size_t>(v)];
      out.points.push_back(copy_of);
      v = static_cast<std::int64_t>(out.points.size() - 1);
    }
    ++report.separated_faces;
  }

  // Fans around each vertex: triangles at v joined through their edges at v. Incidences as CSR.
  const std::size_t nv = out.points.size(), nt = out.triangles.size();
  std::vector<std::size_t> first(nv + 1, 0), at(3 * nt);
  for (const auto& tri : out.triangles)
    for (auto v : tri) ++first[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  {
    auto fill = first;
    for (std::size_t t = 0; t < nt; ++t)
      for (auto v : out.triangles[t]) at[fill[static_cast<std::size_t>(v)]++] = t;
  }
  std::vector<std::size_t> parent;
  std::vector<std::pair<std::int64_t, std::size_t>> by_other;  // other end of an edge at v -> first triangle
  std::vector<std::pair<std::size_t, std::int64_t>> copy;      // fan root -> vertex id
  for (std::size_t v = 0; v < nv; ++v) {
    const auto begin = first[v], count = first[v + 1] - first[v];
    if (count < 2) continue;
    parent.resize(count);
    for (std::size_t n = 0; n < count; ++n) parent[n] = n;
    const auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    by_other.clear();
    for (std::size_t n = 0; n < count; ++n)
      for (auto w : out.triangles[at[begin + n]]) {
        if (w == static_cast<std::int64_t>(v)) continue;
        const auto it = std::find_if(by_other.begin(), by_other.end(), [&](const auto& p) { return p.first == w; });
        if (it == by_other.end())
          by_other.emplace_back(w, n);
        else
          parent[find(n)] = find(it->second);
      }
    copy.clear();
    for (std::size_t n = 0; n < count; ++n) {
      const auto root = find(n);
      auto it = std::find_if(copy.begin(), copy.end(), [&](const auto& p) { return p.first == root; });
      if (it == copy.end()) {
        std::int64_t id = static_cast<std::int64_t>(v);
        if (!copy.empty()) {
          const auto copy_of = out.points[v];
          out.points.push_back(copy_of);
          id = static_cast<std::int64_t>(out.points.size() - 1);
          ++report.split_vertices;
        }
        copy.emplace_back(root, id);
        it = copy.end() - 1;
      }
      if (it->second != static_cast<std::int64_t>(v))
        for (auto& w : out.triangles[at[begin + n]])
          if (w == static_cast<std::int64_t>(v)) w = it->second;
    }
  }

  Surface s;
  s.name = std::move(name);
  s.role = role;
  s.geological_type = std::move(type);
  s.mesh.reserve(out.points.size(), out.points.size() + out.triangles.size() + 16, out.triangles.size());
  std::vector<TriMesh::VertexHandle> vh;
  vh.reserve(out.points.size());
  for (const auto& p : out.points) vh.push_back(s.mesh.add_vertex(TriMesh::Point(p[0], p[1], p[2])));
  // Face f is triangle f; `used` keeps the vertices it was made with.
  std::vector<std::array<TriMesh::VertexHandle, 3>> used;
  used.reserve(out.triangles.size());
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    const auto& tri = out.triangles[t];
    std::array<TriMesh::VertexHandle, 3> v{vh[static_cast<std::size_t>(tri[0])], vh[static_cast<std::size_t>(tri[1])],
                                           vh[static_cast<std::size_t>(tri[2])]};
    auto f = s.mesh.add_face(v[0], v[1], v[2]);
    if (!f.is_valid()) {  // not expected after the checks above; keep the triangle on its own
      for (std::size_t a = 0; a < 3; ++a) v[a] = s.mesh.add_vertex(s.mesh.point(v[a]));
      f = s.mesh.add_face(v[0], v[1], v[2]);
      ++report.separated_faces;
    }
    used.push_back(v);
    s.face_part.push_back(out.part[t]);
  }
  s.edge_tag.assign(s.mesh.n_edges(), BorderTag{});
  for (auto f : s.mesh.faces()) {
    const auto t = static_cast<std::size_t>(f.idx());
    const auto& faults = out.edge_fault[t];
    if (faults[0] == kNoFault && faults[1] == kNoFault && faults[2] == kNoFault) continue;
    for (auto h : f.halfedges()) {
      if (!h.edge().is_boundary()) continue;
      for (std::size_t e = 0; e < 3; ++e) {
        const auto fault = out.edge_fault[t][e];
        if (fault != kNoFault && used[t][e] == h.from() && used[t][(e + 1) % 3] == h.to())
          s.edge_tag[static_cast<std::size_t>(h.edge().idx())] = {SurfaceRole::fault, fault};
      }
    }
  }
  return s;
}

// Fault index of each cell face in the grid, from FAULTS: per plane across i (NX+1 planes), j, k.
struct FaceFaults {
  std::int64_t nx, ny, nz;
  std::vector<std::int32_t> x, y, z;
  explicit FaceFaults(const Deck& deck)
      : nx(deck.dims[0]),
        ny(deck.dims[1]),
        nz(deck.dims[2]),
        x(static_cast<std::size_t>((nx + 1) * ny * nz), kNoFault),
        y(static_cast<std::size_t>(nx * (ny + 1) * nz), kNoFault),
        z(static_cast<std::size_t>(nx * ny * (nz + 1)), kNoFault) {
    for (std::size_t f = 0; f < deck.faults.size(); ++f)
      for (const auto& face : deck.faults[f].faces) {
        const auto& r = face.range;
        const int plus = static_cast<int>(face.face) % 2;
        for (auto k = r[4]; k <= std::min(r[5], nz - 1); ++k)
          for (auto j = r[2]; j <= std::min(r[3], ny - 1); ++j)
            for (auto i = r[0]; i <= std::min(r[1], nx - 1); ++i) {
              const auto fault = static_cast<std::int32_t>(f);
              switch (static_cast<int>(face.face) / 2) {
                case 0:
                  x[static_cast<std::size_t>((i + plus) + (nx + 1) * (j + ny * k))] = fault;
                  break;
                case 1:
                  y[static_cast<std::size_t>(i + nx * ((j + plus) + (ny + 1) * k))] = fault;
                  break;
                default:
                  z[static_cast<std::size_t>(i + nx * (j + ny * (k + plus)))] = fault;
                  break;
              }
            }
      }
  }
  // The fault on cell (i, j, k)'s side: axis 0 (i) or 1 (j), plus 0 (-) or 1 (+).
  [[nodiscard]] std::int32_t side(std::int64_t i, std::int64_t j, std::int64_t k, int axis, int plus) const {
    if (k < 0 || k >= nz) return kNoFault;
    return axis == 0 ? x[static_cast<std::size_t>((i + plus) + (nx + 1) * (j + ny * k))]
                     : y[static_cast<std::size_t>(i + nx * ((j + plus) + (ny + 1) * k))];
  }
};

}  // namespace

BasinModel build_basin_model(const Deck& deck, const MeshOptions& options, ModelReport* report_out) {
  ModelReport report;
  const Pillars pillars(deck, options);
  const CornerPointGrid grid(deck, pillars.coord);
  const auto nx = grid.nx(), ny = grid.ny(), nz = grid.nz();
  const FaceFaults faces(deck);

  BasinModel model;
  model.crs = coordinate_system(deck);
  if (pillars.mapped) model.crs.map_axes.clear();

  // Upward normals: the sign of the (i, j) frame in map view, once per grid.
  double area = 0;
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        if (!deck.active(grid.cell(i, j, k))) continue;
        const auto p = grid.corners(i, j, k);
        area += (p[1][0] - p[0][0]) * (p[3][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[3][0] - p[0][0]);
        area += (p[3][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[3][1] - p[0][1]) * (p[2][0] - p[0][0]);
      }
  const bool reverse = area < 0;
  // Reserved: a TriMesh's move may throw, so a growing vector would copy every surface.
  model.horizons.reserve(static_cast<std::size_t>(nz + 1));
  model.faults.reserve(deck.faults.size());

  for (std::int64_t h = 0; h <= nz; ++h) {
    const std::int64_t k = h == 0 ? 0 : h - 1;
    const int dk = h == 0 ? 0 : 1;
    Soup soup;
    SurfacePoints points(grid, soup);
    // Patches: cells joined where they share both corners of their common side.
    std::vector<std::int64_t> ids(static_cast<std::size_t>(nx * ny * 4), -1);
    std::vector<std::int64_t> parent(static_cast<std::size_t>(nx * ny), -1);
    const auto find = [&](std::int64_t x) {
      while (parent[static_cast<std::size_t>(x)] != x)
        x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      return x;
    };
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        if (!deck.active(grid.cell(i, j, k))) continue;
        const auto col = static_cast<std::size_t>(i + nx * j);
        parent[col] = static_cast<std::int64_t>(col);
        for (int c = 0; c < 4; ++c)
          ids[4 * col + static_cast<std::size_t>(c)] = points.id(grid.pillar(i, j, c), grid.depth(i, j, k, c + 4 * dk));
        if (i > 0 && parent[col - 1] >= 0 && ids[4 * col] == ids[4 * (col - 1) + 1] &&
            ids[4 * col + 2] == ids[4 * (col - 1) + 3])
          parent[static_cast<std::size_t>(find(static_cast<std::int64_t>(col)))] =
              find(static_cast<std::int64_t>(col - 1));
        const auto below = col - static_cast<std::size_t>(nx);
        if (j > 0 && parent[below] >= 0 && ids[4 * col] == ids[4 * below + 2] && ids[4 * col + 1] == ids[4 * below + 3])
          parent[static_cast<std::size_t>(find(static_cast<std::int64_t>(col)))] =
              find(static_cast<std::int64_t>(below));
      }
    std::map<std::int64_t, std::int32_t> patch;  // root -> patch number, in cell order
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const auto col = static_cast<std::size_t>(i + nx * j);
        if (parent[col] < 0) continue;
        const auto root = find(static_cast<std::int64_t>(col));
        const auto part = patch.try_emplace(root, static_cast<std::int32_t>(patch.size())).first->second;
        const auto side = [&](int axis, int plus) {
          // A horizon's border on a side face: the fault of this layer's face, or of the layer below's
          // for a bottom horizon (the same pillar segment end).
          auto f = faces.side(i, j, k, axis, plus);
          if (f == kNoFault && dk == 1) f = faces.side(i, j, k + 1, axis, plus);
          return f;
        };
        const auto c00 = ids[4 * col], c10 = ids[4 * col + 1], c01 = ids[4 * col + 2], c11 = ids[4 * col + 3];
        // (c00 c10 c11): J- side, I+ side, diagonal; (c00 c11 c01): diagonal, J+ side, I- side.
        std::array<std::int32_t, 3> e1{side(1, 0), side(0, 1), kNoFault}, e2{kNoFault, side(1, 1), side(0, 0)};
        if (!reverse) {
          soup.add({c00, c10, c11}, e1, part);
          soup.add({c00, c11, c01}, e2, part);
        } else {
          soup.add({c00, c11, c10}, {e1[2], e1[1], e1[0]}, part);
          soup.add({c00, c01, c11}, {e2[2], e2[1], e2[0]}, part);
        }
      }
    report.horizon_patches += static_cast<std::int64_t>(patch.size());
    const std::string name = h == 0 ? "layer 1 top" : "layer " + std::to_string(h) + " bottom";
    auto s = make_surface(std::move(soup), name, SurfaceRole::horizon, h == 0 ? "top" : "bottom", report);
    report.horizon_triangles += static_cast<std::int64_t>(s.mesh.n_faces());
    for (const auto& t : s.edge_tag) report.tagged_edges += t.tagged() ? 1 : 0;
    model.horizons.push_back(std::move(s));
  }

  // Faults: each listed face as a quad on its pillars; corners ordered so that (a, b, normal) follows
  // (j, k, i) for I faces, (k, i, j) for J faces and (i, j, k) for K faces.
  for (std::size_t f = 0; f < deck.faults.size(); ++f) {
    Soup soup;
    SurfacePoints points(grid, soup);
    const auto& fault = deck.faults[f];
    for (std::size_t r = 0; r < fault.faces.size(); ++r) {
      const auto& face = fault.faces[r];
      const int axis = static_cast<int>(face.face) / 2, plus = static_cast<int>(face.face) % 2;
      std::array<int, 4> quad{};
      if (axis == 0) quad = {plus + 0, plus + 2, plus + 6, plus + 4};
      if (axis == 1) quad = {2 * plus + 0, 2 * plus + 4, 2 * plus + 5, 2 * plus + 1};
      if (axis == 2) quad = {4 * plus + 0, 4 * plus + 1, 4 * plus + 3, 4 * plus + 2};
      const auto& g = face.range;
      for (auto k = g[4]; k <= std::min(g[5], nz - 1); ++k)
        for (auto j = g[2]; j <= std::min(g[3], ny - 1); ++j)
          for (auto i = g[0]; i <= std::min(g[1], nx - 1); ++i) {
            std::array<std::int64_t, 3> n{i, j, k};
            n[static_cast<std::size_t>(axis)] += plus ? 1 : -1;
            const bool inside = n[0] >= 0 && n[0] < nx && n[1] >= 0 && n[1] < ny && n[2] >= 0 && n[2] < nz;
            if (!deck.active(grid.cell(i, j, k)) && !(inside && deck.active(grid.cell(n[0], n[1], n[2])))) continue;
            std::array<std::int64_t, 4> q{};
            for (std::size_t c = 0; c < 4; ++c)
              q[c] = points.id(grid.pillar(i, j, quad[c]), grid.depth(i, j, k, quad[c]));
            for (const auto& t :
                 {std::array<std::int64_t, 3>{q[0], q[1], q[2]}, std::array<std::int64_t, 3>{q[0], q[2], q[3]}})
              if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
                soup.add(t, {kNoFault, kNoFault, kNoFault}, static_cast<std::int32_t>(r));
          }
    }
    auto s = make_surface(std::move(soup), fault.name, SurfaceRole::fault, "fault", report);
    report.fault_triangles += static_cast<std::int64_t>(s.mesh.n_faces());
    model.faults.push_back(std::move(s));
  }
  if (report_out) *report_out = report;
  return model;
}

}  // namespace basinmesh::grdecl
