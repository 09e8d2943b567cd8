#include "fault_conformity.hpp"

#include "cell_kernel.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace basinmesh::assembly {
namespace {

void add_face(VolumeMesh& mesh, std::initializer_list<std::int64_t> nodes, std::int32_t tag) {
  if (tag < 0) return;
  mesh.face_connectivity.insert(mesh.face_connectivity.end(), nodes);
  mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_connectivity.size()));
  mesh.face_tag.push_back(tag);
}

class Emitter {
 public:
  explicit Emitter(VolumeMesh& mesh) : mesh_(mesh), arrays_(column_arrays(mesh)) {}

  void cell(CellType type, std::initializer_list<std::int64_t> nodes, const ColumnCell& from) {
    mesh_.add_cell(type, nodes);
    count(type, from);
  }
  void count(CellType type, const ColumnCell& from) {
    arrays_[0]->push_back(from.layer);
    arrays_[1]->push_back(from.block);
    arrays_[2]->push_back(from.k);
    switch (type) {
      case CellType::hexahedron:
        ++report.hexahedra;
        break;
      case CellType::wedge:
        ++report.wedges;
        break;
      case CellType::pyramid:
        ++report.pyramids;
        break;
      case CellType::tetra:
        ++report.tetrahedra;
        break;
    }
  }
  void face(std::initializer_list<std::int64_t> nodes, std::int32_t tag) { add_face(mesh_, nodes, tag); }
  // A cell through ids (VTK order) or through their mirror image, whichever has a positive
  // volume, with its scaled Jacobian.
  struct Oriented {
    CellType type;
    std::vector<std::int64_t> ids;
    double quality;
    bool mirrored;
  };
  [[nodiscard]] Oriented orient(CellType type, std::vector<std::int64_t> ids) const {
    std::vector<Vec3> p(ids.size());
    auto measure = [&] {
      for (std::size_t k = 0; k < ids.size(); ++k) p[k] = point(ids[k]);
      return cell_volume(type, p);
    };
    const bool mirrored = !(measure() > 0);
    if (mirrored) {
      if (type == CellType::wedge) {
        std::swap(ids[1], ids[2]);
        std::swap(ids[4], ids[5]);
      } else {
        std::swap(ids[1], ids[type == CellType::pyramid ? 3 : 2]);
      }
      measure();
    }
    return {type, std::move(ids), scaled_jacobian(type, p), mirrored};
  }
  void cell(const Oriented& o, const ColumnCell& from) {
    mesh_.add_cell(o.type, o.ids);
    count(o.type, from);
  }
  [[nodiscard]] double z(std::int64_t id) const { return mesh_.points[static_cast<std::size_t>(id) * 3 + 2]; }
  [[nodiscard]] Vec3 point(std::int64_t id) const {
    const auto o = static_cast<std::size_t>(id) * 3;
    return {mesh_.points[o], mesh_.points[o + 1], mesh_.points[o + 2]};
  }
  // A piece of a cell cut from one apex: a tetrahedron's or a pyramid's base, its right-hand
  // normal pointing into the cell (so that a piece on the wrong side of its base shows up).
  struct Piece {
    CellType type;
    std::array<std::int64_t, 4> base;
  };
  // The pieces joined to one new apex: the centre of the cell's corners, or, where a piece
  // would be inverted from there, the deepest point of the cell's kernel. A column beside a
  // dipping fault can be so sheared that its centre sees a face from behind. Moving the apex
  // of valid cells too was tried: the worst piece of a cut cell is a thin fan tetrahedron the
  // apex barely changes, and its pyramids paid (modelA2's worst pyramid 0.0235 -> 0.0125 at
  // the deepest point, 3e-5 by a compass search on the worst piece).
  void star(const ColumnCell& c, const std::vector<Piece>& pieces) {
    Vec3 o{0, 0, 0};
    for (int k = 0; k < c.corners; ++k)
      for (const std::int64_t id : {c.up[k], c.down[k]})
        for (int d = 0; d < 3; ++d) o[d] += point(id)[d] / (2.0 * c.corners);
    auto worst = [&](const Vec3& apex) {
      double w = 2;
      std::array<Vec3, 5> p{};
      for (const Piece& piece : pieces) {
        const int base = piece.type == CellType::pyramid ? 4 : 3;
        for (int k = 0; k < base; ++k) p[static_cast<std::size_t>(k)] = point(piece.base[static_cast<std::size_t>(k)]);
        p[static_cast<std::size_t>(base)] = apex;
        w = std::min(w,
                     scaled_jacobian(piece.type, std::span<const Vec3>(p.data(), static_cast<std::size_t>(base) + 1)));
      }
      return w;
    };
    if (!(worst(o) > 0)) {
      std::vector<HalfSpace> sides;
      for (const Piece& piece : pieces) {
        const auto& b = piece.base;
        if (piece.type == CellType::tetra) {
          sides.push_back(inner_side(point(b[0]), point(b[1]), point(b[2])));
        } else {
          for (std::size_t k = 0; k < 4; ++k)
            sides.push_back(inner_side(point(b[k]), point(b[(k + 1) % 4]), point(b[(k + 3) % 4])));
        }
      }
      double size = 0;
      for (int k = 0; k < c.corners; ++k) {
        const Vec3 a = point(c.up[k]), b = point(c.down[k]);
        size += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) / c.corners;
      }
      if (const Vec3 x = deepest_point(sides, o, size); worst(x) > worst(o)) o = x;
    }
    const auto apex = static_cast<std::int64_t>(mesh_.point_count());
    mesh_.add_point(o);
    for (const Piece& piece : pieces) {
      const auto& b = piece.base;
      if (piece.type == CellType::pyramid)
        cell(CellType::pyramid, {b[0], b[1], b[2], b[3], apex}, c);
      else
        cell(CellType::tetra, {b[0], b[1], b[2], apex}, c);
    }
  }

  ConformityReport report;

 private:
  VolumeMesh& mesh_;
  std::array<std::vector<double>*, 3> arrays_;  // layer, block, k
};

}  // namespace

