#include "grdecl_writer.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/strings.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace basinmesh::grdecl {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void incompatible(const std::string& why) {
  throw std::invalid_argument("not corner-point compatible: " + why);
}

std::string cell_name(std::int64_t i, std::int64_t j, std::int64_t k) {
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ")";
}

const NamedArray& index_array(const VolumeMesh& mesh, const char* name) {
  const auto* a = mesh.find_cell_data(name);
  if (!a) {
    const auto found = join(mesh.cell_data, ", ", [](const NamedArray& c) -> const std::string& { return c.name; });
    incompatible(std::string("cell arrays i, j, k are required; cell array '") + name +
                 "' is missing (cell arrays: " + (found.empty() ? "none" : found) + ")");
  }
  if (a->components != 1 || a->values.size() != mesh.cell_count())
    incompatible(std::string("cell array '") + name + "' must hold one value per cell");
  return *a;
}

std::int64_t index_value(double v, const char* name, std::size_t cell) {
  if (!(v >= 0) || v > 1e9 || v != std::floor(v))
    incompatible(std::string("cell array '") + name + "' of cell " + std::to_string(cell) +
                 " is not a non-negative integer");
  return static_cast<std::int64_t>(v);
}

// NX, NY from actnum_index = i + NX*(j + NY*k) when every cell agrees.
std::optional<std::pair<std::int64_t, std::int64_t>> dims_from_index(
    const VolumeMesh& mesh, const std::vector<std::array<std::int64_t, 3>>& ijk, std::int64_t min_nx,
    std::int64_t min_ny) {
  const auto* a = mesh.find_cell_data("actnum_index");
  if (!a || a->components != 1 || a->values.size() != mesh.cell_count()) return std::nullopt;
  std::int64_t nx = 0, ny = 0;
  for (std::size_t c = 0; c < ijk.size() && nx == 0; ++c)
    if (ijk[c][2] == 0 && ijk[c][1] > 0) nx = (static_cast<std::int64_t>(a->values[c]) - ijk[c][0]) / ijk[c][1];
  if (nx == 0) nx = min_nx;
  for (std::size_t c = 0; c < ijk.size() && ny == 0; ++c)
    if (ijk[c][2] > 0) ny = ((static_cast<std::int64_t>(a->values[c]) - ijk[c][0]) / nx - ijk[c][1]) / ijk[c][2];
  if (ny == 0) ny = min_ny;
  if (nx < min_nx || ny < min_ny) return std::nullopt;
  for (std::size_t c = 0; c < ijk.size(); ++c)
    if (a->values[c] != static_cast<double>(ijk[c][0] + nx * (ijk[c][1] + ny * ijk[c][2]))) return std::nullopt;
  return std::pair{nx, ny};
}

void append_number(std::string& out, double v) {
  std::array<char, 32> buffer{};
  if (v == 0) v = 0;  // no "-0"
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  out.append(buffer.data(), end);
}

}  // namespace

