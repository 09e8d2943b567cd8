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
  for (const std::int64_t v : nodes) mesh.face_connectivity.push_back(static_cast<MeshIndex>(v));
  mesh.face_offsets.push_back(static_cast<MeshIndex>(mesh.face_connectivity.size()));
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
    report.cells.add(type);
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

namespace {

// A piece of a cell's fault face between two consecutive rungs, outward.
struct FacePiece {
  std::vector<std::int64_t> polygon;
  bool zipped;  // it holds points of a third side: cut into triangles
};

// The cells appended one by one, each cut as the points on its pillars require.
class ConformingCells {
 public:
  ConformingCells(const std::vector<ColumnCell>& cells,
                  const std::unordered_map<std::size_t, std::vector<std::int64_t>>& pillars,
                  const std::set<FaceKey>& split_faces, VolumeMesh& mesh)
      : cells_(cells), split_faces_(split_faces), mesh_(mesh), out_(mesh) {
    // Every pillar's points from the top down.
    for (const auto& [n, ids] : pillars) {
      auto s = ids;
      std::sort(s.begin(), s.end(), [&](std::int64_t a, std::int64_t b) { return higher(a, b); });
      sorted_.emplace(n, std::move(s));
    }
    // The rungs of every fault wall: each adjacent cell's top and bottom edges on it (horizon lips),
    // from the wall's smaller grid node to its larger one, sorted from the top down. Where a
    // fault ends inside the model two rungs may share an end.
    rungs_ = wall_rungs(cells);
    for (auto& [key, list] : rungs_) sort_rungs(list, [&](std::int64_t id) { return out_.z(id); });
  }

  ConformityReport run() {
    for (const ColumnCell& c : cells_) {
      std::array<std::vector<std::int64_t>, 4> hang;
      bool split = false;
      for (int k = 0; k < c.corners; ++k) {
        hang[k] = between(c.node[k], c.up[k], c.down[k]);
        split = split || !hang[k].empty();
      }
      // A lip of the other side may also run across a fault face from corner to corner, where merged points
      // (welded crossings) make it meet the face's own corners: the face is then more than one piece.
      for (int e = 0; e < c.corners && !split; ++e)
        if (c.side_fault[e] >= 0) split = fault_pieces(c, e).size() > 1;
      if (!split) {
        if (!split_faces_.empty() && emit_beside_bands(c)) continue;
        emit_whole(c);
        continue;
      }
      ++out_.report.split_cells;
      if (!emit_extruded(c, hang)) emit_star(c, hang);
    }
    return out_.report;
  }

 private:
  [[nodiscard]] bool higher(std::int64_t a, std::int64_t b) const {
    return out_.z(a) != out_.z(b) ? out_.z(a) > out_.z(b) : a < b;
  }

  // The foreign points strictly between a cell's own top and bottom on its pillar, top first.
  [[nodiscard]] std::vector<std::int64_t> between(std::size_t node, std::int64_t top, std::int64_t bottom) const {
    std::vector<std::int64_t> inside;
    const auto it = sorted_.find(node);
    if (it == sorted_.end()) return inside;
    const auto& s = it->second;
    const auto t = std::find(s.begin(), s.end(), top);
    const auto b = std::find(s.begin(), s.end(), bottom);
    if (t < b) inside.assign(t + 1, b);
    return inside;
  }

  // The pieces of a cell's fault face between consecutive rungs, outward (a = corner e, b = corner e+1).
  // Where faults meet, a pillar carries points of a third side that no rung on this wall ends at: they
  // go into the piece, which is then cut into triangles (fault_triangles), as the cell across cuts it.
  [[nodiscard]] std::vector<FacePiece> fault_pieces(const ColumnCell& c, int e) const {
    const int f = (e + 1) % c.corners;
    const bool forward = c.node[e] < c.node[f];
    const auto& list = rungs_.at(WallKey{std::min(c.node[e], c.node[f]), std::max(c.node[e], c.node[f])});
    auto index = [&](std::int64_t a, std::int64_t b) {
      const Rung r = forward ? Rung{a, b} : Rung{b, a};
      return static_cast<std::size_t>(std::find(list.begin(), list.end(), r) - list.begin());
    };
    const std::size_t top = index(c.up[e], c.up[f]);
    const std::size_t bottom = index(c.down[e], c.down[f]);
    std::vector<FacePiece> pieces;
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
  }

