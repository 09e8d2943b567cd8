#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace basinmesh {
namespace {

using Triple = std::array<int, 4>;  // corner, then its three edge ends

constexpr std::array<Triple, 8> kHex{
    {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7}, {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}}};
// VTK's wedge: triangle 0,1,2 is clockwise seen from triangle 3,4,5.
constexpr std::array<Triple, 6> kWedge{
    {{0, 2, 1, 3}, {1, 0, 2, 4}, {2, 1, 0, 5}, {3, 4, 5, 0}, {4, 5, 3, 1}, {5, 3, 4, 2}}};
constexpr std::array<Triple, 4> kTetra{{{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}}};
// VTK's pyramid: base 0,1,2,3 counter-clockwise seen from the apex 4.
constexpr std::array<Triple, 4> kPyramid{{{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}}};

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double det(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
double squared_norm(const Vec3& a) { return a[0] * a[0] + a[1] * a[1] + a[2] * a[2]; }

template <std::size_t N>
double min_corner(const std::array<Triple, N>& corners, std::span<const Vec3> p) {
  double worst = std::numeric_limits<double>::max();
  for (const auto& t : corners) {
    const Vec3 a = minus(p[t[1]], p[t[0]]);
    const Vec3 b = minus(p[t[2]], p[t[0]]);
    const Vec3 c = minus(p[t[3]], p[t[0]]);
    // One square root for the three edge lengths: every cell of a mesh passes here.
    const double lengths = std::sqrt(squared_norm(a) * squared_norm(b) * squared_norm(c));
    worst = std::min(worst, lengths > 0 ? det(a, b, c) / lengths : 0.0);
  }
  return worst;
}

// The 2-point Gauss rule on [0, 1].
const std::array<double, 2> kGauss{0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};

// The volume of the trilinear hexahedron: x(r, s, t) = p0 + a r + b s + c t + d rs + e rt + f st + g rst
// over the unit cube, whose det J the 2 x 2 x 2 Gauss rule integrates exactly (degree 2 in each variable).
double hex_volume(std::span<const Vec3> p) {
  Vec3 a{}, b{}, c{}, d{}, e{}, f{}, g{};
  for (int k = 0; k < 3; ++k) {
    a[k] = p[1][k] - p[0][k];
    b[k] = p[3][k] - p[0][k];
    c[k] = p[4][k] - p[0][k];
    d[k] = p[0][k] - p[1][k] + p[2][k] - p[3][k];
    e[k] = p[0][k] - p[1][k] - p[4][k] + p[5][k];
    f[k] = p[0][k] - p[3][k] - p[4][k] + p[7][k];
    g[k] = -p[0][k] + p[1][k] - p[2][k] + p[3][k] + p[4][k] - p[5][k] + p[6][k] - p[7][k];
  }
  double v = 0;
  for (const double r : kGauss)
    for (const double s : kGauss)
      for (const double t : kGauss) {
        Vec3 dr{}, ds{}, dt{};
        for (int k = 0; k < 3; ++k) {
          dr[k] = a[k] + d[k] * s + e[k] * t + g[k] * s * t;
          ds[k] = b[k] + d[k] * r + f[k] * t + g[k] * r * t;
          dt[k] = c[k] + e[k] * r + f[k] * s + g[k] * r * s;
        }
        v += det(dr, ds, dt);
      }
  return v / 8.0;
}

// Wedge as triangle (r, s) x segment t, VTK order: det J at (r, s, t).
double wedge_det(std::span<const Vec3> p, double r, double s, double t) {
  const std::array<double, 3> w{1 - r - s, r, s};
  Vec3 dr{}, ds{}, dt{};
  for (int d = 0; d < 3; ++d) {
    dr[d] = (1 - t) * (p[1][d] - p[0][d]) + t * (p[4][d] - p[3][d]);
    ds[d] = (1 - t) * (p[2][d] - p[0][d]) + t * (p[5][d] - p[3][d]);
    for (int k = 0; k < 3; ++k) dt[d] += w[k] * (p[k + 3][d] - p[k][d]);
  }
  return -det(dr, ds, dt);  // VTK's base is clockwise seen from the top
}

}  // namespace

double scaled_jacobian(CellType type, std::span<const Vec3> corners) {
  switch (type) {
    case CellType::hexahedron:
      return min_corner(kHex, corners);
    case CellType::wedge:
      return min_corner(kWedge, corners);
    case CellType::tetra:
      return min_corner(kTetra, corners);
    case CellType::pyramid:
      return min_corner(kPyramid, corners);
  }
  throw std::invalid_argument("scaled_jacobian: unknown cell type");
}

