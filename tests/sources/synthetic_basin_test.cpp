// sources.synthetic: the model against the geometry it claims, recomputed here
// from the spec's conventions (strike clockwise from north, dip to its right,
// the hanging wall moved down the dip by the throw).
#include <synthetic_basin.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace basinmesh {
namespace {

constexpr double kPi = std::numbers::pi;

// --- The geometry, independently --------------------------------------------------------------------------------

struct Plane {
  Vec3 origin, normal, slip;
  double heave;
};

double fold(const SyntheticBasinSpec& s, double x, double y) {
  const double b = s.fold_axis * kPi / 180;
  const double cx = 0.5 * (s.extent[0] + s.extent[1]), cy = 0.5 * (s.extent[2] + s.extent[3]);
  const double eta = (x - cx) * std::cos(b) - (y - cy) * std::sin(b);
  return s.fold_amplitude * std::cos(2 * kPi * eta / s.fold_wavelength);
}

Plane plane(const SyntheticBasinSpec& s, std::size_t f) {
  const auto& F = s.faults[f];
  const double a = F.strike * kPi / 180, d = F.dip * kPi / 180;
  const double dx = std::cos(a), dy = -std::sin(a);  // dip direction: the strike turned clockwise
  const double cd = F.dip == 90 ? 0.0 : std::cos(d);
  const double heave = F.fault_throw * cd / std::sin(d);
  return {{F.x, F.y, s.top + fold(s, F.x, F.y)},
          {std::sin(d) * dx, std::sin(d) * dy, cd},
          {heave * dx, heave * dy, -F.fault_throw},
          heave};
}

double distance(const Plane& p, const Vec3& q) {
  return p.normal[0] * (q[0] - p.origin[0]) + p.normal[1] * (q[1] - p.origin[1]) + p.normal[2] * (q[2] - p.origin[2]);
}

double size_of(const SyntheticBasinSpec& s) { return std::hypot(s.extent[1] - s.extent[0], s.extent[3] - s.extent[2]); }

double level(const SyntheticBasinSpec& s, std::size_t k) {
  double z = s.top;
  for (std::size_t l = 0; l < k; ++l) z -= s.thicknesses[l];
  return z;
}

// The displacement of the block on the given side of every fault.
Vec3 displacement(const SyntheticBasinSpec& s, std::uint32_t hanging_walls) {
  Vec3 d{0, 0, 0};
  for (std::size_t f = 0; f < s.faults.size(); ++f)
    if ((hanging_walls >> f) & 1U) {
      const Plane p = plane(s, f);
      for (int i = 0; i < 3; ++i) d[i] += p.slip[i];
    }
  return d;
}

double horizon_z(const SyntheticBasinSpec& s, std::size_t k, std::uint32_t hw, double x, double y) {
  const Vec3 d = displacement(s, hw);
  return level(s, k) + fold(s, x - d[0], y - d[1]) + d[2];
}

Vec3 point(const TriMesh& m, TriMesh::VertexHandle v) {
  const auto p = m.point(v);
  return {p[0], p[1], p[2]};
}

Vec3 centroid(const TriMesh& m, TriMesh::FaceHandle fh) {
  Vec3 c{0, 0, 0};
  for (auto v : m.fv_range(fh)) {
    const Vec3 p = point(m, v);
    for (int i = 0; i < 3; ++i) c[i] += p[i] / 3;
  }
  return c;
}

bool isolated(const SyntheticFault& F) { return F.length > 0; }

// Which block a horizon face lies in, from its centroid's side of each plane (isolated faults make none).
std::uint32_t block_of(const SyntheticBasinSpec& s, const TriMesh& m, TriMesh::FaceHandle fh) {
  const Vec3 c = centroid(m, fh);
  std::uint32_t hw = 0;
  for (std::size_t f = 0; f < s.faults.size(); ++f)
    if (!isolated(s.faults[f]) && distance(plane(s, f), c) > 0) hw |= 1U << f;
  return hw;
}

// An isolated (vertical) fault in plan: along its strike from its point, across it (> 0 on the hanging wall).
double along(const SyntheticFault& F, double x, double y) {
  const double a = F.strike * kPi / 180;
  return std::sin(a) * (x - F.x) + std::cos(a) * (y - F.y);
}
double across(const SyntheticFault& F, double x, double y) {
  const double a = F.strike * kPi / 180;
  return std::cos(a) * (x - F.x) - std::sin(a) * (y - F.y);
}
double half_length(const SyntheticFault& F, std::size_t k) {
  return 0.5 * (F.length + static_cast<double>(k) * F.length_step);
}
bool cuts(const SyntheticBasinSpec& s, const SyntheticFault& F, std::size_t k) {
  const std::size_t first = F.first_horizon > 0 ? static_cast<std::size_t>(F.first_horizon - 1) : 0;
  const std::size_t last = F.last_horizon > 0 ? static_cast<std::size_t>(F.last_horizon - 1) : s.thicknesses.size();
  return isolated(F) && k >= first && k <= last;
}
// The throw along the trace: T in the middle, 0 at the tips.
double tapered_throw(const SyntheticFault& F, std::size_t k, double a) {
  return F.fault_throw * std::max(0.0, 1 - std::abs(a) / half_length(F, k));
}
// How far isolated fault F drops horizon k at (x, y), on its hanging wall or not (on the trace
// the side cannot be told from the point).
double drop(const SyntheticBasinSpec& s, const SyntheticFault& F, std::size_t k, double x, double y, bool hanging) {
  if (!cuts(s, F, k) || !hanging) return 0;
  return tapered_throw(F, k, along(F, x, y)) * std::max(0.0, 1 - std::max(0.0, across(F, x, y)) / half_length(F, k));
}

// Horizon k at vertex q of a face: the block's level less what the isolated faults drop there,
// a vertex on a trace on the face's side of it.
double horizon_z_at(const SyntheticBasinSpec& s, std::size_t k, const TriMesh& m, TriMesh::FaceHandle fh,
                    const Vec3& q) {
  const Vec3 c = centroid(m, fh);
  double z = horizon_z(s, k, block_of(s, m, fh), q[0], q[1]);
  for (const auto& F : s.faults) {
    if (!isolated(F)) continue;
    const double d = across(F, q[0], q[1]);
    const bool hanging = std::abs(d) > 1e-9 * size_of(s) ? d > 0 : across(F, c[0], c[1]) > 0;
    z -= drop(s, F, k, q[0], q[1], hanging);
  }
  return z;
}

// --- Specs ------------------------------------------------------------------------------------------------------

// Coarser than the default, to keep the tests quick; the geometry is the same.
SyntheticBasinSpec coarse() {
  SyntheticBasinSpec s;
  s.resolution = 200;
  return s;
}

SyntheticBasinSpec coarse_with(std::vector<SyntheticFault> faults) {
  SyntheticBasinSpec s = coarse();
  s.faults = std::move(faults);
  return s;
}

SyntheticBasinSpec no_faults() {
  SyntheticBasinSpec s = coarse();
  s.faults.clear();
  return s;
}

SyntheticBasinSpec vertical_fault() { return coarse_with({{4300, 3000, 0, 90, 120}}); }

SyntheticBasinSpec dipping_fault() { return coarse(); }  // the default fault: dip 60°, throw 150 m

SyntheticBasinSpec three_faults() {
  return coarse_with({{2500, 3000, 0, 60, 100}, {5000, 3000, 180, 75, 150}, {7500, 3000, 0, 90, 80}});
}

SyntheticBasinSpec oblique_fault() {
  SyntheticBasinSpec s;
  s.extent = {0, 6000, 0, 4000};
  s.resolution = 150;
  s.faults = {{3000, 2000, 35, 55, 130}};
  return s;
}

// A fault that pierces the box's NE vertical edge between horizons: side patches turn that corner.
SyntheticBasinSpec corner_fault() {
  SyntheticBasinSpec s;
  s.extent = {0, 6000, 0, 4000};
  s.resolution = 150;
  s.thicknesses = {400, 400, 400};
  s.faults = {{5300, 3400, 315, 50, 120}};
  return s;
}

// A throw larger than the layers: the lips of one fault interleave across horizons.
SyntheticBasinSpec big_throw() { return coarse_with({{5000, 3000, 10, 65, 450}}); }

// A throw larger than all the layers: between the footwall's bottom lip and the hanging wall's top
// lip no rock touches the plane, and the fault surface comes in two parts.
SyntheticBasinSpec huge_throw() { return coarse_with({{5000, 3000, 0, 60, 2000}}); }

// Near the east side, the deeper horizons' traces leave the box: lips are missing there.
SyntheticBasinSpec edge_fault() { return coarse_with({{9400, 3000, 0, 60, 150}}); }

// Map coordinates, as real models come: the tolerances are relative to the box, not to the origin.
SyntheticBasinSpec utm() {
  SyntheticBasinSpec s = coarse();
  s.extent = {500000, 510000, 6000000, 6006000};
  s.faults = {{503000, 6003000, 20, 60, 150}, {507000, 6003000, 0, 90, 100}};
  return s;
}

SyntheticFault isolated_fault_at(double x, double y, double strike, double fault_throw, double length) {
  SyntheticFault F{x, y, strike, 90, fault_throw};
  F.length = length;
  return F;
}

// An isolated fault through every horizon, its trace on a grid line (x = 4000 at 200 m): the
// trace runs through grid vertices.
SyntheticBasinSpec isolated_fault() { return coarse_with({isolated_fault_at(4000, 3000, 0, 120, 3000)}); }

// Oblique, on H2 and H3 only, its tips 150 m further out on H3 than on H2.
SyntheticBasinSpec isolated_partial() {
  SyntheticBasinSpec s = coarse();
  s.faults = {isolated_fault_at(5000, 3000, 30, 150, 2000)};
  s.faults[0].length_step = 300;
  s.faults[0].first_horizon = 2;
  s.faults[0].last_horizon = 3;
  return s;
}

// An isolated fault (F1) in the hanging wall of a dipping one (F2) that crosses the box.
SyntheticBasinSpec isolated_beside_dipping() {
  return coarse_with({isolated_fault_at(5000, 3000, 0, 100, 2000), {2000, 3000, 0, 60, 100}});
}

// Map coordinates, a strike of 115° (dipping south-west) and a trace that shortens going down.
SyntheticBasinSpec isolated_utm() {
  SyntheticBasinSpec s = coarse();
  s.extent = {500000, 510000, 6000000, 6006000};
  s.faults = {isolated_fault_at(505000, 6003000, 115, 100, 2400)};
  s.faults[0].length_step = -300;
  return s;
}

// On one horizon only: its surface is a single lens between the two lips.
SyntheticBasinSpec isolated_single() {
  SyntheticBasinSpec s = coarse();
  s.faults = {isolated_fault_at(5000, 3000, 60, 140, 2600)};
  s.faults[0].first_horizon = 3;
  s.faults[0].last_horizon = 3;
  return s;
}

// The shortest trace there may be, 4 resolutions, and a hanging wall to the west (strike 180).
SyntheticBasinSpec isolated_short() {
  return coarse_with({isolated_fault_at(5130, 2870, 180, 80, 4 * coarse().resolution)});
}

SyntheticBasinSpec flat(SyntheticBasinSpec s) {
  s.fold_amplitude = 0;
  return s;
}

struct Named {
  const char* name;
  SyntheticBasinSpec (*make)();
};
const Named kSpecs[] = {{"no_faults", no_faults},
                        {"vertical_fault", vertical_fault},
                        {"dipping_fault", dipping_fault},
                        {"three_faults", three_faults},
                        {"oblique_fault", oblique_fault},
                        {"corner_fault", corner_fault},
                        {"big_throw", big_throw},
                        {"huge_throw", huge_throw},
                        {"edge_fault", edge_fault},
                        {"utm", utm},
                        {"isolated_fault", isolated_fault},
                        {"isolated_partial", isolated_partial},
                        {"isolated_beside_dipping", isolated_beside_dipping},
                        {"isolated_utm", isolated_utm},
                        {"isolated_single", isolated_single},
                        {"isolated_short", isolated_short}};

// Models are built once per spec: the checks below only read them.
const BasinModel& model_for(const std::string& name) {
  static std::map<std::string, BasinModel> cache;  // test-only memo
  auto it = cache.find(name);
  if (it == cache.end())
    for (const auto& n : kSpecs)
      if (name == n.name) it = cache.emplace(name, make_synthetic_basin(n.make())).first;
  return it->second;
}

SyntheticBasinSpec spec_for(const std::string& name) {
  for (const auto& n : kSpecs)
    if (name == n.name) return n.make();
  return {};
}

class EveryModel : public ::testing::TestWithParam<std::string> {
 protected:
  const BasinModel& model() const { return model_for(GetParam()); }
  SyntheticBasinSpec spec() const { return spec_for(GetParam()); }
};

std::vector<std::string> spec_names() {
  std::vector<std::string> v;
  for (const auto& n : kSpecs) v.emplace_back(n.name);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Specs, EveryModel, ::testing::ValuesIn(spec_names()),
                         [](const auto& param_info) { return param_info.param; });

// --- Checks on every model ---------------------------------------------------------------------------------------

void check_counts_and_names(const BasinModel& m, const SyntheticBasinSpec& s) {
  ASSERT_EQ(m.horizons.size(), s.thicknesses.size() + 1);
  ASSERT_EQ(m.faults.size(), s.faults.size());
  ASSERT_EQ(m.boundaries.size(), 4U);
  for (std::size_t k = 0; k < m.horizons.size(); ++k) {
    EXPECT_EQ(m.horizons[k].name, "H" + std::to_string(k + 1));
    EXPECT_EQ(m.horizons[k].role, SurfaceRole::horizon);
    EXPECT_EQ(m.horizons[k].geological_type, "top");
  }
  for (std::size_t f = 0; f < m.faults.size(); ++f) {
    EXPECT_EQ(m.faults[f].name, "F" + std::to_string(f + 1));
    EXPECT_EQ(m.faults[f].role, SurfaceRole::fault);
    EXPECT_EQ(m.faults[f].geological_type, "fault");
  }
  const char* sides[] = {"south", "east", "north", "west"};
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(m.boundaries[static_cast<std::size_t>(j)].name, sides[j]);
    EXPECT_EQ(m.boundaries[static_cast<std::size_t>(j)].role, SurfaceRole::boundary);
  }
  EXPECT_EQ(m.crs.axis_units[2], "m");
  EXPECT_FALSE(m.crs.z_was_depth);
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& surf : m.surfaces(role)) {
      EXPECT_GT(surf.mesh.n_faces(), 0U) << surf.name;
      EXPECT_EQ(surf.face_part.size(), surf.mesh.n_faces()) << surf.name;
      EXPECT_EQ(surf.edge_tag.size(), surf.mesh.n_edges()) << surf.name;
    }
}