  // A fault piece with more than its rungs' corners, as triangles listed outward (zip_pillars), so the
  // cells on both sides of the wall cut it alike.
  [[nodiscard]] std::vector<std::array<std::int64_t, 3>> fault_triangles(const ColumnCell& c, int e,
                                                                         const std::vector<std::int64_t>& piece) const {
    const int f = (e + 1) % c.corners;
    std::vector<std::int64_t> left, right;  // top first
    for (const std::int64_t v : piece) {
      const auto& on_e = sorted_.at(c.node[e]);
      (std::find(on_e.begin(), on_e.end(), v) != on_e.end() ? left : right).push_back(v);
    }
    if (left.empty() || right.empty())
      throw std::invalid_argument("layer " + std::to_string(c.layer + 1) + ": a fault face of grid nodes " +
                                  std::to_string(c.node[e]) + " and " + std::to_string(c.node[f]) +
                                  " has no point on one of its pillars; not supported");
    return zip_pillars(std::move(left), std::move(right), [&](std::int64_t a, std::int64_t b) { return higher(a, b); });
  }

  // A cell nothing cuts beside the fault bands: where one of its quad faces meets two triangles (a
  // face in split_faces), it is cut from its centre, into two tetrahedra on each such face and a
  // pyramid on every other one. False where it has no such face.
  bool emit_beside_bands(const ColumnCell& c) {
    const int m = c.corners;
    const auto& u = c.up;
    const auto& d = c.down;
    struct Face {
      std::array<std::int64_t, 4> f;
      std::size_t size;
      std::int32_t tag;
    };
    std::array<Face, 6> faces{};
    faces[0] = {{d[0], d[1], d[2], d[3]}, static_cast<std::size_t>(m), c.bottom_tag};
    faces[1] = {{u[0], u[1], u[2], u[3]}, static_cast<std::size_t>(m), c.top_tag};
    for (int e = 0; e < m; ++e) faces[2 + e] = {{d[e], d[(e + 1) % m], u[(e + 1) % m], u[e]}, 4, c.side_tag[e]};
    const auto count = static_cast<std::size_t>(2 + m);
    auto cut = [&](const Face& f) { return f.size == 4 && split_faces_.count(face_key(f.f)) != 0; };
    if (!std::any_of(faces.begin(), faces.begin() + count, cut)) return false;
    ++out_.report.split_cells;
    std::vector<Emitter::Piece> pieces;
    for (std::size_t k = 0; k < count; ++k) {
      const Face& face = faces[k];
      const auto& f = face.f;
      const bool inward = k == 0;  // the bottom face; the others are listed outward
      if (cut(face)) {
        for (const auto& t : split_quad(f)) {
          pieces.push_back(
              {CellType::tetra, inward ? std::array{t[0], t[1], t[2], t[0]} : std::array{t[0], t[2], t[1], t[0]}});
          out_.face({t[0], t[1], t[2]}, face.tag);
        }
      } else if (face.size == 4) {
        pieces.push_back({CellType::pyramid, inward ? f : std::array{f[0], f[3], f[2], f[1]}});
        out_.face({f[0], f[1], f[2], f[3]}, face.tag);
      } else {
        pieces.push_back(
            {CellType::tetra, inward ? std::array{f[0], f[1], f[2], f[0]} : std::array{f[0], f[2], f[1], f[0]}});
        out_.face({f[0], f[1], f[2]}, face.tag);
      }
    }
    out_.star(c, pieces);
    return true;
  }

  // A cell nothing cuts: a hexahedron or a wedge.
  void emit_whole(const ColumnCell& c) {
    const int m = c.corners;
    const auto& u = c.up;
    const auto& d = c.down;
    if (m == 4) {
      emit_hexahedron(c, mesh_);
      out_.report.cells.add(CellType::hexahedron);
    } else {
      out_.cell(CellType::wedge, {d[0], d[2], d[1], u[0], u[2], u[1]}, c);
      out_.face({d[0], d[1], d[2]}, c.bottom_tag);
      out_.face({u[0], u[1], u[2]}, c.top_tag);
      for (int e = 0; e < m; ++e) out_.face({d[e], d[(e + 1) % m], u[(e + 1) % m], u[e]}, c.side_tag[e]);
    }
    for (int e = 0; e < m; ++e) out_.report.fault_faces += c.side_fault[e] >= 0 ? 1 : 0;
  }