Deck deck_from_mesh(const VolumeMesh& mesh) {
  if (mesh.cell_count() == 0) incompatible("the mesh has no cells");
  const auto& ai = index_array(mesh, "i");
  const auto& aj = index_array(mesh, "j");
  const auto& ak = index_array(mesh, "k");
  std::vector<std::array<std::int64_t, 3>> ijk(mesh.cell_count());
  std::array<std::int64_t, 3> extent{0, 0, 0};
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    ijk[c] = {index_value(ai.values[c], "i", c), index_value(aj.values[c], "j", c), index_value(ak.values[c], "k", c)};
    for (std::size_t a = 0; a < 3; ++a) extent[a] = std::max(extent[a], ijk[c][a] + 1);
  }
  Deck deck;
  deck.dims = extent;
  if (const auto d = dims_from_index(mesh, ijk, extent[0], extent[1])) deck.dims = {d->first, d->second, extent[2]};
  const auto [nx, ny, nz] = deck.dims;
  // A grid far larger than its cells (a stray index) would cost memory for nothing.
  const double span = static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(nz);
  if (span > 1e8 || span > 1000.0 * static_cast<double>(mesh.cell_count()) + 1e6)
    incompatible("cell indices i, j, k span " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                 std::to_string(nz) + " cells for " + std::to_string(mesh.cell_count()) + " elements");
  const auto npillars = static_cast<std::size_t>((nx + 1) * (ny + 1));

  // Each node's pillar.
  const auto np = mesh.point_count();
  std::vector<std::int64_t> pillar(np, -1);
  const NamedArray* given = nullptr;
  for (const auto& a : mesh.point_data)
    if (a.name == "pillar" && a.components == 1 && a.values.size() == np) given = &a;
  const auto set_pillar = [&](std::int64_t point, std::int64_t p, std::size_t cell) {
    auto& slot = pillar[static_cast<std::size_t>(point)];
    if (slot >= 0 && slot != p)
      incompatible("point " + std::to_string(point) + " lies on two pillars (cell " +
                   cell_name(ijk[cell][0], ijk[cell][1], ijk[cell][2]) + ")");
    slot = p;
  };
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto begin = mesh.offsets[c], end = mesh.offsets[c + 1];
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    if (given) {
      for (auto n = begin; n < end; ++n) {
        const auto point = mesh.connectivity[static_cast<std::size_t>(n)];
        const double v = given->values[static_cast<std::size_t>(point)];
        if (!(v >= 0) || v >= static_cast<double>(npillars) || v != std::floor(v))
          incompatible("point " + std::to_string(point) + " has pillar " + std::to_string(v) + ", not one of the " +
                       std::to_string(npillars) + " pillars of a " + std::to_string(nx) + " x " + std::to_string(ny) +
                       " grid");
        set_pillar(point, static_cast<std::int64_t>(v), c);
      }
    } else {
      if (type != CellType::hexahedron)
        incompatible("cell " + std::to_string(c) + " is a " + std::string(to_string(type)) +
                     ": without the point array 'pillar' only hexahedra can be placed on pillars");
      static constexpr std::array<int, 4> di = {0, 1, 1, 0}, dj = {0, 0, 1, 1};
      for (int n = 0; n < 8; ++n) {
        const auto point = mesh.connectivity[static_cast<std::size_t>(begin + n)];
        const auto q = static_cast<std::size_t>(n % 4);
        set_pillar(point, (ijk[c][0] + di[q]) + (ijk[c][1] + dj[q]) * (nx + 1), c);
      }
    }
  }

  // Per cell and corner pillar: the top and bottom depths of its nodes.
  const auto ncells = static_cast<std::size_t>(nx * ny * nz);
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::array<double, 8>> corner(ncells);
  std::vector<std::uint8_t> present(ncells, 0);
  for (auto& c : corner) c.fill(kNone);
  const auto depth_of = [&](std::int64_t point) { return 0.0 - mesh.points[3 * static_cast<std::size_t>(point) + 2]; };
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto [i, j, k] = ijk[c];
    const auto cell = static_cast<std::size_t>(i + nx * (j + ny * k));
    present[cell] = 1;
    for (auto n = mesh.offsets[c]; n < mesh.offsets[c + 1]; ++n) {
      const auto point = mesh.connectivity[static_cast<std::size_t>(n)];
      const auto p = pillar[static_cast<std::size_t>(point)];
      const auto di = p % (nx + 1) - i, dj = p / (nx + 1) - j;
      if (di < 0 || di > 1 || dj < 0 || dj > 1)
        incompatible("point " + std::to_string(point) + " of cell " + cell_name(i, j, k) + " lies on pillar (" +
                     std::to_string(p % (nx + 1)) + ", " + std::to_string(p / (nx + 1)) +
                     "), not one of the cell's four");
      const double d = depth_of(point);
      auto& top = corner[cell][static_cast<std::size_t>(di + 2 * dj)];
      auto& bottom = corner[cell][static_cast<std::size_t>(di + 2 * dj + 4)];
      if (std::isnan(top)) {
        top = bottom = d;
      } else if (d < top && top == bottom) {
        top = d;
      } else if (d > bottom && top == bottom) {
        bottom = d;
      } else if (d != top && d != bottom) {
        incompatible("cell " + cell_name(i, j, k) + " has more than two depths on pillar (" +
                     std::to_string(p % (nx + 1)) + ", " + std::to_string(p / (nx + 1)) + ")");
      }
    }
  }

  // Pillars: the line through each pillar's shallowest and deepest points; every other point on it.
  std::vector<std::vector<std::int64_t>> on(npillars);
  for (std::size_t point = 0; point < np; ++point)
    if (pillar[point] >= 0) on[static_cast<std::size_t>(pillar[point])].push_back(static_cast<std::int64_t>(point));
  deck.coord.assign(6 * npillars, kNone);
  std::vector<std::uint8_t> known(npillars, 0);
  for (std::size_t p = 0; p < npillars; ++p) {
    if (on[p].empty()) continue;
    const auto pt = [&](std::int64_t id) {
      const auto* x = mesh.points.data() + 3 * static_cast<std::size_t>(id);
      return Vec3{x[0], x[1], 0.0 - x[2]};
    };
    auto shallow = pt(on[p][0]), deep = shallow;
    for (auto id : on[p]) {
      const auto q = pt(id);
      if (q[2] < shallow[2]) shallow = q;
      if (q[2] > deep[2]) deep = q;
    }
    for (auto id : on[p]) {
      const auto q = pt(id);
      double x = shallow[0], y = shallow[1];
      if (deep[2] != shallow[2] && q[2] != shallow[2]) {
        const double t = (q[2] - shallow[2]) / (deep[2] - shallow[2]);
        x = q[2] == deep[2] ? deep[0] : shallow[0] + (deep[0] - shallow[0]) * t;
        y = q[2] == deep[2] ? deep[1] : shallow[1] + (deep[1] - shallow[1]) * t;
      }
      const double tolerance = 1e-9 * (std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]) + 1);
      if (std::abs(x - q[0]) > tolerance || std::abs(y - q[1]) > tolerance)
        incompatible("point " + std::to_string(id) + " is " + std::to_string(std::hypot(x - q[0], y - q[1])) +
                     " off the straight pillar (" + std::to_string(p % static_cast<std::size_t>(nx + 1)) + ", " +
                     std::to_string(p / static_cast<std::size_t>(nx + 1)) + ")");
    }
    std::copy(shallow.begin(), shallow.end(), deck.coord.begin() + static_cast<std::ptrdiff_t>(6 * p));
    std::copy(deep.begin(), deep.end(), deck.coord.begin() + static_cast<std::ptrdiff_t>(6 * p + 3));
    known[p] = 1;
  }
  // Pillars no cell touches take a neighbour's line (only inactive cells use them).
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t p = 0; p < npillars; ++p) {
      if (known[p]) continue;
      const auto I = static_cast<std::int64_t>(p) % (nx + 1), J = static_cast<std::int64_t>(p) / (nx + 1);
      for (const auto& [dx, dy] : std::array<std::pair<int, int>, 4>{{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}}) {
        const auto a = I + dx, b = J + dy;
        if (a < 0 || a > nx || b < 0 || b > ny) continue;
        const auto q = static_cast<std::size_t>(a + b * (nx + 1));
        if (!known[q]) continue;
        std::copy_n(deck.coord.begin() + static_cast<std::ptrdiff_t>(6 * q), 6,
                    deck.coord.begin() + static_cast<std::ptrdiff_t>(6 * p));
        known[p] = 2;
        changed = true;
        break;
      }
    }
    for (auto& k : known) k = k != 0 ? 1 : 0;
  }

  // ZCORN; cells without elements are inactive and flat: at the depth of the cell above, else below.
  deck.zcorn.assign(8 * ncells, 0.0);
  deck.actnum.assign(ncells, 0);
  for (std::int64_t j = 0; j < ny; ++j)
    for (std::int64_t i = 0; i < nx; ++i)
      for (int c = 0; c < 4; ++c) {
        const auto di = c & 1, dj = c >> 1;
        std::optional<double> above;
        std::optional<double> first;
        for (std::int64_t k = 0; k < nz && !first; ++k) {
          const auto cell = static_cast<std::size_t>(i + nx * (j + ny * k));
          if (present[cell]) first = corner[cell][static_cast<std::size_t>(c)];
        }
        const auto p = static_cast<std::size_t>((i + di) + (j + dj) * (nx + 1));
        const double fallback = first ? *first : deck.coord[6 * p + 2];
        for (std::int64_t k = 0; k < nz; ++k) {
          const auto cell = static_cast<std::size_t>(i + nx * (j + ny * k));
          double t = 0, b = 0;
          if (present[cell]) {
            t = corner[cell][static_cast<std::size_t>(c)];
            b = corner[cell][static_cast<std::size_t>(c + 4)];
            if (std::isnan(t))
              incompatible("cell " + cell_name(i, j, k) + " has no node on its pillar (" + std::to_string(i + di) +
                           ", " + std::to_string(j + dj) + ")");
            above = b;
          } else {
            t = b = above ? *above : fallback;
          }
          const auto base = static_cast<std::size_t>(2 * k * 4 * nx * ny + (2 * j + dj) * 2 * nx + 2 * i + di);
          deck.zcorn[base] = t;
          deck.zcorn[base + static_cast<std::size_t>(4 * nx * ny)] = b;
        }
      }
  for (std::size_t cell = 0; cell < ncells; ++cell) deck.actnum[cell] = present[cell];

  const auto& unit = mesh.crs.axis_units[0];
  if (unit == "m") deck.grid_unit = "METRES";
  if (unit == "ft") deck.grid_unit = "FEET";
  if (unit == "cm") deck.grid_unit = "CM";
  if (mesh.crs.map_axes.size() == 6) deck.map_axes = mesh.crs.map_axes;
  if (mesh.crs.name.rfind("MAPUNITS ", 0) == 0) deck.map_units = mesh.crs.name.substr(9);
  return deck;
}