void check_horizons_face_up_on_their_surface(const BasinModel& m, const SyntheticBasinSpec& s) {
  const double tol = 1e-9 * size_of(s);
  for (std::size_t k = 0; k < m.horizons.size(); ++k) {
    const auto& mesh = m.horizons[k].mesh;
    double worst = 0;
    for (auto fh : mesh.faces()) {
      std::vector<Vec3> p;
      for (auto v : mesh.fv_range(fh)) p.push_back(point(mesh, v));
      const double area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
      ASSERT_GT(area2, 0) << m.horizons[k].name << " face " << fh.idx();
      for (const auto& q : p) worst = std::max(worst, std::abs(q[2] - horizon_z_at(s, k, mesh, fh, q)));
    }
    EXPECT_LT(worst, tol) << m.horizons[k].name;
  }
}

void check_blocks_numbered_by_hanging_walls(const BasinModel& m, const SyntheticBasinSpec& s) {
  std::map<std::uint32_t, std::set<std::int32_t>> ids;  // hanging-wall bits -> block ids seen
  for (const auto& h : m.horizons)
    for (auto fh : h.mesh.faces()) ids[block_of(s, h.mesh, fh)].insert(h.face_part[static_cast<std::size_t>(fh.idx())]);
  std::int32_t expected = 0;
  for (const auto& [hw, seen] : ids) {
    ASSERT_EQ(seen.size(), 1U) << "block " << hw << " has several ids";
    EXPECT_EQ(*seen.begin(), expected++) << "block " << hw;
  }
}

