// analyzers.quality's mesh measures on boxes whose answers are known in closed form: the face
// non-orthogonality and the two-point flux error of an orthogonal box (0) and of a sheared one (the shear
// angle, and its sine, on the faces the shear tilts; 0 on the others); the quality floor on cells made bad
// on purpose (a sheared box, a flat tetrahedron on a tagged face, a needle), each named with its reason.
#include "mesh_quality.hpp"
#include "quality_floor.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace basinmesh::quality {
namespace {

// n x n x n unit hexahedra, x moved by z tan(shear): the columns lean in x.
VolumeMesh box(int n, double shear) {
  VolumeMesh m;
  const auto id = [n](int i, int j, int k) { return static_cast<std::int64_t>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.add_point({i + k * std::tan(shear), static_cast<double>(j), static_cast<double>(k)});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.add_cell(CellType::hexahedron,
                   {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                    id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return m;
}

const Metric& metric(const QualityReport& r, const std::string& name) {
  const auto it = std::find_if(r.metrics.begin(), r.metrics.end(), [&](const Metric& m) { return m.name == name; });
  if (it == r.metrics.end()) throw std::runtime_error("no metric " + name);
  return *it;
}

TEST(MeshQuality, OrthogonalBoxHasNoTwoPointFluxError) {
  QualityReport r;
  CellQuality per_cell;
  measure_mesh(box(4, 0.0), r, per_cell);
  const Metric& error = metric(r, "tpfa_flux_error");
  ASSERT_EQ(error.values.size(), 3u * 3 * 4 * 4);  // interior faces: 3 directions, 3 layers of 4 x 4
  for (const double e : error.values) EXPECT_NEAR(e, 0.0, 1e-12);
  for (const double a : metric(r, "face_non_orthogonality").values) EXPECT_NEAR(a, 0.0, 1e-6);
  EXPECT_EQ(per_cell.tpfa_flux_error.size(), 64u);
}

TEST(MeshQuality, ShearedBoxErrsBySineOfTheShearOnTheFacesItTilts) {
  const double shear = std::numbers::pi / 6;
  QualityReport r;
  CellQuality per_cell;
  measure_mesh(box(4, shear), r, per_cell);
  const Metric& error = metric(r, "tpfa_flux_error");
  const Metric& angle = metric(r, "face_non_orthogonality");
  ASSERT_EQ(error.values.size(), 144u);
  std::size_t tilted = 0, straight = 0;
  for (std::size_t f = 0; f < error.values.size(); ++f) {
    if (error.values[f] < 1e-9) {  // the faces between rows in y: the shear runs along them
      ++straight;
      EXPECT_NEAR(angle.values[f], 0.0, 1e-6);
      continue;
    }
    ++tilted;
    EXPECT_NEAR(error.values[f], 0.5, 1e-12);
    EXPECT_NEAR(angle.values[f], 30.0, 1e-9);
  }
  EXPECT_EQ(tilted, 96u);
  EXPECT_EQ(straight, 48u);
  for (const double e : per_cell.tpfa_flux_error) EXPECT_NEAR(e, 0.5, 1e-12);
  EXPECT_LT(metric(r, "scaled_jacobian.hexahedron").summary.min, 1.0);
}

TEST(QualityFloor, VerdictScaleGivesTheRegularCellOne) {
  const std::vector<Vec3> tet{{1, 1, 1}, {1, -1, -1}, {-1, -1, 1}, {-1, 1, -1}};
  EXPECT_NEAR(verdict_scaled_jacobian(CellType::tetra, scaled_jacobian(CellType::tetra, tet)), 1.0, 1e-12);
  const double h = std::sqrt(3.0) / 2;
  const std::vector<Vec3> wedge{{0, 0, 0}, {0.5, h, 0}, {1, 0, 0}, {0, 0, 1}, {0.5, h, 1}, {1, 0, 1}};
  EXPECT_NEAR(verdict_scaled_jacobian(CellType::wedge, scaled_jacobian(CellType::wedge, wedge)), 1.0, 1e-12);
  const std::vector<Vec3> pyramid{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, std::sqrt(0.5)}};
  EXPECT_NEAR(verdict_scaled_jacobian(CellType::pyramid, scaled_jacobian(CellType::pyramid, pyramid)), 1.0, 1e-12);
}

TEST(QualityFloor, NamesEveryShearedHexahedronUnderItsFloor) {
  const VolumeMesh mesh = box(3, 75 * std::numbers::pi / 180);  // scaled Jacobian cos 75 = 0.26
  QualityReport r;
  CellQuality per_cell;
  measure_mesh(mesh, r, per_cell);
  const FloorReport under = cells_under_floor(mesh, per_cell.scaled_jacobian, Floor{}, 4);
  EXPECT_EQ(under.below, 27u);
  EXPECT_EQ(under.by_type.at(CellType::hexahedron), 27u);
  ASSERT_EQ(under.worst.size(), 4u);
  EXPECT_NEAR(under.worst[0].scaled_jacobian, std::cos(75 * std::numbers::pi / 180), 1e-12);
  // Sheared by 75 degrees, a unit cell is cos 75 = 0.259 thick across its leaning faces: flat.
  EXPECT_EQ(under.worst[0].why.rfind("its corners within 0.259 m of one plane against a 3.86 m edge (flat)", 0), 0u)
      << under.worst[0].why;
  EXPECT_EQ(cells_under_floor(mesh, per_cell.scaled_jacobian, Floor{0.05, 0.2}, 4).below, 0u);  // above 0.2
}

TEST(QualityFloor, SaysAFlatTetrahedronIsFlatAndWhichSurfaceItsFaceLiesOn) {
  VolumeMesh mesh;
  for (const Vec3& p : std::vector<Vec3>{{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {3, 3, 0.05}}) mesh.add_point(p);
  mesh.add_cell(CellType::tetra, {0, 1, 2, 3});
  mesh.cell_data.push_back({"layer", 1, {2}});
  mesh.face_tag_names = {"H1", "F7"};
  mesh.face_connectivity = {2, 1, 0};  // the base, on fault F7
  mesh.face_offsets = {0, 3};
  mesh.face_tag = {1};
  QualityReport r;
  CellQuality per_cell;
  measure_mesh(mesh, r, per_cell);
  const FloorReport under = cells_under_floor(mesh, per_cell.scaled_jacobian, Floor{}, 10);
  ASSERT_EQ(under.below, 1u);
  const std::string message = floor_message(mesh, under.worst[0], Floor{});
  EXPECT_EQ(message.rfind("tetra 0 (layer 3) at (3.25, 3.25, 0.0125): scaled Jacobian ", 0), 0u) << message;
  EXPECT_NE(message.find("under the floor 0.05: its corners within 0.05 m of one plane"), std::string::npos) << message;
  EXPECT_NE(message.find("(flat)"), std::string::npos) << message;
  EXPECT_NE(message.find("faces on F7"), std::string::npos) << message;
}

TEST(QualityFloor, SaysANeedleIsANeedle) {
  VolumeMesh mesh;
  for (const Vec3& p : std::vector<Vec3>{{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0.2, 0.2, 0.1}}) mesh.add_point(p);
  mesh.add_cell(CellType::tetra, {0, 1, 2, 3});
  QualityReport r;
  CellQuality per_cell;
  measure_mesh(mesh, r, per_cell);
  const FloorReport under = cells_under_floor(mesh, per_cell.scaled_jacobian, Floor{}, 10);
  ASSERT_EQ(under.below, 1u);
  EXPECT_NE(under.worst[0].why.find("(a needle)"), std::string::npos) << under.worst[0].why;
}

}  // namespace
}  // namespace basinmesh::quality
