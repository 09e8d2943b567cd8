#include "grdecl_mesh.hpp"

#include "corner_point.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <utility>

namespace basinmesh::grdecl {

CoordinateSystem coordinate_system(const Deck& deck) {
  CoordinateSystem crs;
  crs.z_was_depth = true;  // ZCORN and COORD z are depths, positive down
  if (!deck.grid_unit.empty()) {
    std::string unit = deck.grid_unit;
    if (unit == "METRES" || unit == "METERS") unit = "m";
    if (unit == "FEET") unit = "ft";
    if (unit == "CM") unit = "cm";
    crs.axis_units = {unit, unit, unit};
  }
  if (!deck.map_units.empty()) crs.name = "MAPUNITS " + deck.map_units;
  crs.map_axes = deck.map_axes;
  return crs;
}

std::vector<double> map_coordinates(const Deck& deck) {
  if (deck.map_axes.size() != 6) return deck.coord;
  const auto& m = deck.map_axes;
  const double x0 = m[2], y0 = m[3];
  double ux = m[4] - x0, uy = m[5] - y0, vx = m[0] - x0, vy = m[1] - y0;
  const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
  if (!(lu > 0) || !(lv > 0)) throw std::invalid_argument("MAPAXES: the origin coincides with an axis point");
  ux /= lu, uy /= lu, vx /= lv, vy /= lv;
  std::vector<double> coord = deck.coord;
  for (std::size_t p = 0; p + 6 <= coord.size(); p += 6)
    for (std::size_t e : {p, p + 3}) {
      const double x = coord[e], y = coord[e + 1];
      coord[e] = x0 + x * ux + y * vx;
      coord[e + 1] = y0 + x * uy + y * vy;
    }
  return coord;
}

Pillars::Pillars(const Deck& deck, const MeshOptions& options)
    : mapped(options.apply_mapaxes && deck.map_axes.size() == 6 && deck.grid_unit_map != "MAP"),
      coord(mapped ? map_coordinates(deck) : deck.coord) {}

namespace {

// Node orders within the VTK hexahedron h[0..7] (0-3 one face, 4-7 the opposite one, h[q+4] across
// from h[q]), relabelled so that a chosen edge direction runs h[q] -> h[q+4]; all three keep VTK's
// positive orientation.
constexpr std::array<std::array<int, 8>, 3> kAxisViews = {{
    {0, 1, 2, 3, 4, 5, 6, 7},  // edges 0-4, 1-5, 2-6, 3-7 (k in the grid)
    {0, 3, 7, 4, 1, 2, 6, 5},  // edges 0-1, 3-2, 7-6, 4-5 (i)
    {0, 4, 5, 1, 3, 7, 6, 2},  // edges 0-3, 4-7, 5-6, 1-2 (j)
}};

// The 6 tetrahedra around the diagonal h0-h6, each positively oriented.
constexpr std::array<std::array<int, 4>, 6> kTets = {
    {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};

struct Element {
  CellType type;
  std::array<std::int64_t, 8> nodes{};
};

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]},
      w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6;
}

// A tetrahedron's or a pyramid's volume as VTK reads it (the bilinear base through its centre).
double element_volume(const Element& e, const std::vector<double>& points) {
  const auto p = [&](int n) {
    const auto id = static_cast<std::size_t>(e.nodes[static_cast<std::size_t>(n)]);
    return Vec3{points[3 * id], points[3 * id + 1], points[3 * id + 2]};
  };
  const auto centre = [&](std::initializer_list<int> ns) {
    Vec3 c{0, 0, 0};
    for (int n : ns)
      for (int a = 0; a < 3; ++a) c[static_cast<std::size_t>(a)] += p(n)[static_cast<std::size_t>(a)];
    for (auto& v : c) v /= static_cast<double>(ns.size());
    return c;
  };
  switch (e.type) {
    case CellType::tetra:
      return tet_volume(p(0), p(1), p(2), p(3));
    case CellType::pyramid: {
      const auto b = centre({0, 1, 2, 3});
      return tet_volume(p(0), p(1), b, p(4)) + tet_volume(p(1), p(2), b, p(4)) + tet_volume(p(2), p(3), b, p(4)) +
             tet_volume(p(3), p(0), b, p(4));
    }
    case CellType::wedge:  // from two collapsed edges: the trilinear cell's own volume
    case CellType::hexahedron:
      break;
  }
  return 0;
}

