// analyzers.quality's mesh measures on boxes whose answers are known in closed form: the face
// non-orthogonality and the two-point flux error of an orthogonal box (0) and of a sheared one (the shear
// angle, and its sine, on the faces the shear tilts; 0 on the others).
#include "mesh_quality.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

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

}  // namespace
}  // namespace basinmesh::quality