std::array<std::vector<double>*, 3> column_arrays(VolumeMesh& mesh) {
  if (mesh.cell_data.empty())
    for (const char* name : {"layer", "block", "k"}) mesh.cell_data.push_back({name, 1, {}});
  return {&mesh.cell_data[0].values, &mesh.cell_data[1].values, &mesh.cell_data[2].values};
}

void emit_hexahedron(const ColumnCell& c, VolumeMesh& mesh) {
  const auto& u = c.up;
  const auto& d = c.down;
  mesh.add_cell(CellType::hexahedron, {d[0], d[1], d[2], d[3], u[0], u[1], u[2], u[3]});
  const auto arrays = column_arrays(mesh);
  arrays[0]->push_back(c.layer);
  arrays[1]->push_back(c.block);
  arrays[2]->push_back(c.k);
  add_face(mesh, {d[0], d[1], d[2], d[3]}, c.bottom_tag);
  add_face(mesh, {u[0], u[1], u[2], u[3]}, c.top_tag);
  for (int e = 0; e < 4; ++e) add_face(mesh, {d[e], d[(e + 1) % 4], u[(e + 1) % 4], u[e]}, c.side_tag[e]);
}

FaceKey face_key(std::array<std::int64_t, 4> q) {
  std::sort(q.begin(), q.end());
  return q;
}