// Splits a cell whose corners coincide into the elements it really is (see grdecl_mesh.hpp).
// h: node ids in VTK hexahedron order; same[a][b]: whether nodes a and b are one point.
// Returns false when the cell is fully collapsed.
bool degenerate_elements(const std::array<std::int64_t, 8>& h, const std::array<Vec3, 8>& p,
                         std::vector<Element>& out) {
  std::array<int, 8> rep{};  // the first node with the same coordinates
  int distinct = 0;
  for (int a = 0; a < 8; ++a) {
    rep[static_cast<std::size_t>(a)] = a;
    for (int b = 0; b < a; ++b)
      if (p[static_cast<std::size_t>(a)] == p[static_cast<std::size_t>(b)]) {
        rep[static_cast<std::size_t>(a)] = rep[static_cast<std::size_t>(b)];
        break;
      }
    if (rep[static_cast<std::size_t>(a)] == a) ++distinct;
  }
  if (distinct < 4) return false;
  // Collapsed parallel edges per direction.
  std::array<unsigned, 3> mask{};
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (std::size_t q = 0; q < 4; ++q) {
      const auto a = static_cast<std::size_t>(kAxisViews[axis][q]),
                 b = static_cast<std::size_t>(kAxisViews[axis][q + 4]);
      if (rep[a] == rep[b]) mask[axis] |= 1U << q;
    }
  for (unsigned m : mask)
    if (m == 0xF) return false;  // a flat face: no volume
  int axes = 0;
  std::size_t axis = 0;
  for (std::size_t a = 0; a < 3; ++a)
    if (mask[a] != 0) ++axes, axis = a;
  if (axes == 1 && distinct == 8 - std::popcount(mask[axis])) {
    const auto& view = kAxisViews[axis];
    const auto n = [&](int q) { return h[static_cast<std::size_t>(view[static_cast<std::size_t>(q)])]; };
    const unsigned m = mask[axis];
    const int count = std::popcount(m);
    if (count == 1) {
      const int a = std::countr_zero(m), b = (a + 1) % 4, o = (a + 2) % 4, c = (a + 3) % 4;
      out.push_back({CellType::pyramid, {n(b), n(b + 4), n(o + 4), n(o), n(a)}});
      out.push_back({CellType::pyramid, {n(o), n(o + 4), n(c + 4), n(c), n(a)}});
      return true;
    }
    if (count == 2) {
      int a = 0;
      while (!((m >> a) & 1U) || !((m >> ((a + 1) % 4)) & 1U)) {
        if (++a == 4) break;
      }
      if (a < 4) {  // side by side: a wedge whose triangles are the collapsed edges' faces
        const int b = (a + 1) % 4, o = (a + 2) % 4, c = (a + 3) % 4;
        out.push_back({CellType::wedge, {n(a), n(c + 4), n(c), n(b), n(o + 4), n(o)}});
        return true;
      }
      a = std::countr_zero(m);  // diagonal: two tetrahedra on the shared diagonal
      const int b = (a + 1) % 4, o = (a + 2) % 4, c = (a + 3) % 4;
      out.push_back({CellType::tetra, {n(a), n(b), n(o), n(b + 4)}});
      out.push_back({CellType::tetra, {n(a), n(o), n(c), n(c + 4)}});
      return true;
    }
    // count == 3: five points, but a pyramid would flatten one of the two warped faces that meet at
    // three corners (metres of warp over millimetres of thickness in Reek); two tetrahedra on the
    // diagonal through the intact edge split both faces alike, so their warps cancel.
    const int u = std::countr_zero(~m & 0xFU), n1 = (u + 1) % 4, o = (u + 2) % 4, n2 = (u + 3) % 4;
    out.push_back({CellType::tetra, {n(n1), n(o), n(u), n(u + 4)}});
    out.push_back({CellType::tetra, {n(o), n(n2), n(u), n(u + 4)}});
    return true;
  }
  // Anything else: the non-degenerate tetrahedra of the hexahedron.
  const auto before = out.size();
  for (const auto& t : kTets) {
    std::array<int, 4> r{};
    for (std::size_t a = 0; a < 4; ++a) r[a] = rep[static_cast<std::size_t>(t[a])];
    bool repeated = false;
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = 0; b < a; ++b) repeated = repeated || r[a] == r[b];
    if (!repeated)
      out.push_back({CellType::tetra,
                     {h[static_cast<std::size_t>(r[0])], h[static_cast<std::size_t>(r[1])],
                      h[static_cast<std::size_t>(r[2])], h[static_cast<std::size_t>(r[3])]}});
  }
  return out.size() > before;
}

// Points merged per pillar: a pillar and a depth make one point.
class PillarPoints {
 public:
  PillarPoints(const CornerPointGrid& grid, VolumeMesh& mesh, std::vector<double>& pillar_of)
      : grid_(grid), mesh_(mesh), pillar_of_(pillar_of), depths_(grid.pillar_count()) {}