void check_border_edges_tagged_and_on_their_surface(const BasinModel& m, const SyntheticBasinSpec& s) {
  const double tol = 1e-9 * size_of(s);
  const auto on_side = [&](const Vec3& p, int j) {
    switch (j) {
      case 0:
        return p[1] == s.extent[2];
      case 1:
        return p[0] == s.extent[1];
      case 2:
        return p[1] == s.extent[3];
      default:
        return p[0] == s.extent[0];
    }
  };
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (std::size_t index = 0; index < m.surfaces(role).size(); ++index) {
      const auto& surf = m.surfaces(role)[index];
      const auto& mesh = surf.mesh;
      for (auto eh : mesh.edges()) {
        const auto& tag = surf.edge_tag[static_cast<std::size_t>(eh.idx())];
        if (!mesh.is_boundary(eh)) {
          EXPECT_FALSE(tag.tagged()) << surf.name << ": interior edge " << eh.idx() << " is tagged";
          continue;
        }
        if (!tag.tagged() && role == SurfaceRole::fault && isolated(s.faults[index])) {
          // A tip line of an isolated fault: between the tips of two horizons, on no other surface.
          const auto& F = s.faults[index];
          double shortest = 1e300, longest = 0;
          for (std::size_t k = 0; k < m.horizons.size(); ++k)
            if (cuts(s, F, k)) {
              shortest = std::min(shortest, half_length(F, k));
              longest = std::max(longest, half_length(F, k));
            }
          const auto heh = mesh.halfedge_handle(eh, 0);
          for (const Vec3& p : {point(mesh, mesh.from_vertex_handle(heh)), point(mesh, mesh.to_vertex_handle(heh))}) {
            const double a = std::abs(along(F, p[0], p[1]));
            EXPECT_TRUE(a > shortest - tol && a < longest + tol) << surf.name << ": an untagged edge off its tip lines";
          }
          continue;
        }
        ASSERT_TRUE(tag.tagged()) << surf.name << ": border edge " << eh.idx() << " is untagged";
        ASSERT_FALSE(tag == (BorderTag{role, static_cast<std::int32_t>(index)})) << surf.name << ": tagged with itself";
        if (role != SurfaceRole::boundary) {
          ASSERT_NE(tag.role, role) << surf.name << ": a border on its own kind";
        }
        const auto heh = mesh.halfedge_handle(eh, 0);
        for (const Vec3& p : {point(mesh, mesh.from_vertex_handle(heh)), point(mesh, mesh.to_vertex_handle(heh))}) {
          if (tag.role == SurfaceRole::fault) {
            ASSERT_LT(tag.index, static_cast<int>(s.faults.size()));
            EXPECT_LT(std::abs(distance(plane(s, static_cast<std::size_t>(tag.index)), p)), tol)
                << surf.name << " edge " << eh.idx() << " off fault F" << tag.index + 1;
          } else if (tag.role == SurfaceRole::boundary) {
            ASSERT_LT(tag.index, 4);
            EXPECT_TRUE(on_side(p, tag.index)) << surf.name << " edge " << eh.idx() << " off side " << tag.index;
          } else {
            ASSERT_LT(tag.index, static_cast<int>(m.horizons.size()));
          }
        }
      }
    }
}

