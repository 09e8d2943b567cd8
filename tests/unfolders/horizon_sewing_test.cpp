// Sewing a horizon where one fault ends on another, on a horizon built by hand (no data files):
// piece A west of fault f1 (x < 0), pieces B1 and B2 east of it, split along y = 0 by fault f3,
// which ends on f1 at the origin. Each piece has its own vertices; the faults' throws put B1
// 0.1 and B2 0.2 below A, so every lip lies apart in 3D.
#include <horizon_sewing.hpp>
#include <refusal.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace basinmesh {
namespace {

constexpr int kCells = 4;  // per unit of length

// A rectangle of the horizon at height z, triangulated counter-clockwise seen from above.
void add_piece(Surface& s, double x0, double x1, double y0, double y1, double z, std::int32_t part) {
  const int nx = static_cast<int>(std::lround((x1 - x0) * kCells)),
            ny = static_cast<int>(std::lround((y1 - y0) * kCells));
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      v.push_back(s.mesh.add_vertex(TriMesh::Point(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, z)));
  auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * (nx + 1) + i)]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      s.mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      s.mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      s.face_part.insert(s.face_part.end(), 2, part);
    }
}

// Border edges on x = 0 lie on f1 (fault 0); on y = 0 east of it, on `y_zero` (f3, or the box).
void tag_borders(Surface& s, BorderTag y_zero) {
  s.edge_tag.assign(s.mesh.n_edges(), BorderTag{});
  for (const auto e : s.mesh.edges()) {
    if (!s.mesh.is_boundary(e)) continue;
    const auto h = s.mesh.halfedge_handle(e, 0);
    const auto a = s.mesh.point(s.mesh.from_vertex_handle(h)), b = s.mesh.point(s.mesh.to_vertex_handle(h));
    const double x = (a[0] + b[0]) / 2, y = (a[1] + b[1]) / 2;
    BorderTag& tag = s.edge_tag[static_cast<std::size_t>(e.idx())];
    if (std::abs(a[0]) < 1e-12 && std::abs(b[0]) < 1e-12)
      tag = {SurfaceRole::fault, 0};
    else if (std::abs(a[1]) < 1e-12 && std::abs(b[1]) < 1e-12 && x > 0 && std::abs(y) < 1e-12)
      tag = y_zero;
    else
      tag = {SurfaceRole::boundary, 0};
  }
}

void build(Surface& s, BorderTag y_zero) {
  add_piece(s, -1, 0, -1, 1, 0.0, 0);
  add_piece(s, 0, 1, -1, 0, -0.1, 1);
  add_piece(s, 0, 1, 0, 1, -0.2, 2);
  tag_borders(s, y_zero);
}

TEST(HorizonSewing, AFaultEndingOnAnotherEndsOnItsPath) {
  Surface s;
  build(s, {SurfaceRole::fault, 1});
  const auto sewn = unfolding::sew_horizon(s, "horizon H", {"f1", "f3"});
  const auto& paths = sewn.horizon.fault_paths;
  ASSERT_EQ(paths.size(), 2U);
  const FaultPath& f1 = paths[0].fault == 0 ? paths[0] : paths[1];
  const FaultPath& f3 = paths[0].fault == 0 ? paths[1] : paths[0];
  EXPECT_EQ(f1.ends_on, BorderTag::kNone);
  EXPECT_FALSE(f1.ends_inside);
  EXPECT_EQ(f3.ends_on, 0);
  EXPECT_FALSE(f3.ends_inside);
  // The lips' vertices agree along both faults: nothing is inserted, one sewn vertex per grid line.
  ASSERT_EQ(f1.vertices.size(), static_cast<std::size_t>(2 * kCells + 1));
  ASSERT_EQ(f3.vertices.size(), static_cast<std::size_t>(kCells + 1));
  // f3 runs from the box (x = 1) to the junction, its last vertex, in f1's middle.
  const auto xyz = [&](std::uint32_t v) { return sewn.vertex_xyz[v]; };
  EXPECT_NEAR(xyz(f3.vertices.front())[0], 1.0, 1e-12);
  EXPECT_EQ(f3.vertices.back(), f1.vertices[kCells]);
  const Vec3 junction = xyz(f3.vertices.back());
  EXPECT_NEAR(junction[0], 0.0, 1e-12);
  EXPECT_NEAR(junction[1], 0.0, 1e-12);
  EXPECT_NEAR(junction[2], -0.1, 1e-12);  // the mean of its three copies: 0, -0.1 and -0.2
  // One disk: 3 pieces of 4 x 8, 4 x 4, 4 x 4 cells, all their triangles, the lips' vertices merged.
  EXPECT_EQ(sewn.horizon.triangles.size(), static_cast<std::size_t>(2 * 4 * kCells * kCells));
  EXPECT_EQ(sewn.vertex_xyz.size(), static_cast<std::size_t>((2 * kCells + 1) * (2 * kCells + 1)));
  EXPECT_EQ(sewn.border.size(), static_cast<std::size_t>(8 * kCells));
}

TEST(HorizonSewing, ThreeLipsWithoutAJunctionAreRefused) {
  Surface s;
  build(s, {SurfaceRole::boundary, 0});  // B1 and B2 apart along y = 0, but no fault there
  EXPECT_EQ(test::refusal_of([&] {
              return unfolding::sew_horizon(s, "horizon H", {"f1", "f3"});
            }),
            "horizon H: fault f1 leaves 3 lips on the horizon; the one from (0, 1, -0.2) to (0, 0, -0.2) has none "
            "running back between the same ends: not supported yet");
}

}  // namespace
}  // namespace basinmesh