  std::int64_t id(std::size_t pillar, double depth) {
    auto& list = depths_[pillar];
    for (const auto& [d, id] : list)
      if (d == depth) return id;
    const auto id = static_cast<std::int64_t>(mesh_.point_count());
    auto p = grid_.on_pillar(pillar, depth);
    p[2] = 0.0 - depth;  // z up; 0.0 - 0.0 stays +0.0
    mesh_.add_point(p);
    pillar_of_.push_back(static_cast<double>(pillar));
    list.emplace_back(depth, id);
    return id;
  }

 private:
  const CornerPointGrid& grid_;
  VolumeMesh& mesh_;
  std::vector<double>& pillar_of_;
  std::vector<std::vector<std::pair<double, std::int64_t>>> depths_;
};

// The nodes of cell corner c (Eclipse numbering) on the VTK face of a FAULTS face direction.
constexpr std::array<std::array<int, 4>, 6> kFaceCorners = {{
    {0, 2, 6, 4},  // I-: di = 0, (dj, dk) around
    {1, 3, 7, 5},  // I+
    {0, 4, 5, 1},  // J-
    {2, 6, 7, 3},  // J+
    {0, 1, 3, 2},  // K-: the top
    {4, 5, 7, 6},  // K+: the bottom
}};

}  // namespace