void check_closing_surfaces_on_their_planes_facing_out(const BasinModel& m, const SyntheticBasinSpec& s) {
  const double tol = 1e-9 * size_of(s);
  const Vec3 outward[4] = {{0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  const auto normal_of = [](const TriMesh& mesh, TriMesh::FaceHandle fh) {
    std::vector<Vec3> p;
    for (auto v : mesh.fv_range(fh)) p.push_back(point(mesh, v));
    const Vec3 a{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const Vec3 b{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  for (int j = 0; j < 4; ++j) {
    const auto& mesh = m.boundaries[static_cast<std::size_t>(j)].mesh;
    for (auto fh : mesh.faces()) {
      const Vec3 n = normal_of(mesh, fh);
      const double len = std::hypot(n[0], n[1], n[2]);
      ASSERT_GT(n[0] * outward[j][0] + n[1] * outward[j][1], 0.999999 * len) << "side " << j << " face " << fh.idx();
    }
  }
  for (std::size_t f = 0; f < m.faults.size(); ++f) {
    const Plane p = plane(s, f);
    const auto& mesh = m.faults[f].mesh;
    for (auto v : mesh.vertices()) ASSERT_LT(std::abs(distance(p, point(mesh, v))), tol) << "F" << f + 1;
    for (auto fh : mesh.faces()) {
      const Vec3 n = normal_of(mesh, fh);
      const double len = std::hypot(n[0], n[1], n[2]);
      ASSERT_GT(n[0] * p.normal[0] + n[1] * p.normal[1] + n[2] * p.normal[2], 0.999999 * len)
          << "F" << f + 1 << " face " << fh.idx() << " does not face the hanging wall";
    }
  }
}

void check_manifold_without_duplicate_vertices(const BasinModel& m, const SyntheticBasinSpec& s) {
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& surf : m.surfaces(role)) {
      const auto& mesh = surf.mesh;
      for (auto v : mesh.vertices()) {
        ASSERT_TRUE(mesh.is_manifold(v)) << surf.name << " vertex " << v.idx();
        ASSERT_FALSE(mesh.is_isolated(v)) << surf.name << " vertex " << v.idx();
      }
      for (auto e : mesh.edges()) {
        int faces = 0;
        for (int i = 0; i < 2; ++i) faces += mesh.face_handle(mesh.halfedge_handle(e, i)).is_valid();
        ASSERT_LE(faces, 2);
      }
      // Within a patch (a connected component), no two vertices at one place.
      std::vector<int> component(mesh.n_vertices(), -1);
      int components = 0;
      for (auto seed : mesh.vertices()) {
        if (component[static_cast<std::size_t>(seed.idx())] >= 0) continue;
        std::vector<TriMesh::VertexHandle> stack{seed};
        component[static_cast<std::size_t>(seed.idx())] = components;
        while (!stack.empty()) {
          const auto v = stack.back();
          stack.pop_back();
          for (auto w : mesh.vv_range(v))
            if (component[static_cast<std::size_t>(w.idx())] < 0) {
              component[static_cast<std::size_t>(w.idx())] = components;
              stack.push_back(w);
            }
        }
        ++components;
      }
      std::vector<std::tuple<int, double, double, double>> keyed;
      for (auto v : mesh.vertices()) {
        const Vec3 p = point(mesh, v);
        keyed.emplace_back(component[static_cast<std::size_t>(v.idx())], p[0], p[1], p[2]);
      }
      std::sort(keyed.begin(), keyed.end());
      const double tol = 1e-6 * s.resolution;
      for (std::size_t i = 1; i < keyed.size(); ++i) {
        if (std::get<0>(keyed[i]) != std::get<0>(keyed[i - 1])) continue;
        const double d = std::hypot(std::get<1>(keyed[i]) - std::get<1>(keyed[i - 1]),
                                    std::get<2>(keyed[i]) - std::get<2>(keyed[i - 1]),
                                    std::get<3>(keyed[i]) - std::get<3>(keyed[i - 1]));
        ASSERT_GT(d, tol) << surf.name << ": duplicate vertices at " << std::get<1>(keyed[i]) << ", "
                          << std::get<2>(keyed[i]);
      }
    }
}

// Every border edge is an edge of the surface its tag names (same two points, bit for bit), and that
// surface tags it back: the model is conforming along every line where surfaces meet.
void check_conforming_along_every_tagged_edge(const BasinModel& m) {
  using Key = std::array<double, 6>;
  const auto key = [](const Vec3& a, const Vec3& b) {
    return a < b ? Key{a[0], a[1], a[2], b[0], b[1], b[2]} : Key{b[0], b[1], b[2], a[0], a[1], a[2]};
  };
  const auto border = [&](const Surface& surf) {
    std::map<Key, BorderTag> edges;
    for (auto eh : surf.mesh.edges()) {
      if (!surf.mesh.is_boundary(eh)) continue;
      const auto h = surf.mesh.halfedge_handle(eh, 0);
      edges[key(point(surf.mesh, surf.mesh.from_vertex_handle(h)), point(surf.mesh, surf.mesh.to_vertex_handle(h)))] =
          surf.edge_tag[static_cast<std::size_t>(eh.idx())];
    }
    return edges;
  };
  std::map<std::pair<SurfaceRole, int>, std::map<Key, BorderTag>> borders;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (std::size_t i = 0; i < m.surfaces(role).size(); ++i)
      borders[{role, static_cast<int>(i)}] = border(m.surfaces(role)[i]);
  for (const auto& [who, edges] : borders) {
    const std::string name = m.surfaces(who.first)[static_cast<std::size_t>(who.second)].name;
    for (const auto& [k, tag] : edges) {
      if (!tag.tagged()) continue;  // an isolated fault's tip line, on no other surface
      const auto& other = borders.at({tag.role, tag.index});
      const auto it = other.find(k);
      ASSERT_NE(it, other.end()) << name << ": an edge at (" << k[0] << ", " << k[1] << ", " << k[2]
                                 << ") is missing from "
                                 << m.surfaces(tag.role)[static_cast<std::size_t>(tag.index)].name;
      EXPECT_EQ(it->second, (BorderTag{who.first, who.second}))
          << name << " and " << m.surfaces(tag.role)[static_cast<std::size_t>(tag.index)].name << " disagree";
    }
  }
}

void check_deterministic(const BasinModel& b, const SyntheticBasinSpec& s) {
  const BasinModel a = make_synthetic_basin(s);
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (std::size_t i = 0; i < a.surfaces(role).size(); ++i) {
      const auto& ma = a.surfaces(role)[i].mesh;
      const auto& mb = b.surfaces(role)[i].mesh;
      ASSERT_EQ(ma.n_vertices(), mb.n_vertices());
      ASSERT_EQ(ma.n_faces(), mb.n_faces());
      ASSERT_EQ(0, std::memcmp(ma.points(), mb.points(), ma.n_vertices() * sizeof(TriMesh::Point)));
      for (auto fh : ma.faces()) {
        auto ia = ma.fv_range(fh).begin();
        auto ib = mb.fv_range(TriMesh::FaceHandle(fh.idx())).begin();
        for (int c = 0; c < 3; ++c, ++ia, ++ib) ASSERT_EQ(ia->idx(), ib->idx());
      }
      ASSERT_EQ(a.surfaces(role)[i].face_part, b.surfaces(role)[i].face_part);
      ASSERT_EQ(a.surfaces(role)[i].edge_tag, b.surfaces(role)[i].edge_tag);
    }
}

// One test for all the checks, so that ctest (a process per test) builds each model twice only.
TEST_P(EveryModel, Valid) {
  check_counts_and_names(model(), spec());
  check_blocks_numbered_by_hanging_walls(model(), spec());
  check_horizons_face_up_on_their_surface(model(), spec());
  check_border_edges_tagged_and_on_their_surface(model(), spec());
  check_closing_surfaces_on_their_planes_facing_out(model(), spec());
  check_manifold_without_duplicate_vertices(model(), spec());
  check_conforming_along_every_tagged_edge(model());
}

TEST_P(EveryModel, Deterministic) { check_deterministic(model(), spec()); }

// --- Lips --------------------------------------------------------------------------------------------------------

// The vertices of fault f's lip on a horizon, on its footwall or hanging-wall side, and the lip's edges.
struct Lip {
  std::vector<Vec3> points;
  std::vector<std::pair<Vec3, Vec3>> edges;
};

Lip lip(const SyntheticBasinSpec& s, const Surface& h, std::size_t f, bool hanging_wall) {
  Lip l;
  std::set<std::array<double, 3>> seen;
  for (auto eh : h.mesh.edges()) {
    const auto& tag = h.edge_tag[static_cast<std::size_t>(eh.idx())];
    if (!(tag == BorderTag{SurfaceRole::fault, static_cast<std::int32_t>(f)})) continue;
    auto heh = h.mesh.halfedge_handle(eh, 0);
    if (!h.mesh.face_handle(heh).is_valid()) heh = h.mesh.halfedge_handle(eh, 1);
    if ((((block_of(s, h.mesh, h.mesh.face_handle(heh)) >> f) & 1U) != 0) != hanging_wall) continue;
    const Vec3 a = point(h.mesh, h.mesh.from_vertex_handle(heh)), b = point(h.mesh, h.mesh.to_vertex_handle(heh));
    l.edges.emplace_back(a, b);
    for (const auto& p : {a, b})
      if (seen.insert(p).second) l.points.push_back(p);
  }
  return l;
}

double distance_to_polyline(const Vec3& q, const Lip& l) {
  double best = 1e300;
  for (const auto& [a, b] : l.edges) {
    const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double t = ((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1] + (q[2] - a[2]) * d[2]) / len2;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(q[0] - a[0] - t * d[0], q[1] - a[1] - t * d[1], q[2] - a[2] - t * d[2]));
  }
  return best;
}

// The hanging-wall lip is the footwall lip moved by the slip: heave across the strike, throw down.
void expect_lips_offset_by_slip(const SyntheticBasinSpec& s, const BasinModel& m, double tol) {
  for (std::size_t f = 0; f < s.faults.size(); ++f) {
    const Plane p = plane(s, f);
    for (std::size_t k = 0; k < m.horizons.size(); ++k) {
      const Lip fw = lip(s, m.horizons[k], f, false), hw = lip(s, m.horizons[k], f, true);
      ASSERT_GT(fw.points.size(), 2U) << "H" << k + 1 << " F" << f + 1;
      ASSERT_GT(hw.points.size(), 2U) << "H" << k + 1 << " F" << f + 1;
      int checked = 0;
      for (const auto& q : fw.points) {
        const Vec3 moved{q[0] + p.slip[0], q[1] + p.slip[1], q[2] + p.slip[2]};
        if (moved[0] <= s.extent[0] || moved[0] >= s.extent[1] || moved[1] <= s.extent[2] || moved[1] >= s.extent[3])
          continue;  // the hanging-wall lip ends at the box
        EXPECT_LT(distance_to_polyline(moved, hw), tol)
            << "H" << k + 1 << " F" << f + 1 << " at " << q[0] << ", " << q[1];
        ++checked;
      }
      EXPECT_GT(checked, 2);
    }
  }
}

TEST(SyntheticBasin, DippingFaultLipsAreOffsetByHeaveAndThrow) {
  const auto s = flat(dipping_fault());
  expect_lips_offset_by_slip(s, make_synthetic_basin(s), 1e-9 * size_of(s));
  // Folded, the lips are chords of curves: close to the slipped curve within a small part of a cell.
  expect_lips_offset_by_slip(dipping_fault(), model_for("dipping_fault"), 1e-3 * dipping_fault().resolution);
}

TEST(SyntheticBasin, ThreeFaultsLipsAreOffsetByTheirSlip) {
  expect_lips_offset_by_slip(three_faults(), model_for("three_faults"), 1e-3 * three_faults().resolution);
  expect_lips_offset_by_slip(oblique_fault(), model_for("oblique_fault"), 1e-3 * oblique_fault().resolution);
  expect_lips_offset_by_slip(big_throw(), model_for("big_throw"), 1e-3 * big_throw().resolution);
}

TEST(SyntheticBasin, NoFaultSurfaceWhereNoRockTouchesThePlane) {
  const auto s = huge_throw();
  const auto& m = model_for("huge_throw");
  // The footwall's band ends at H4's lip, the hanging wall's begins 2000 m lower at H1's.
  const double fw_bottom = level(s, 3), hw_top = level(s, 0) - s.faults[0].fault_throw;
  ASSERT_LT(hw_top, fw_bottom);
  for (auto v : m.faults[0].mesh.vertices()) {
    const double z = point(m.faults[0].mesh, v)[2];
    EXPECT_TRUE(z > fw_bottom - 2 * s.fold_amplitude || z < hw_top + 2 * s.fold_amplitude) << z;
  }
}

TEST(SyntheticBasin, LipsLeaveTheBoxWithTheTrace) {
  const auto s = edge_fault();
  const auto& m = model_for("edge_fault");
  // H1 and H2 are cut; on H4 the trace lies east of the box: one footwall patch, no lip.
  EXPECT_GT(lip(s, m.horizons[0], 0, true).points.size(), 2U);
  EXPECT_GT(lip(s, m.horizons[1], 0, true).points.size(), 2U);
  EXPECT_TRUE(lip(s, m.horizons[3], 0, false).points.empty());
  EXPECT_EQ(std::set<std::int32_t>(m.horizons[3].face_part.begin(), m.horizons[3].face_part.end()),
            std::set<std::int32_t>{0});
  // The fault surface still reaches down to where its plane leaves the box.
  double lowest = 0;
  for (auto v : m.faults[0].mesh.vertices()) lowest = std::min(lowest, point(m.faults[0].mesh, v)[2]);
  const Plane p = plane(s, 0);
  const double exit_z = p.origin[2] - (s.extent[1] - p.origin[0]) * std::tan(s.faults[0].dip * kPi / 180);
  EXPECT_LT(lowest, exit_z + 1e-6);
}

TEST(SyntheticBasin, VerticalFaultLipsShareTheirTraceAndDifferByTheThrow) {
  const auto s = vertical_fault();
  const auto& m = model_for("vertical_fault");
  const double tol = 1e-9 * size_of(s);
  for (std::size_t k = 0; k < m.horizons.size(); ++k) {
    const Lip fw = lip(s, m.horizons[k], 0, false), hw = lip(s, m.horizons[k], 0, true);
    ASSERT_EQ(fw.points.size(), hw.points.size()) << "H" << k + 1;
    auto by_xy = [](const Vec3& a, const Vec3& b) { return std::tie(a[1], a[0]) < std::tie(b[1], b[0]); };
    auto a = fw.points, b = hw.points;
    std::sort(a.begin(), a.end(), by_xy);
    std::sort(b.begin(), b.end(), by_xy);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i][0], b[i][0], tol);
      EXPECT_NEAR(a[i][1], b[i][1], tol);
      EXPECT_NEAR(a[i][2] - b[i][2], s.faults[0].fault_throw, tol) << "H" << k + 1;
    }
  }
}