  // One fault side whose two pillars carry the same number of foreign points, and no foreign point
  // elsewhere (the usual case): the fault face's sub-quads are extruded across the cell, between its
  // two end faces, each fanned from its inner bottom corner as its neighbour fans it. A hexahedron
  // gives wedges; a wedge (its third corner on both end faces) gives pyramids and one tetrahedron.
  // False, writing nothing, where the cell is not such a cell or a piece would be inverted.
  bool emit_extruded(const ColumnCell& c, const std::array<std::vector<std::int64_t>, 4>& hang) {
    const int m = c.corners;
    const auto& u = c.up;
    const auto& d = c.down;
    int wall = -1, walls = 0;
    for (int e = 0; e < m; ++e)
      if (c.side_fault[e] >= 0) {
        wall = e;
        ++walls;
      }
    const int a = wall, b = (wall + 1) % m;
    const int dd = (wall + m - 1) % m, cc = (wall + 2) % m;  // the inner corners (one for a triangle)
    if (walls != 1 || hang[a].size() != hang[b].size()) return false;
    const auto face_pieces = fault_pieces(c, wall);
    if (face_pieces.size() != hang[a].size() + 1 ||
        !std::all_of(face_pieces.begin(), face_pieces.end(),
                     [](const auto& p) { return p.polygon.size() == 4 && !p.zipped; }))
      return false;
    for (int k = 0; k < m; ++k)
      if (k != a && k != b && !hang[k].empty()) return false;
    auto fan = [&](int pillar, int inner) {
      std::vector<std::int64_t> chain{d[pillar]};
      chain.insert(chain.end(), hang[pillar].rbegin(), hang[pillar].rend());
      chain.push_back(u[pillar]);
      chain.push_back(u[inner]);
      std::vector<std::array<std::int64_t, 3>> triangles;
      for (std::size_t q = 0; q + 1 < chain.size(); ++q) triangles.push_back({d[inner], chain[q], chain[q + 1]});
      return triangles;
    };
    const auto ta = fan(a, dd), tb = fan(b, cc);
    std::vector<Emitter::Oriented> extruded;
    for (std::size_t q = 0; q < ta.size(); ++q) {
      if (m == 4)
        extruded.push_back(out_.orient(CellType::wedge, {ta[q][0], ta[q][1], ta[q][2], tb[q][0], tb[q][1], tb[q][2]}));
      else if (q + 1 < ta.size())
        extruded.push_back(out_.orient(CellType::pyramid, {ta[q][1], ta[q][2], tb[q][2], tb[q][1], d[cc]}));
      else
        extruded.push_back(out_.orient(CellType::tetra, {d[cc], u[cc], u[a], u[b]}));
    }
    // Sheared far enough (a column beside a dipping fault), an extruded piece inverts: the
    // cell is then cut from one apex instead, which meets its neighbours' faces the same way.
    // A piece that needs the mirror image when the others of its type do not is folded over them.
    const bool valid = std::all_of(extruded.begin(), extruded.end(), [&](const auto& p) {
      const auto first =
          std::find_if(extruded.begin(), extruded.end(), [&](const auto& o) { return o.type == p.type; });
      return p.quality > 0 && p.mirrored == first->mirrored;
    });
    if (!valid) return false;
    for (std::size_t q = 0; q < ta.size(); ++q) {
      out_.cell(extruded[q], c);
      out_.face({ta[q][0], ta[q][1], ta[q][2]}, c.side_tag[dd]);
      out_.face({tb[q][0], tb[q][1], tb[q][2]}, c.side_tag[b]);
      if (q + 1 < ta.size()) {  // the fault sub-quad under this piece
        out_.face({ta[q][1], tb[q][1], tb[q][2], ta[q][2]}, c.side_tag[a]);
        ++out_.report.fault_faces;
      }
    }
    if (m == 4) {
      out_.face({d[0], d[1], d[2], d[3]}, c.bottom_tag);
      out_.face({u[0], u[1], u[2], u[3]}, c.top_tag);
      out_.face({d[cc], d[dd], u[dd], u[cc]}, c.side_tag[cc]);
    } else {
      out_.face({d[0], d[1], d[2]}, c.bottom_tag);
      out_.face({u[0], u[1], u[2]}, c.top_tag);
    }
    return true;
  }