std::string format_deck(const Deck& deck) {
  std::string out;
  out.reserve(16 * (deck.coord.size() + deck.zcorn.size()) + 4 * deck.actnum.size() + 1024);
  out += "-- Corner-point grid written by basinmesh (writers.grdecl)\n\n";
  if (!deck.map_units.empty()) out += "MAPUNITS\n  '" + deck.map_units + "' /\n\n";
  if (deck.map_axes.size() == 6) {
    out += "MAPAXES\n ";
    for (double v : deck.map_axes) {
      out += ' ';
      append_number(out, v);
    }
    out += " /\n\n";
  }
  if (!deck.grid_unit.empty()) out += "GRIDUNIT\n  '" + deck.grid_unit + "' '' /\n\n";
  out += "SPECGRID\n  " + std::to_string(deck.dims[0]) + " " + std::to_string(deck.dims[1]) + " " +
         std::to_string(deck.dims[2]) + " 1 F /\n\nCOORD\n";
  for (std::size_t n = 0; n < deck.coord.size(); ++n) {
    out += n % 6 == 0 ? "  " : " ";
    append_number(out, deck.coord[n]);
    if (n % 6 == 5) out += '\n';
  }
  out += "  /\n\nZCORN\n";
  for (std::size_t n = 0; n < deck.zcorn.size(); ++n) {
    out += n % 8 == 0 ? "  " : " ";
    append_number(out, deck.zcorn[n]);
    if (n % 8 == 7) out += '\n';
  }
  out += "  /\n\nACTNUM\n";
  // Runs as n*v, 10 per line.
  std::size_t runs = 0;
  for (std::size_t n = 0; n < deck.actnum.size();) {
    std::size_t e = n;
    while (e < deck.actnum.size() && deck.actnum[e] == deck.actnum[n]) ++e;
    out += runs % 10 == 0 ? "  " : " ";
    if (e - n > 1) out += std::to_string(e - n) + "*";
    out += deck.actnum[n] ? '1' : '0';
    if (++runs % 10 == 0) out += '\n';
    n = e;
  }
  out += "\n  /\n";
  return out;
}

Deck write_grdecl(const VolumeMesh& mesh, const fs::path& path) {
  const auto deck = deck_from_mesh(mesh);  // throws before any file exists
  const auto text = format_deck(deck);
  AtomicFile::write(path, text);
  return deck;
}

}  // namespace basinmesh::grdecl