// --- Isolated faults ---------------------------------------------------------------------------------------------

// A border loop of a surface: its vertices in order (the surface on the left of the halfedges
// going round it, i.e. their opposites) and the tag of the edge starting at each.
struct BorderLoop {
  std::vector<TriMesh::VertexHandle> vertices;
  std::vector<BorderTag> tags;
};

std::vector<BorderLoop> border_loops(const Surface& h) {
  const auto& mesh = h.mesh;
  std::vector<BorderLoop> loops;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (auto start : mesh.halfedges()) {
    if (!mesh.is_boundary(start) || seen[static_cast<std::size_t>(start.idx())]) continue;
    BorderLoop loop;
    for (auto heh = start; !seen[static_cast<std::size_t>(heh.idx())]; heh = mesh.next_halfedge_handle(heh)) {
      seen[static_cast<std::size_t>(heh.idx())] = 1;
      loop.vertices.push_back(mesh.from_vertex_handle(heh));
      loop.tags.push_back(h.edge_tag[static_cast<std::size_t>(mesh.edge_handle(heh).idx())]);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

BorderTag fault_tag(std::size_t f) { return {SurfaceRole::fault, static_cast<std::int32_t>(f)}; }

// The loops of a horizon with some edge on fault f.
std::vector<BorderLoop> slit_loops(const Surface& h, std::size_t f) {
  std::vector<BorderLoop> out;
  for (auto& loop : border_loops(h))
    if (std::find(loop.tags.begin(), loop.tags.end(), fault_tag(f)) != loop.tags.end()) out.push_back(loop);
  return out;
}

struct IsolatedCase {
  const char* name;
  std::size_t fault;
};
const IsolatedCase kIsolated[] = {{"isolated_fault", 0}, {"isolated_partial", 0}, {"isolated_beside_dipping", 0},
                                  {"isolated_utm", 0},   {"isolated_single", 0},  {"isolated_short", 0}};

TEST(SyntheticBasin, IsolatedFaultLeavesOneHoleTaggedWithItInEachHorizonItCuts) {
  for (const auto& c : kIsolated) {
    const auto s = spec_for(c.name);
    const auto& m = model_for(c.name);
    const auto& F = s.faults[c.fault];
    for (std::size_t k = 0; k < m.horizons.size(); ++k) {
      const auto loops = slit_loops(m.horizons[k], c.fault);
      if (!cuts(s, F, k)) {
        EXPECT_TRUE(loops.empty()) << c.name << " H" << k + 1 << " is cut";
        continue;
      }
      ASSERT_EQ(loops.size(), 1U) << c.name << " H" << k + 1;
      for (const auto& tag : loops[0].tags) EXPECT_EQ(tag, fault_tag(c.fault)) << c.name << " H" << k + 1;
      // A hole: its loop runs clockwise seen from above (the horizon on its left, outside it).
      const auto& mesh = m.horizons[k].mesh;
      double area2 = 0;
      for (std::size_t i = 0; i < loops[0].vertices.size(); ++i) {
        const Vec3 a = point(mesh, loops[0].vertices[i]);
        const Vec3 b = point(mesh, loops[0].vertices[(i + 1) % loops[0].vertices.size()]);
        area2 += (a[0] - b[0]) * (a[1] + b[1]);
      }
      EXPECT_NEAR(area2, 0, 1e-6 * s.resolution * s.resolution) << "a slit has no area in plan";
    }
    // Around the slit the horizon is one surface: the isolated fault separates no blocks (the
    // faults crossing the box here are parallel, each adds one).
    const auto through = static_cast<std::size_t>(
        std::count_if(s.faults.begin(), s.faults.end(), [](const SyntheticFault& G) { return !isolated(G); }));
    for (const auto& h : m.horizons) {
      const std::set<std::int32_t> parts(h.face_part.begin(), h.face_part.end());
      EXPECT_EQ(parts.size(), through + 1) << c.name << " " << h.name;
    }
  }
}

TEST(SyntheticBasin, IsolatedFaultLipsMeetAtItsTipsAndDifferByTheTaperedThrow) {
  for (const auto& c : kIsolated) {
    const auto s = spec_for(c.name);
    const auto& m = model_for(c.name);
    const auto& F = s.faults[c.fault];
    const double tol = 1e-9 * size_of(s);
    for (std::size_t k = 0; k < m.horizons.size(); ++k) {
      if (!cuts(s, F, k)) continue;
      const auto loops = slit_loops(m.horizons[k], c.fault);
      ASSERT_EQ(loops.size(), 1U);
      const auto& mesh = m.horizons[k].mesh;
      const double h = half_length(F, k);
      std::vector<Vec3> points;
      for (auto v : loops[0].vertices) points.push_back(point(mesh, v));
      int tips = 0, middles = 0;
      for (const auto& q : points) {
        EXPECT_LT(std::abs(across(F, q[0], q[1])), tol) << c.name << ": a lip vertex off the trace";
        const double a = along(F, q[0], q[1]);
        EXPECT_LT(std::abs(a), h + tol) << c.name << ": a lip vertex beyond the tips";
        std::vector<double> z;  // every vertex of the loop at this point of the trace
        for (const auto& r : points)
          if (std::hypot(r[0] - q[0], r[1] - q[1]) < tol) z.push_back(r[2]);
        if (std::abs(std::abs(a) - h) < tol) {
          // A tip: one vertex, where the throw is 0.
          EXPECT_EQ(z.size(), 1U) << c.name << " H" << k + 1 << ": the lips do not share the tip at " << a;
          ++tips;
          continue;
        }
        ASSERT_EQ(z.size(), 2U) << c.name << " H" << k + 1 << " at " << a;
        EXPECT_NEAR(std::abs(z[0] - z[1]), tapered_throw(F, k, a), tol) << c.name << " H" << k + 1 << " at " << a;
        if (std::abs(a) < tol) {
          EXPECT_NEAR(std::abs(z[0] - z[1]), F.fault_throw, tol) << "the throw peaks in the middle";
          ++middles;
        }
      }
      EXPECT_EQ(tips, 2) << c.name << " H" << k + 1;
      EXPECT_EQ(middles, 2) << c.name << " H" << k + 1 << ": a vertex of each lip in the middle";
    }
  }
}

TEST(SyntheticBasin, IsolatedFaultTipsMoveByHalfTheLengthStepPerHorizon) {
  for (const char* name : {"isolated_partial", "isolated_utm"}) {
    const auto s = spec_for(name);
    const auto& m = model_for(name);
    const auto& F = s.faults[0];
    const double tol = 1e-9 * size_of(s);
    std::vector<double> ends;  // the furthest tip from the middle, per horizon cut
    for (std::size_t k = 0; k < m.horizons.size(); ++k) {
      if (!cuts(s, F, k)) continue;
      double lo = 0, hi = 0;
      const auto loops = slit_loops(m.horizons[k], 0);
      ASSERT_EQ(loops.size(), 1U);
      for (auto v : loops[0].vertices) {
        const Vec3 q = point(m.horizons[k].mesh, v);
        lo = std::min(lo, along(F, q[0], q[1]));
        hi = std::max(hi, along(F, q[0], q[1]));
      }
      EXPECT_NEAR(hi, -lo, tol) << name << ": the trace is centred on its point";
      ends.push_back(hi);
    }
    ASSERT_GE(ends.size(), 2U);
    EXPECT_NEAR(ends[0], 0.5 * (F.length + (F.first_horizon > 0 ? F.first_horizon - 1 : 0) * F.length_step), tol);
    for (std::size_t i = 1; i < ends.size(); ++i) EXPECT_NEAR(ends[i] - ends[i - 1], 0.5 * F.length_step, tol) << name;
  }
}

TEST(SyntheticBasin, IsolatedFaultOnSomeHorizonsLeavesTheOthersWhole) {
  const auto s = isolated_partial();
  const auto& m = model_for("isolated_partial");
  for (std::size_t k : {0U, 3U}) {
    const auto& h = m.horizons[k];
    EXPECT_EQ(border_loops(h).size(), 1U) << h.name << ": the box's border only";
    for (const auto& tag : h.edge_tag) EXPECT_NE(tag.role, SurfaceRole::fault) << h.name;
    // And it does not move: the fold alone.
    for (auto v : h.mesh.vertices()) {
      const Vec3 q = point(h.mesh, v);
      EXPECT_NEAR(q[2], horizon_z(s, k, 0, q[0], q[1]), 1e-9 * size_of(s)) << h.name;
    }
  }
  EXPECT_EQ(slit_loops(m.horizons[1], 0).size(), 1U);
  EXPECT_EQ(slit_loops(m.horizons[2], 0).size(), 1U);
}

TEST(SyntheticBasin, FarFromAnIsolatedFaultNothingMoves) {
  for (const char* name : {"isolated_fault", "isolated_utm"}) {
    const auto s = spec_for(name);
    const auto& m = model_for(name);
    const auto& F = s.faults[0];
    std::size_t moved = 0;
    for (std::size_t k = 0; k < m.horizons.size(); ++k)
      for (auto v : m.horizons[k].mesh.vertices()) {
        const Vec3 q = point(m.horizons[k].mesh, v);
        const double still = horizon_z(s, k, 0, q[0], q[1]);  // the fold, recomputed: within rounding
        if (std::abs(q[2] - still) < 1e-9 * size_of(s)) continue;
        ++moved;
        // Only on the hanging wall, between the tips, within half the trace from it (or on a lip).
        const double a = along(F, q[0], q[1]), d = across(F, q[0], q[1]), h = half_length(F, k);
        EXPECT_TRUE(std::abs(a) < h && d > -1e-9 * size_of(s) && d < h) << name << " at " << q[0] << ", " << q[1];
        EXPECT_GT(still - q[2], 0) << "the hanging wall goes down";
        EXPECT_LE(still - q[2], F.fault_throw * (1 + 1e-12));
      }
    EXPECT_GT(moved, 100U) << name;
  }
}

TEST(SyntheticBasin, IsolatedFaultSurfaceRunsFromTheHighestLipToTheLowest) {
  for (const auto& c : kIsolated) {
    const auto s = spec_for(c.name);
    const auto& m = model_for(c.name);
    const auto& F = s.faults[c.fault];
    const auto& surface = m.faults[c.fault];
    std::vector<std::size_t> cut;
    for (std::size_t k = 0; k < m.horizons.size(); ++k)
      if (cuts(s, F, k)) cut.push_back(k);
    // A lens per horizon, a strip between each two.
    const std::set<std::int32_t> parts(surface.face_part.begin(), surface.face_part.end());
    EXPECT_EQ(parts.size(), 2 * cut.size() - 1) << c.name;
    double top = -1e300, bottom = 1e300;
    for (auto v : surface.mesh.vertices()) {
      top = std::max(top, point(surface.mesh, v)[2]);
      bottom = std::min(bottom, point(surface.mesh, v)[2]);
    }
    const auto lip_extreme = [&](std::size_t k, bool highest) {
      double z = highest ? -1e300 : 1e300;
      const auto loops = slit_loops(m.horizons[k], c.fault);
      for (auto v : loops.at(0).vertices) {
        const double q = point(m.horizons[k].mesh, v)[2];
        z = highest ? std::max(z, q) : std::min(z, q);
      }
      return z;
    };
    EXPECT_EQ(top, lip_extreme(cut.front(), true)) << c.name;
    EXPECT_EQ(bottom, lip_extreme(cut.back(), false)) << c.name;
    // Its border: the lips, tagged with their horizons, and the two tip lines between them.
    std::size_t tagged = 0, untagged = 0;
    for (auto eh : surface.mesh.edges()) {
      if (!surface.mesh.is_boundary(eh)) continue;
      (surface.edge_tag[static_cast<std::size_t>(eh.idx())].tagged() ? tagged : untagged) += 1;
    }
    EXPECT_GT(tagged, 0U);
    EXPECT_EQ(untagged > 0, cut.size() > 1) << c.name << ": tip lines only between horizons";
  }
}

TEST(SyntheticBasin, IsolatedFaultAtAnyStrikeAndPlaceIsValid) {
  // The slit is cut out of the grid whatever the trace's angle to it and wherever its tips fall.
  for (int strike = 0; strike < 360; strike += 25)
    for (const double shift : {0.0, 37.5, 110.0}) {
      SyntheticBasinSpec s = coarse();
      s.faults = {isolated_fault_at(5000 + shift, 3000 - 0.5 * shift, strike, 100, 1700 + 3 * shift)};
      s.faults[0].length_step = shift - 50;
      SCOPED_TRACE("strike " + std::to_string(strike) + ", shift " + std::to_string(shift));
      ASSERT_TRUE(check_synthetic_basin(s).empty()) << check_synthetic_basin(s).front().message;
      const BasinModel m = make_synthetic_basin(s);
      check_horizons_face_up_on_their_surface(m, s);
      check_border_edges_tagged_and_on_their_surface(m, s);
      check_manifold_without_duplicate_vertices(m, s);
      check_conforming_along_every_tagged_edge(m);
      for (std::size_t k = 0; k < m.horizons.size(); ++k) EXPECT_EQ(slit_loops(m.horizons[k], 0).size(), 1U);
    }
}

// --- Areas ------------------------------------------------------------------------------------------------------

double xy_area(const Surface& h) {
  double a = 0;
  for (auto fh : h.mesh.faces()) {
    std::vector<Vec3> p;
    for (auto v : h.mesh.fv_range(fh)) p.push_back(point(h.mesh, v));
    a += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  }
  return a;
}

// Faults striking north-south that cross the box: each leaves a gap of heave × the box's depth in y.
void expect_area_is_box_minus_gaps(const SyntheticBasinSpec& s, const BasinModel& m, double relative) {
  const double box = (s.extent[1] - s.extent[0]) * (s.extent[3] - s.extent[2]);
  double gaps = 0;
  for (std::size_t f = 0; f < s.faults.size(); ++f) gaps += plane(s, f).heave * (s.extent[3] - s.extent[2]);
  for (const auto& h : m.horizons) EXPECT_NEAR(xy_area(h), box - gaps, relative * box) << h.name;
}

TEST(SyntheticBasin, HorizonAreaIsTheBoxLessTheHeaveGaps) {
  expect_area_is_box_minus_gaps(no_faults(), model_for("no_faults"), 1e-12);
  expect_area_is_box_minus_gaps(vertical_fault(), model_for("vertical_fault"), 1e-12);
  const auto flat_dipping = flat(dipping_fault());
  expect_area_is_box_minus_gaps(flat_dipping, make_synthetic_basin(flat_dipping), 1e-10);
  expect_area_is_box_minus_gaps(dipping_fault(), model_for("dipping_fault"), 1e-5);
  expect_area_is_box_minus_gaps(three_faults(), model_for("three_faults"), 1e-5);
  // A vertical isolated fault takes no area: its slit has none.
  expect_area_is_box_minus_gaps(isolated_fault(), model_for("isolated_fault"), 1e-12);
  expect_area_is_box_minus_gaps(isolated_utm(), model_for("isolated_utm"), 1e-12);
  expect_area_is_box_minus_gaps(flat(isolated_beside_dipping()), make_synthetic_basin(flat(isolated_beside_dipping())),
                                1e-10);
}

// --- The default ------------------------------------------------------------------------------------------------
// (How long it takes is measured in basinmesh_bench: BM_SyntheticBasin.)

TEST(SyntheticBasin, DefaultIsOneDippingFault) {
  const BasinModel m = make_synthetic_basin({});
  ASSERT_EQ(m.horizons.size(), 4U);
  ASSERT_EQ(m.faults.size(), 1U);
  for (const auto& h : m.horizons) {
    std::set<std::int32_t> parts(h.face_part.begin(), h.face_part.end());
    EXPECT_EQ(parts, (std::set<std::int32_t>{0, 1})) << h.name << ": a footwall and a hanging-wall patch";
  }
}

// --- Refused specs ------------------------------------------------------------------------------------------------

std::string refusal(const SyntheticBasinSpec& s) {
  try {
    (void)make_synthetic_basin(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(built)";
}

std::string first_param(const SyntheticBasinSpec& s) {
  const auto problems = check_synthetic_basin(s);
  return problems.empty() ? "(none)" : problems.front().param;
}

#define EXPECT_REFUSED(spec, text)                                                                     \
  do {                                                                                                 \
    const std::string message = refusal(spec);                                                         \
    EXPECT_NE(message.find(text), std::string::npos) << "expected \"" << text << "\" in: " << message; \
  } while (false)

TEST(SyntheticBasin, RefusesBadSpecsWithClearMessages) {
  auto s = no_faults();
  s.thicknesses.clear();
  EXPECT_REFUSED(s, "at least one layer thickness");
  EXPECT_EQ(first_param(s), "thicknesses");

  s = no_faults();
  s.thicknesses = {100, -5};
  EXPECT_REFUSED(s, "layer 2: the thickness must be positive");

  s = no_faults();
  s.extent = {10, 0, 0, 10};
  EXPECT_REFUSED(s, "x_min < x_max");
  EXPECT_EQ(first_param(s), "extent");

  s = no_faults();
  s.resolution = 0.5;
  EXPECT_REFUSED(s, "vertices per horizon");
  EXPECT_EQ(first_param(s), "resolution");

  s = no_faults();
  s.fold_amplitude = 2000;
  s.fold_wavelength = 5000;
  EXPECT_REFUSED(s, "the fold is too steep");
  EXPECT_EQ(first_param(s), "fold_amplitude");

  s = dipping_fault();
  s.faults[0].dip = 5;
  EXPECT_REFUSED(s, "fault F1: the dip must lie in [10, 90]");
  EXPECT_EQ(first_param(s), "fault_dip");

  s = dipping_fault();
  s.faults[0].fault_throw = 0;
  EXPECT_REFUSED(s, "fault F1: the throw must be positive");
  EXPECT_EQ(first_param(s), "fault_throw");

  s = dipping_fault();
  s.faults[0].x = 50000;
  EXPECT_REFUSED(s, "fault F1 does not cut the box");

  s = dipping_fault();
  s.faults = {{4000, 3000, 0, 45, 100}, {6000, 3000, 180, 45, 100}};
  EXPECT_REFUSED(s, "faults 1 and 2 cross inside the box: not supported yet");
  EXPECT_EQ(first_param(s), "fault_x");

  s = dipping_fault();
  s.faults = {{4000, 3000, 0, 90, 100}, {4000, 3000, 180, 90, 100}};
  EXPECT_REFUSED(s, "coincide");

  s = dipping_fault();
  s.faults = {{0, 0, 45, 90, 100}};
  EXPECT_REFUSED(s, "fault F1 runs along a vertical edge of the box");

  s = dipping_fault();
  s.faults.assign(9, SyntheticFault{});
  EXPECT_REFUSED(s, "at most 8 faults");

  // A throw equal to a layer's thickness puts a hanging-wall lip on the next footwall lip.
  s = flat(dipping_fault());
  s.thicknesses = {300, 300};
  s.faults[0].fault_throw = 300;
  EXPECT_REFUSED(s, "fault F1: the lips of H1 (hanging wall) and H2 (footwall) cross or touch");

  EXPECT_TRUE(check_synthetic_basin(SyntheticBasinSpec{}).empty());
}

TEST(SyntheticBasin, RefusesIsolatedFaultsItCannotBuild) {
  auto s = isolated_fault();
  s.faults[0].dip = 60;
  EXPECT_REFUSED(s,
                 "fault F1: an isolated fault (length > 0) must be vertical (dip 90), got 60: dipping isolated "
                 "faults are not supported yet");
  EXPECT_EQ(first_param(s), "fault_dip");

  s = isolated_fault();
  s.faults[0].length = 5000;  // its tips 500 m from the north and south sides
  EXPECT_REFUSED(s,
                 "fault F1: its tips and the hanging wall it lowers (as far as half its trace from it) must stay "
                 "4 grid cells (800 m) inside the box");
  EXPECT_EQ(first_param(s), "fault_length");

  s = isolated_fault();
  s.faults[0].x = 8000;  // the hanging wall it lowers reaches x = 9500, 500 m from the east side
  EXPECT_REFUSED(s, "must stay 4 grid cells (800 m) inside the box");

  s = isolated_fault();
  s.faults[0].length = 700;
  EXPECT_REFUSED(s, "fault F1: its trace on H1 is 700 m long, shorter than 4 times the resolution (800 m)");
  EXPECT_EQ(first_param(s), "fault_length");

  s = isolated_fault();
  s.faults[0].length_step = -800;
  EXPECT_REFUSED(s, "fault F1: its trace on H4 is 600 m long, shorter than 4 times the resolution (800 m)");
  EXPECT_EQ(first_param(s), "fault_length_step");

  s = isolated_fault();
  s.faults[0].fault_throw = 300;  // layer 2 is 300 m thick
  EXPECT_REFUSED(s,
                 "fault F1: the throw 300 m must stay below the thickness of layer 2 (300 m), next to a horizon "
                 "it cuts");
  EXPECT_EQ(first_param(s), "fault_throw");
  s.faults[0].first_horizon = 4;  // only the bottom horizon, under layer 3 (500 m)
  EXPECT_TRUE(check_synthetic_basin(s).empty());

  s = isolated_fault();
  s.faults[0].first_horizon = 3;
  s.faults[0].last_horizon = 2;
  EXPECT_REFUSED(s, "fault F1: first_horizon 3 comes after last_horizon 2");
  EXPECT_EQ(first_param(s), "fault_first_horizon");

  s = isolated_fault();
  s.faults[0].last_horizon = 5;
  EXPECT_REFUSED(s, "fault F1: last_horizon must lie in [0, 4] (1-based, 0: all horizons), got 5");
  EXPECT_EQ(first_param(s), "fault_last_horizon");

  s = vertical_fault();
  s.faults[0].length_step = 100;
  EXPECT_REFUSED(s,
                 "fault F1: length_step applies to isolated faults only (fault_length > 0): this one crosses the "
                 "box");
  EXPECT_EQ(first_param(s), "fault_length_step");

  s = isolated_fault();
  s.faults[0].length = -10;
  EXPECT_REFUSED(s, "fault F1: the length must be 0 (across the box) or positive, got -10");

  s = isolated_beside_dipping();
  s.faults[1].x = 6000;  // the dipping fault through the hanging wall the isolated one lowers
  EXPECT_REFUSED(s,
                 "faults F1 and F2 come too close: an isolated fault and the hanging wall it lowers must stay 4 "
                 "grid cells (800 m) from other faults");
  EXPECT_EQ(first_param(s), "fault_x");

  s = isolated_fault();
  s.faults.push_back(isolated_fault_at(6500, 3000, 0, 100, 2000));  // in the first one's hanging wall
  EXPECT_REFUSED(s, "faults F1 and F2 come too close");
  s.faults[1].x = 7500;
  s.faults[1].strike = 180;  // its hanging wall to the west, towards F1's: 1500 + 800 + 800 + 1000 m > 3500
  EXPECT_REFUSED(s, "faults F1 and F2 come too close");
  s.faults[1].x = 8500;
  s.faults[1].strike = 0;
  s.faults[1].length = 1600;
  s.faults[1].x = 7500;  // 7500 - 800 = 6700 > 4000 + 1500 + 800 = 6300, and 7500 + 800 + 800 <= 10000
  EXPECT_TRUE(check_synthetic_basin(s).empty()) << refusal(s);
}

}  // namespace
}  // namespace basinmesh
