// unfolders.projection on the RINGMesh models: without faults it is the plan view itself; with
// faults every triangle keeps its orientation, each sewn lip vertex stands between its two copies
// seen from above (the gap closed), and away from the faults the horizon barely moves.
#include <gocad_reader.hpp>
#include <harmonic_unfolding.hpp>
#include <mean_value_embedding.hpp>
#include <refusal.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

fs::path model(const std::string& name) { return fs::path(BASINMESH_SHARED_DIR) / "data" / "ringmesh" / name; }

UnfoldedModel projected(const std::string& name) {
  unfolding::HarmonicSettings settings;
  settings.projection = true;
  return unfolding::unfold_harmonic(std::make_shared<const BasinModel>(gocad::read_gocad(model(name))), settings);
}

double plan_distance(const Vec2& uv, const Vec3& p) { return std::hypot(uv[0] - p[0], uv[1] - p[1]); }

TEST(ProjectionUnfolding, ModelA1IsItsPlanView) {
  if (!fs::exists(model("modelA1.ml"))) GTEST_SKIP() << "needs ../shared/data: absent";
  const UnfoldedModel unfolded = projected("modelA1.ml");
  ASSERT_EQ(unfolded.horizons.size(), 5U);
  for (const UnfoldedHorizon& h : unfolded.horizons) {
    EXPECT_TRUE(unfolding::folded_triangles(h).empty());
    for (std::size_t t = 0; t < h.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) ASSERT_LT(plan_distance(h.uv[h.triangles[t][k]], h.xyz[h.triangle_xyz[t][k]]), 1e-6);
    // The Coons corners are the box's: where the border turns by a right angle.
    for (const std::size_t c : h.border_corners) {
      const Vec2& p = h.border.points[c];
      EXPECT_TRUE(std::abs(p[0] + 5291.109375) < 1e-3 || std::abs(p[0] - 10949.2646484375) < 1e-3) << p[0];
      EXPECT_TRUE(std::abs(p[1] + 3582.5927734375) < 1e-3 || std::abs(p[1] - 5817.4287109375) < 1e-3) << p[1];
    }
  }
}

// modelA2's two faults dip at about 60 degrees: their lips stand a few hundred metres apart in plan.
TEST(ProjectionUnfolding, ModelA2GapsClosedBetweenTheLips) {
  if (!fs::exists(model("modelA2.ml"))) GTEST_SKIP() << "needs ../shared/data: absent";
  const UnfoldedModel unfolded = projected("modelA2.ml");
  std::size_t lip_vertices = 0;
  double moved = 0;       // the farthest any other vertex stands from where it is seen from above
  double worst = -1e300;  // how far a lip vertex stands from its copies' mean, beyond the gap
  for (const UnfoldedHorizon& h : unfolded.horizons) {
    EXPECT_TRUE(unfolding::folded_triangles(h).empty());
    std::set<std::uint32_t> on_path;
    for (const auto& path : h.fault_paths) on_path.insert(path.vertices.begin(), path.vertices.end());
    // Each vertex's copies (one per lip) seen from above.
    std::vector<std::vector<Vec3>> copies(h.uv.size());
    for (std::size_t t = 0; t < h.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) copies[h.triangles[t][k]].push_back(h.xyz[h.triangle_xyz[t][k]]);
    for (std::size_t v = 0; v < h.uv.size(); ++v) {
      double gap = 0;
      for (const Vec3& a : copies[v])
        for (const Vec3& b : copies[v]) gap = std::max(gap, std::hypot(a[0] - b[0], a[1] - b[1]));
      if (on_path.count(static_cast<std::uint32_t>(v)) != 0) {
        ++lip_vertices;
        Vec3 middle{0, 0, 0};
        for (const Vec3& a : copies[v])
          for (int d = 0; d < 3; ++d) middle[d] += a[d] / static_cast<double>(copies[v].size());
        worst = std::max(worst, plan_distance(h.uv[v], middle) - gap);
      } else {
        moved = std::max(moved, plan_distance(h.uv[v], copies[v].front()));
      }
    }
  }
  EXPECT_GT(lip_vertices, 100U);
  EXPECT_LE(worst, 1e-6);   // each lip vertex within its gap of its copies' mean
  EXPECT_LT(moved, 100.0);  // the others move less than 100 m to close the gaps (68.6 m here)
}

TEST(ProjectionUnfolding, SharedFaultPathsAreRefused) {
  if (!fs::exists(model("modelA2.ml"))) GTEST_SKIP() << "needs ../shared/data: absent";
  unfolding::HarmonicSettings settings;
  settings.projection = true;
  settings.shared_fault_paths = true;
  const auto basin = std::make_shared<const BasinModel>(gocad::read_gocad(model("modelA2.ml")));
  EXPECT_EQ(test::refusal_of([&] { return unfolding::unfold_harmonic(basin, settings); }),
            "the projection keeps each horizon's own fault traces: shared fault paths need the mean-value "
            "flattening (unfolders.harmonic)");
}

}  // namespace
}  // namespace basinmesh