std::array<std::array<std::int64_t, 3>, 2> split_quad(const std::array<std::int64_t, 4>& q) {
  const auto smallest = std::min_element(q.begin(), q.end()) - q.begin();
  if (smallest % 2 == 0) return {{{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}};
  return {{{q[1], q[2], q[3]}, {q[1], q[3], q[0]}}};
}

std::map<WallKey, std::vector<Rung>> wall_rungs(const std::vector<ColumnCell>& cells) {
  std::map<WallKey, std::vector<Rung>> out;
  for (const ColumnCell& c : cells)
    for (int e = 0; e < c.corners; ++e) {
      if (c.side_fault[e] < 0) continue;
      const int f = (e + 1) % c.corners;
      const bool forward = c.node[e] < c.node[f];
      auto& list = out[{std::min(c.node[e], c.node[f]), std::max(c.node[e], c.node[f])}];
      list.push_back(forward ? Rung{c.up[e], c.up[f]} : Rung{c.up[f], c.up[e]});
      list.push_back(forward ? Rung{c.down[e], c.down[f]} : Rung{c.down[f], c.down[e]});
    }
  for (auto& [key, list] : out) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

ConformityReport emit_cells(const std::vector<ColumnCell>& cells,
                            const std::unordered_map<std::size_t, std::vector<std::int64_t>>& pillars,
                            const std::set<FaceKey>& split_faces, VolumeMesh& mesh) {
  Emitter out(mesh);
  // Every pillar's points from the top down.
  std::unordered_map<std::size_t, std::vector<std::int64_t>> sorted;
  for (const auto& [n, ids] : pillars) {
    auto s = ids;
    std::sort(s.begin(), s.end(),
              [&](std::int64_t a, std::int64_t b) { return out.z(a) != out.z(b) ? out.z(a) > out.z(b) : a < b; });
    sorted.emplace(n, std::move(s));
  }
  // The foreign points strictly between a cell's own top and bottom on its pillar, top first.
  auto between = [&](std::size_t node, std::int64_t top, std::int64_t bottom) {
    std::vector<std::int64_t> inside;
    const auto it = sorted.find(node);
    if (it == sorted.end()) return inside;
    const auto& s = it->second;
    const auto t = std::find(s.begin(), s.end(), top);
    const auto b = std::find(s.begin(), s.end(), bottom);
    if (t < b) inside.assign(t + 1, b);
    return inside;
  };

  // The rungs of every fault wall: each adjacent cell's top and bottom edges on it (horizon lips),
  // from the wall's smaller grid node to its larger one, sorted from the top down. Where a
  // fault ends inside the model two rungs may share an end.
  auto wall_key = [](std::size_t a, std::size_t b) { return WallKey{std::min(a, b), std::max(a, b)}; };
  auto rungs = wall_rungs(cells);
  for (auto& [key, list] : rungs) {
    std::sort(list.begin(), list.end(), [&](const Rung& a, const Rung& b) {
      if (out.z(a.first) != out.z(b.first)) return out.z(a.first) > out.z(b.first);
      if (out.z(a.second) != out.z(b.second)) return out.z(a.second) > out.z(b.second);
      return a < b;
    });
    for (std::size_t r = 1; r < list.size(); ++r)
      if (out.z(list[r].second) > out.z(list[r - 1].second)) {
        char buffer[200];
        std::snprintf(buffer, sizeof buffer,
                      "two horizon lips cross on a fault between two grid nodes: one at z %.6g then %.6g, the other "
                      "at z %.6g then %.6g",
                      out.z(list[r - 1].first), out.z(list[r - 1].second), out.z(list[r].first), out.z(list[r].second));
        throw std::invalid_argument(std::string(buffer) +
                                    " (the throw changes by more than a layer there); not supported yet");
      }
  }
  // The pieces of a cell's fault face between consecutive rungs, outward (a = corner e, b = corner e+1).
  // Where faults meet, a pillar carries points of a third side that no rung on this wall ends at: they
  // go into the piece, which is then cut into triangles (fault_triangles), as the cell across cuts it.
  auto fault_pieces = [&](const ColumnCell& c, int e) {
    const int f = (e + 1) % c.corners;
    const bool forward = c.node[e] < c.node[f];
    const auto& list = rungs.at(wall_key(c.node[e], c.node[f]));
    auto index = [&](std::int64_t a, std::int64_t b) {
      const Rung r = forward ? Rung{a, b} : Rung{b, a};
      return static_cast<std::size_t>(std::find(list.begin(), list.end(), r) - list.begin());
    };
    const std::size_t top = index(c.up[e], c.up[f]);
    const std::size_t bottom = index(c.down[e], c.down[f]);
    struct Piece {
      std::vector<std::int64_t> polygon;
      bool zipped;  // it holds points of a third side: cut into triangles
    };
    std::vector<Piece> pieces;
    for (std::size_t r = top; r < bottom; ++r) {
      const auto& [ua, ub] = forward ? list[r] : Rung{list[r].second, list[r].first};
      const auto& [da, db] = forward ? list[r + 1] : Rung{list[r + 1].second, list[r + 1].first};
      const auto left = between(c.node[e], ua, da), right = between(c.node[f], ub, db);  // top first
      std::vector<std::int64_t> poly;
      auto add = [&](std::int64_t v) {
        if (poly.empty() || (poly.back() != v && poly.front() != v)) poly.push_back(v);
      };
      add(da);
      add(db);
      for (auto it = right.rbegin(); it != right.rend(); ++it) add(*it);
      add(ub);
      add(ua);
      for (const std::int64_t v : left) add(v);
      if (poly.size() >= 3) pieces.push_back({std::move(poly), !left.empty() || !right.empty()});
    }
    return pieces;
  };
  // A fault piece with more than its rungs' corners, as triangles listed outward: the strip between its
  // two pillars zipped from the top down, the higher next point first (the smaller id where level), so
  // the cells on both sides of the wall cut it alike.
  auto fault_triangles = [&](const ColumnCell& c, int e, const std::vector<std::int64_t>& piece) {
    const int f = (e + 1) % c.corners;
    std::vector<std::int64_t> left, right;  // top first
    for (const std::int64_t v : piece) {
      const auto& on_e = sorted.at(c.node[e]);
      (std::find(on_e.begin(), on_e.end(), v) != on_e.end() ? left : right).push_back(v);
    }
    auto higher = [&](std::int64_t a, std::int64_t b) { return out.z(a) != out.z(b) ? out.z(a) > out.z(b) : a < b; };
    std::sort(left.begin(), left.end(), higher);
    std::sort(right.begin(), right.end(), higher);
    std::vector<std::array<std::int64_t, 3>> triangles;
    if (left.empty() || right.empty())
      throw std::invalid_argument("layer " + std::to_string(c.layer + 1) + ": a fault face of grid nodes " +
                                  std::to_string(c.node[e]) + " and " + std::to_string(c.node[f]) +
                                  " has no point on one of its pillars; not supported");
    for (std::size_t i = 0, j = 0; i + 1 < left.size() || j + 1 < right.size();) {
      if (j + 1 == right.size() || (i + 1 < left.size() && higher(left[i + 1], right[j + 1]))) {
        if (left[i + 1] != right[j] && left[i] != right[j]) triangles.push_back({left[i + 1], right[j], left[i]});
        ++i;
      } else {
        if (left[i] != right[j + 1] && left[i] != right[j]) triangles.push_back({left[i], right[j + 1], right[j]});
        ++j;
      }
    }
    return triangles;
  };

  for (const ColumnCell& c : cells) {
    const int m = c.corners;
    std::array<std::vector<std::int64_t>, 4> hang;
    bool split = false;
    for (int k = 0; k < m; ++k) {
      hang[k] = between(c.node[k], c.up[k], c.down[k]);
      split = split || !hang[k].empty();
    }
    // A lip of the other side may also run across a fault face from corner to corner, where merged points
    // (welded crossings) make it meet the face's own corners: the face is then more than one piece.
    for (int e = 0; e < m && !split; ++e)
      if (c.side_fault[e] >= 0) split = fault_pieces(c, e).size() > 1;
    const std::int32_t below = c.bottom_tag;
    const std::int32_t above = c.top_tag;
    const auto& u = c.up;
    const auto& d = c.down;
    if (!split_faces.empty() && !split) {
      // The cell's faces (corners, how many, tag); a quad face in split_faces meets two triangles.
      struct Face {
        std::array<std::int64_t, 4> f;
        std::size_t size;
        std::int32_t tag;
      };
      std::array<Face, 6> faces{};
      faces[0] = {{d[0], d[1], d[2], d[3]}, static_cast<std::size_t>(m), below};
      faces[1] = {{u[0], u[1], u[2], u[3]}, static_cast<std::size_t>(m), above};
      for (int e = 0; e < m; ++e) faces[2 + e] = {{d[e], d[(e + 1) % m], u[(e + 1) % m], u[e]}, 4, c.side_tag[e]};
      const auto count = static_cast<std::size_t>(2 + m);
      auto cut = [&](const Face& f) { return f.size == 4 && split_faces.count(face_key(f.f)) != 0; };
      if (std::any_of(faces.begin(), faces.begin() + count, cut)) {
        ++out.report.split_cells;
        std::vector<Emitter::Piece> pieces;
        for (std::size_t k = 0; k < count; ++k) {
          const Face& face = faces[k];
          const auto& f = face.f;
          const std::int32_t tag = face.tag;
          const bool inward = k == 0;  // the bottom face; the others are listed outward
          if (cut(face)) {
            for (const auto& t : split_quad(f)) {
              pieces.push_back(
                  {CellType::tetra, inward ? std::array{t[0], t[1], t[2], t[0]} : std::array{t[0], t[2], t[1], t[0]}});
              out.face({t[0], t[1], t[2]}, tag);
            }
          } else if (face.size == 4) {
            pieces.push_back({CellType::pyramid, inward ? f : std::array{f[0], f[3], f[2], f[1]}});
            out.face({f[0], f[1], f[2], f[3]}, tag);
          } else {
            pieces.push_back(
                {CellType::tetra, inward ? std::array{f[0], f[1], f[2], f[0]} : std::array{f[0], f[2], f[1], f[0]}});
            out.face({f[0], f[1], f[2]}, tag);
          }
        }
        out.star(c, pieces);
        continue;
      }
    }
    if (!split) {
      if (m == 4) {
        emit_hexahedron(c, mesh);
        ++out.report.hexahedra;
      } else {
        out.cell(CellType::wedge, {d[0], d[2], d[1], u[0], u[2], u[1]}, c);
        out.face({d[0], d[1], d[2]}, below);
        out.face({u[0], u[1], u[2]}, above);
        for (int e = 0; e < m; ++e) out.face({d[e], d[(e + 1) % m], u[(e + 1) % m], u[e]}, c.side_tag[e]);
      }
      for (int e = 0; e < m; ++e) out.report.fault_faces += c.side_fault[e] >= 0 ? 1 : 0;
      continue;
    }
    ++out.report.split_cells;
    // A hexahedron on one fault whose only foreign points lie on that fault face's two pillars
    // (the usual case): the fault face's sub-quads extruded across the cell, p + 2 wedges.
    int wall = -1, walls = 0;
    for (int e = 0; e < m; ++e)
      if (c.side_fault[e] >= 0) {
        wall = e;
        ++walls;
      }
    // One fault side whose two pillars carry the same number of foreign points, and no
    // foreign point elsewhere (the usual case): the fault face's sub-quads are extruded across
    // the cell, between its two end faces, each fanned from its inner bottom corner as its
    // neighbour fans it. A hexahedron gives wedges; a wedge (its third corner on both end
    // faces) gives pyramids and one tetrahedron.
    const int a = wall, b = (wall + 1) % m;
    const int dd = (wall + m - 1) % m, cc = (wall + 2) % m;  // the inner corners (one for a triangle)
    bool clean = walls == 1 && hang[a].size() == hang[b].size();
    if (clean) {
      const auto pieces = fault_pieces(c, wall);
      clean = pieces.size() == hang[a].size() + 1 && std::all_of(pieces.begin(), pieces.end(), [](const auto& p) {
                return p.polygon.size() == 4 && !p.zipped;
              });
    }
    for (int k = 0; k < m; ++k)
      if (k != a && k != b && !hang[k].empty()) clean = false;
    std::vector<std::array<std::int64_t, 3>> ta, tb;
    std::vector<Emitter::Oriented> extruded;
    if (clean) {
      auto fan = [&](int pillar, int inner) {
        std::vector<std::int64_t> chain{d[pillar]};
        chain.insert(chain.end(), hang[pillar].rbegin(), hang[pillar].rend());
        chain.push_back(u[pillar]);
        chain.push_back(u[inner]);
        std::vector<std::array<std::int64_t, 3>> triangles;
        for (std::size_t q = 0; q + 1 < chain.size(); ++q) triangles.push_back({d[inner], chain[q], chain[q + 1]});
        return triangles;
      };
      ta = fan(a, dd);
      tb = fan(b, cc);
      for (std::size_t q = 0; q < ta.size(); ++q) {
        if (m == 4)
          extruded.push_back(out.orient(CellType::wedge, {ta[q][0], ta[q][1], ta[q][2], tb[q][0], tb[q][1], tb[q][2]}));
        else if (q + 1 < ta.size())
          extruded.push_back(out.orient(CellType::pyramid, {ta[q][1], ta[q][2], tb[q][2], tb[q][1], d[cc]}));
        else
          extruded.push_back(out.orient(CellType::tetra, {d[cc], u[cc], u[a], u[b]}));
      }
      // Sheared far enough (a column beside a dipping fault), an extruded piece inverts: the
      // cell is then cut from one apex instead, which meets its neighbours' faces the same way.
      // A piece that needs the mirror image when the others of its type do not is folded over them.
      clean = std::all_of(extruded.begin(), extruded.end(), [&](const auto& p) {
        const auto first =
            std::find_if(extruded.begin(), extruded.end(), [&](const auto& o) { return o.type == p.type; });
        return p.quality > 0 && p.mirrored == first->mirrored;
      });
    }
    if (clean) {
      for (std::size_t q = 0; q < ta.size(); ++q) {
        out.cell(extruded[q], c);
        out.face({ta[q][0], ta[q][1], ta[q][2]}, c.side_tag[dd]);
        out.face({tb[q][0], tb[q][1], tb[q][2]}, c.side_tag[b]);
        if (q + 1 < ta.size()) {  // the fault sub-quad under this piece
          out.face({ta[q][1], tb[q][1], tb[q][2], ta[q][2]}, c.side_tag[a]);
          ++out.report.fault_faces;
        }
      }
      if (m == 4) {
        out.face({d[0], d[1], d[2], d[3]}, below);
        out.face({u[0], u[1], u[2], u[3]}, above);
        out.face({d[cc], d[dd], u[dd], u[cc]}, c.side_tag[cc]);
      } else {
        out.face({d[0], d[1], d[2]}, below);
        out.face({u[0], u[1], u[2]}, above);
      }
      continue;
    }
    // Otherwise cut from one apex: faces seen from inside become the bases.
    std::vector<Emitter::Piece> pieces;
    if (m == 4) {
      pieces.push_back({CellType::pyramid, {d[0], d[1], d[2], d[3]}});
      pieces.push_back({CellType::pyramid, {u[0], u[3], u[2], u[1]}});
      out.face({d[0], d[1], d[2], d[3]}, below);
      out.face({u[0], u[1], u[2], u[3]}, above);
    } else {
      pieces.push_back({CellType::tetra, {d[0], d[1], d[2], d[0]}});
      pieces.push_back({CellType::tetra, {u[0], u[2], u[1], u[0]}});
      out.face({d[0], d[1], d[2]}, below);
      out.face({u[0], u[1], u[2]}, above);
    }
    for (int e = 0; e < m; ++e) {
      const int f = (e + 1) % m;
      const auto& ha = hang[e];  // on corner e's pillar, top first
      const auto& hb = hang[f];
      if (c.side_fault[e] >= 0) {  // the fault: the pieces between consecutive rungs, listed outward
        for (const auto& [piece, zipped] : fault_pieces(c, e)) {
          if (zipped) {
            for (const auto& t : fault_triangles(c, e, piece)) {
              pieces.push_back({CellType::tetra, {t[0], t[2], t[1], t[0]}});
              out.face({t[0], t[1], t[2]}, c.side_tag[e]);
            }
          } else if (piece.size() == 4) {
            pieces.push_back({CellType::pyramid, {piece[0], piece[3], piece[2], piece[1]}});
            out.face({piece[0], piece[1], piece[2], piece[3]}, c.side_tag[e]);
          } else {
            pieces.push_back({CellType::tetra, {piece[0], piece[2], piece[1], piece[0]}});
            out.face({piece[0], piece[1], piece[2]}, c.side_tag[e]);
          }
          ++out.report.fault_faces;
        }
      } else if (ha.empty() && hb.empty()) {
        pieces.push_back({CellType::pyramid, {d[e], u[e], u[f], d[f]}});
        out.face({d[e], d[f], u[f], u[e]}, c.side_tag[e]);
      } else if (!ha.empty() && !hb.empty()) {
        throw std::invalid_argument("layer " + std::to_string(c.layer + 1) +
                                    ": a cell face between two split grid nodes that is not on a fault (two faults "
                                    "close together?); not supported yet");
      } else {
        // The outward polygon from the clean edge's bottom corner; a fan from it.
        std::vector<std::int64_t> poly;
        if (!ha.empty()) {
          poly = {d[f], u[f], u[e]};
          poly.insert(poly.end(), ha.begin(), ha.end());
          poly.push_back(d[e]);
        } else {
          poly = {d[e], d[f]};
          poly.insert(poly.end(), hb.rbegin(), hb.rend());
          poly.push_back(u[f]);
          poly.push_back(u[e]);
        }
        for (std::size_t q = 1; q + 1 < poly.size(); ++q) {
          pieces.push_back({CellType::tetra, {poly[0], poly[q + 1], poly[q], poly[0]}});
          out.face({poly[0], poly[q], poly[q + 1]}, c.side_tag[e]);
        }
      }
    }
    out.star(c, pieces);
  }
  return out.report;
}

}  // namespace basinmesh::assembly