VolumeMesh build_volume_mesh(const Deck& deck, const MeshOptions& options, MeshReport* report_out) {
  MeshReport report;
  const Pillars pillars(deck, options);
  const CornerPointGrid grid(deck, pillars.coord);
  const auto nx = grid.nx(), ny = grid.ny(), nz = grid.nz();
  report.cells = deck.cell_count();
  report.active = deck.active_count();
  report.mapaxes_applied = pillars.mapped;

  VolumeMesh mesh;
  mesh.crs = coordinate_system(deck);
  if (pillars.mapped) mesh.crs.map_axes.clear();  // the coordinates are the map's now

  // Handedness, once per grid: the sign of the total volume in (x, y, z up). Mirroring z flips the
  // sign of every volume computed in (x, y, depth).
  std::vector<double> depth_volume(static_cast<std::size_t>(report.cells), 0.0);  // in (x, y, depth)
  double total = 0;
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const auto cell = grid.cell(i, j, k);
        if (!deck.active(cell)) continue;
        depth_volume[static_cast<std::size_t>(cell)] = trilinear_volume(grid.corners(i, j, k));
        total -= depth_volume[static_cast<std::size_t>(cell)];
      }
  report.left_handed = total < 0;
  const double orientation = report.left_handed ? -1.0 : 1.0;
  // Eclipse corner of each VTK hexahedron node: the top face (dk = 0) first, or the bottom one.
  const std::array<int, 8> vtk_corner =
      report.left_handed ? std::array<int, 8>{4, 5, 7, 6, 0, 1, 3, 2} : std::array<int, 8>{0, 1, 3, 2, 4, 5, 7, 6};

  std::vector<double> pillar_of;
  PillarPoints points(grid, mesh, pillar_of);
  NamedArray ai{"i", 1, {}}, aj{"j", 1, {}}, ak{"k", 1, {}}, aindex{"actnum_index", 1, {}}, avolume{"volume", 1, {}},
      acell_volume{"cell_volume", 1, {}}, acheck{"cell_check", 1, {}};
  std::vector<std::int64_t> source_cell;  // per element
  // Per cell: the first element, to find FAULTS faces' nodes; -1 when not written.
  std::vector<std::array<std::int64_t, 8>> cell_nodes;
  std::vector<std::int64_t> cell_slot(static_cast<std::size_t>(report.cells), -1);
  std::vector<Element> elements;
  const auto expect = static_cast<std::size_t>(report.active);
  mesh.cell_types.reserve(expect);
  mesh.offsets.reserve(expect + 1);
  mesh.connectivity.reserve(8 * expect);
  mesh.points.reserve(3 * 2 * (expect + static_cast<std::size_t>(nx * ny)));
  pillar_of.reserve(2 * (expect + static_cast<std::size_t>(nx * ny)));
  for (auto* a : {&ai, &aj, &ak, &aindex, &avolume, &acell_volume, &acheck}) a->values.reserve(expect);
  source_cell.reserve(expect);
  cell_nodes.reserve(expect);

  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i) {
        const auto cell = grid.cell(i, j, k);
        if (!deck.active(cell)) continue;
        auto corners = grid.corners(i, j, k);
        for (auto& c : corners) c[2] = 0.0 - c[2];
        // Mirroring z negates every product of the Gauss formula exactly: the volume in z up.
        const double volume = -orientation * depth_volume[static_cast<std::size_t>(cell)];
        const auto jac = corner_jacobians(corners);
        std::array<std::int64_t, 8> ids{};  // per Eclipse corner
        for (int c = 0; c < 8; ++c)
          ids[static_cast<std::size_t>(c)] = points.id(grid.pillar(i, j, c), grid.depth(i, j, k, c));
        std::array<std::int64_t, 8> h{};
        std::array<Vec3, 8> hp{};
        for (std::size_t n = 0; n < 8; ++n) {
          h[n] = ids[static_cast<std::size_t>(vtk_corner[n])];
          hp[n] = corners[static_cast<std::size_t>(vtk_corner[n])];
        }
        elements.clear();
        bool regular = true;
        for (std::size_t a = 0; a < 8 && regular; ++a)
          for (std::size_t b = 0; b < a; ++b)
            if (hp[a] == hp[b]) {
              regular = false;
              break;
            }
        if (regular) {
          elements.push_back({CellType::hexahedron, h});
        } else if (!degenerate_elements(h, hp, elements)) {
          ++report.collapsed;
          continue;
        }
        int check = 0;
        if (volume < 0) {
          check = 2;
          ++report.inverted;
        } else if (std::any_of(jac.begin(), jac.end(), [&](double d) { return orientation * d < 0; })) {
          check = 1;
          ++report.twisted;
        }
        if (elements.size() > 1) ++report.split;
        cell_slot[static_cast<std::size_t>(cell)] = static_cast<std::int64_t>(cell_nodes.size());
        cell_nodes.push_back(ids);
        for (const auto& e : elements) {
          const auto count = static_cast<std::size_t>(node_count(e.type));
          mesh.cell_types.push_back(static_cast<std::uint8_t>(e.type));
          mesh.connectivity.insert(mesh.connectivity.end(), e.nodes.begin(),
                                   e.nodes.begin() + static_cast<std::ptrdiff_t>(count));
          mesh.offsets.push_back(static_cast<MeshIndex>(mesh.connectivity.size()));
          report.elements.add(e.type);
          ai.values.push_back(static_cast<double>(i));
          aj.values.push_back(static_cast<double>(j));
          ak.values.push_back(static_cast<double>(k));
          aindex.values.push_back(static_cast<double>(cell));
          const bool trilinear = e.type == CellType::hexahedron || e.type == CellType::wedge;
          avolume.values.push_back(trilinear ? volume : element_volume(e, mesh.points));
          acell_volume.values.push_back(volume);
          acheck.values.push_back(check);
          source_cell.push_back(cell);
        }
      }

  mesh.point_data.push_back({"pillar", 1, std::move(pillar_of)});
  mesh.cell_data.push_back(std::move(ai));
  mesh.cell_data.push_back(std::move(aj));
  mesh.cell_data.push_back(std::move(ak));
  mesh.cell_data.push_back(std::move(aindex));
  mesh.cell_data.push_back(std::move(avolume));
  mesh.cell_data.push_back(std::move(acell_volume));
  mesh.cell_data.push_back(std::move(acheck));
  for (const auto& property : deck.properties) {
    NamedArray a{property.name, 1, {}};
    a.values.reserve(source_cell.size());
    for (auto c : source_cell) a.values.push_back(property.values[static_cast<std::size_t>(c)]);
    mesh.cell_data.push_back(std::move(a));
  }

  // FAULTS faces of written cells, as polygons with the coinciding nodes of collapsed edges merged.
  for (std::size_t f = 0; f < deck.faults.size(); ++f) {
    mesh.face_tag_names.push_back(deck.faults[f].name);
    for (const auto& face : deck.faults[f].faces) {
      const auto& r = face.range;
      for (auto k = r[4]; k <= r[5]; ++k)
        for (auto j = r[2]; j <= r[3]; ++j)
          for (auto i = r[0]; i <= r[1]; ++i) {
            if (i >= nx || j >= ny || k >= nz) continue;
            const auto slot = cell_slot[static_cast<std::size_t>(grid.cell(i, j, k))];
            if (slot < 0) continue;
            const auto& ids = cell_nodes[static_cast<std::size_t>(slot)];
            std::vector<std::int64_t> polygon;
            for (int c : kFaceCorners[static_cast<std::size_t>(face.face)]) {
              const auto id = ids[static_cast<std::size_t>(c)];
              if (polygon.empty() || (polygon.back() != id && polygon.front() != id)) polygon.push_back(id);
            }
            if (polygon.size() < 3) continue;
            mesh.face_connectivity.insert(mesh.face_connectivity.end(), polygon.begin(), polygon.end());
            mesh.face_offsets.push_back(static_cast<MeshIndex>(mesh.face_connectivity.size()));
            mesh.face_tag.push_back(static_cast<std::int32_t>(f));
            ++report.fault_faces;
          }
    }
  }
  if (report_out) *report_out = report;
  return mesh;
}

}  // namespace basinmesh::grdecl