  // Any other cut cell, cut from one apex: its faces, seen from inside, become the bases.
  void emit_star(const ColumnCell& c, const std::array<std::vector<std::int64_t>, 4>& hang) {
    const int m = c.corners;
    const auto& u = c.up;
    const auto& d = c.down;
    std::vector<Emitter::Piece> pieces;
    if (m == 4) {
      pieces.push_back({CellType::pyramid, {d[0], d[1], d[2], d[3]}});
      pieces.push_back({CellType::pyramid, {u[0], u[3], u[2], u[1]}});
      out_.face({d[0], d[1], d[2], d[3]}, c.bottom_tag);
      out_.face({u[0], u[1], u[2], u[3]}, c.top_tag);
    } else {
      pieces.push_back({CellType::tetra, {d[0], d[1], d[2], d[0]}});
      pieces.push_back({CellType::tetra, {u[0], u[2], u[1], u[0]}});
      out_.face({d[0], d[1], d[2]}, c.bottom_tag);
      out_.face({u[0], u[1], u[2]}, c.top_tag);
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
              out_.face({t[0], t[1], t[2]}, c.side_tag[e]);
            }
          } else if (piece.size() == 4) {
            pieces.push_back({CellType::pyramid, {piece[0], piece[3], piece[2], piece[1]}});
            out_.face({piece[0], piece[1], piece[2], piece[3]}, c.side_tag[e]);
          } else {
            pieces.push_back({CellType::tetra, {piece[0], piece[2], piece[1], piece[0]}});
            out_.face({piece[0], piece[1], piece[2]}, c.side_tag[e]);
          }
          ++out_.report.fault_faces;
        }
      } else if (ha.empty() && hb.empty()) {
        pieces.push_back({CellType::pyramid, {d[e], u[e], u[f], d[f]}});
        out_.face({d[e], d[f], u[f], u[e]}, c.side_tag[e]);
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
          out_.face({poly[0], poly[q], poly[q + 1]}, c.side_tag[e]);
        }
      }
    }
    out_.star(c, pieces);
  }

  const std::vector<ColumnCell>& cells_;
  const std::set<FaceKey>& split_faces_;
  VolumeMesh& mesh_;
  Emitter out_;
  std::unordered_map<std::size_t, std::vector<std::int64_t>> sorted_;  // pillar -> its points, top first
  std::map<WallKey, std::vector<Rung>> rungs_;
};

}  // namespace

void sort_rungs(std::vector<Rung>& list, const std::function<double(std::int64_t)>& z) {
  std::sort(list.begin(), list.end(), [&](const Rung& a, const Rung& b) {
    if (z(a.first) != z(b.first)) return z(a.first) > z(b.first);
    if (z(a.second) != z(b.second)) return z(a.second) > z(b.second);
    return a < b;
  });
  for (std::size_t r = 1; r < list.size(); ++r)
    if (z(list[r].second) > z(list[r - 1].second)) {
      char buffer[200];
      std::snprintf(buffer, sizeof buffer,
                    "two horizon lips cross on a fault between two grid nodes: one at z %.6g then %.6g, the other "
                    "at z %.6g then %.6g",
                    z(list[r - 1].first), z(list[r - 1].second), z(list[r].first), z(list[r].second));
      throw std::invalid_argument(std::string(buffer) +
                                  " (the throw changes by more than a layer there); not supported yet");
    }
}

std::vector<std::array<std::int64_t, 3>> zip_pillars(std::vector<std::int64_t> left, std::vector<std::int64_t> right,
                                                     const std::function<bool(std::int64_t, std::int64_t)>& higher) {
  std::sort(left.begin(), left.end(), higher);
  std::sort(right.begin(), right.end(), higher);
  std::vector<std::array<std::int64_t, 3>> triangles;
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
}

ConformityReport emit_cells(const std::vector<ColumnCell>& cells,
                            const std::unordered_map<std::size_t, std::vector<std::int64_t>>& pillars,
                            const std::set<FaceKey>& split_faces, VolumeMesh& mesh) {
  return ConformingCells(cells, pillars, split_faces, mesh).run();
}

}  // namespace basinmesh::assembly