double cell_volume(CellType type, std::span<const Vec3> p) {
  switch (type) {
    case CellType::hexahedron:
      return hex_volume(p);
    case CellType::wedge: {
      double v = 0;  // degree-2 triangle rule (edge midpoints) x 2-point Gauss
      for (const auto& [r, s] : std::array<std::array<double, 2>, 3>{{{0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}}})
        for (const double t : kGauss) v += wedge_det(p, r, s, t);
      return v / 12.0;
    }
    case CellType::tetra:
      return det(minus(p[1], p[0]), minus(p[2], p[0]), minus(p[3], p[0])) / 6.0;
    case CellType::pyramid: {  // two tets over the base diagonal 0-2 (exact for a planar base)
      const Vec3 apex = minus(p[4], p[0]);
      return (det(minus(p[1], p[0]), minus(p[2], p[0]), apex) + det(minus(p[2], p[0]), minus(p[3], p[0]), apex)) / 6.0;
    }
  }
  throw std::invalid_argument("cell_volume: unknown cell type");
}

double quad_orthogonality(const std::array<Vec3, 4>& p) {
  double q = 1;
  for (int k = 0; k < 4; ++k) {
    const Vec3 u = minus(p[(k + 1) % 4], p[k]), v = minus(p[(k + 3) % 4], p[k]);
    const Vec3 c{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double theta = std::atan2(std::hypot(c[0], c[1], c[2]), u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
    q = std::min(q, 1.0 - std::abs(theta - std::numbers::pi / 2) / (std::numbers::pi / 2));
  }
  return q;
}

const std::vector<std::vector<int>>& cell_faces(CellType type) {
  static const std::vector<std::vector<int>> hex{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  static const std::vector<std::vector<int>> wedge{{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  static const std::vector<std::vector<int>> pyramid{{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  static const std::vector<std::vector<int>> tetra{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  switch (type) {
    case CellType::hexahedron:
      return hex;
    case CellType::wedge:
      return wedge;
    case CellType::pyramid:
      return pyramid;
    case CellType::tetra:
      break;
  }
  return tetra;
}

CellsChecked check_cells(const VolumeMesh& mesh, std::size_t first, const std::vector<std::string>& horizons,
                         int threads) {
  // Chunks of a fixed size, summed in their order: the same volume whatever the thread count.
  constexpr std::size_t kChunk = 1 << 16;
  const std::size_t n = mesh.cell_count(), chunks = (n + kChunk - 1) / kChunk;
  std::vector<CellsChecked> part(chunks);
  parallel_for(chunks, threads, [&](std::size_t chunk) {
    CellsChecked& out = part[chunk];
    std::array<Vec3, 8> corners{};
    for (std::size_t c = chunk * kChunk; c < std::min(n, (chunk + 1) * kChunk); ++c) {
      const auto type = static_cast<CellType>(mesh.cell_types[c]);
      const auto begin = mesh.offsets[c];
      const int count = node_count(type);
      for (int q = 0; q < count; ++q) {
        const auto o = static_cast<std::size_t>(mesh.connectivity[static_cast<std::size_t>(begin + q)]) * 3;
        corners[static_cast<std::size_t>(q)] = {mesh.points[o], mesh.points[o + 1], mesh.points[o + 2]};
      }
      const std::span<const Vec3> view(corners.data(), static_cast<std::size_t>(count));
      out.volume += cell_volume(type, view);
      if (c < first) continue;
      const double sj = scaled_jacobian(type, view);
      if (!(sj > 0)) {
        char at[96];
        std::snprintf(at, sizeof at, "(%.6g, %.6g, %.6g)", corners[0][0], corners[0][1], corners[0][2]);
        const int layer = static_cast<int>(mesh.cell_data[0].values[c]);
        const auto l = static_cast<std::size_t>(layer);
        const std::string between = layer >= 0 && l + 1 < horizons.size()
                                        ? "between horizons " + horizons[l] + " and " + horizons[l + 1] + ", "
                                        : std::string();
        throw std::invalid_argument(between + "layer " + std::to_string(layer + 1) + ": a " +
                                    std::string(to_string(type)) + " would be inverted (scaled Jacobian " +
                                    std::to_string(sj) + ") at " + at + "; nothing was written");
      }
      out.min_scaled_jacobian = std::min(out.min_scaled_jacobian, sj);
    }
  });
  CellsChecked out;
  for (const CellsChecked& p : part) {
    out.volume += p.volume;
    out.min_scaled_jacobian = std::min(out.min_scaled_jacobian, p.min_scaled_jacobian);
  }
  return out;
}

}  // namespace basinmesh
