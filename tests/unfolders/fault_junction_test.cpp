// unfolders.harmonic on modelA5, whose fault f3 ends on fault f1: f1 leaves three lips on each
// horizon f3 cuts (one whole, one cut in two where f3 meets it) and f3 two that end on f1. Sewn, each
// horizon must be one disk flattened one-to-one onto the box, with f3's path ending on a vertex
// of f1's path.
#include <barycentric_map.hpp>
#include <coons_grid.hpp>
#include <gocad_reader.hpp>
#include <harmonic_unfolding.hpp>
#include <matched_nodes.hpp>
#include <refusal.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

fs::path model_a5() { return fs::path(BASINMESH_SHARED_DIR) / "data" / "ringmesh" / "modelA5.ml"; }

std::int32_t fault_index(const BasinModel& model, const std::string& name) {
  for (std::size_t f = 0; f < model.faults.size(); ++f)
    if (model.faults[f].name == name) return static_cast<std::int32_t>(f);
  return BorderTag::kNone;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

TEST(FaultJunction, ModelA5HorizonsSewnIntoOneDiskEach) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const auto model = std::make_shared<const BasinModel>(gocad::read_gocad(model_a5()));
  const std::int32_t f1 = fault_index(*model, "f1");
  const std::int32_t f3 = fault_index(*model, "f3");
  ASSERT_NE(f1, BorderTag::kNone);
  ASSERT_NE(f3, BorderTag::kNone);
  const UnfoldedModel unfolded = unfolding::unfold_harmonic(model, {});
  ASSERT_EQ(unfolded.horizons.size(), 5U);
  for (std::size_t k = 0; k < unfolded.horizons.size(); ++k) {
    const UnfoldedHorizon& h = unfolded.horizons[k];
    SCOPED_TRACE(model->horizons[k].name);
    // One-to-one: every triangle counter-clockwise, and together they cover the box once.
    double area = 0;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& t : h.triangles) {
      const double a = cross(h.uv[t[0]], h.uv[t[1]], h.uv[t[2]]);
      ASSERT_GT(a, 0);
      area += a / 2;
    }
    for (const Vec2& p : h.border.points) {
      x0 = std::min(x0, p[0]);
      x1 = std::max(x1, p[0]);
      y0 = std::min(y0, p[1]);
      y1 = std::max(y1, p[1]);
    }
    EXPECT_NEAR(area, (x1 - x0) * (y1 - y0), 1e-9 * (x1 - x0) * (y1 - y0));

    // f3 does not reach the bottom of the box: there f1 alone cuts the horizon.
    const bool bottom = k + 1 == unfolded.horizons.size();
    ASSERT_EQ(h.fault_paths.size(), bottom ? 1U : 2U);
    if (bottom) {
      EXPECT_EQ(h.fault_paths[0].fault, f1);
      EXPECT_EQ(h.fault_paths[0].ends_on, BorderTag::kNone);
      continue;
    }
    const auto path_of = [&](std::int32_t f) {
      return std::find_if(h.fault_paths.begin(), h.fault_paths.end(), [&](const FaultPath& p) { return p.fault == f; });
    };
    const auto across = path_of(f1);
    const auto ending = path_of(f3);
    ASSERT_NE(across, h.fault_paths.end());
    ASSERT_NE(ending, h.fault_paths.end());
    EXPECT_EQ(across->ends_on, BorderTag::kNone);
    EXPECT_FALSE(across->ends_inside);
    EXPECT_EQ(ending->ends_on, f1);
    EXPECT_FALSE(ending->ends_inside);
    // The junction is f3's last vertex and an interior vertex of f1's path; f3 starts on the box.
    const auto junction = std::find(across->vertices.begin() + 1, across->vertices.end() - 1, ending->vertices.back());
    EXPECT_NE(junction, across->vertices.end() - 1);
    EXPECT_EQ(std::count(ending->vertices.begin(), ending->vertices.end(), ending->vertices.back()), 1);
    const Vec2& start = h.uv[ending->vertices.front()];
    const double to_box = std::min({start[0] - x0, x1 - start[0], start[1] - y0, y1 - start[1]});
    EXPECT_LT(to_box, 1e-6 * (x1 - x0));
    // f3's path crosses f1's nowhere but at the junction: their vertices share only it.
    for (std::size_t v = 0; v + 1 < ending->vertices.size(); ++v)
      EXPECT_EQ(std::count(across->vertices.begin(), across->vertices.end(), ending->vertices[v]), 0);
  }
}

// The nodes of fault f's walls on a horizon, each with its wall neighbours.
std::map<std::size_t, std::set<std::size_t>> walls(const GridStack& grids, const HorizonGrid& g, std::int16_t f) {
  std::map<std::size_t, std::set<std::size_t>> next;
  for (std::uint32_t j = 0; j < grids.nj; ++j)
    for (std::uint32_t i = 0; i < grids.ni; ++i) {
      const std::size_t n = grids.node(i, j);
      for (int e = 0; e < 4; ++e) {
        if (g.edge_fault[n][e] != f) continue;
        const std::size_t a = e == kAntiDiagonal ? grids.node(i + 1, j) : n;
        const std::size_t b = e == kEast       ? grids.node(i + 1, j)
                              : e == kNorth    ? grids.node(i, j + 1)
                              : e == kDiagonal ? grids.node(i + 1, j + 1)
                                               : grids.node(i, j + 1);
        next[a].insert(b);
        next[b].insert(a);
      }
    }
  return next;
}

// With the paper's placement, f3's chain on each horizon runs from the box to a node of f1's chain,
// which the mapper splits in three: one copy in each of the three fault blocks that meet there.
TEST(FaultJunction, ModelA5ChainsEndOnTheOtherFaultsNodeInThreeCopies) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const auto model = std::make_shared<const BasinModel>(gocad::read_gocad(model_a5()));
  const auto f1 = static_cast<std::int16_t>(fault_index(*model, "f1"));
  const auto f3 = static_cast<std::int16_t>(fault_index(*model, "f3"));
  const auto unfolded = std::make_shared<const UnfoldedModel>(unfolding::unfold_harmonic(model, {}));
  matching::MatchSettings placement;
  placement.shared = false;
  matching::MatchReport matched;
  mapping::MapReport mapped;
  const GridStack grids = mapping::map_to_3d(
      matching::match_fault_paths(gridding::coons_grids(unfolded, {100, 100}), placement, matched), {}, mapped);
  for (std::size_t h = 0; h + 1 < grids.horizons.size(); ++h) {  // f3 does not reach box_bottom
    SCOPED_TRACE(model->horizons[h].name);
    const HorizonGrid& g = grids.horizons[h];
    const auto across = walls(grids, g, f1), ending = walls(grids, g, f3);
    std::vector<std::size_t> ends;
    for (const auto& [n, to] : ending) {
      ASSERT_LE(to.size(), 2U);  // one chain
      if (to.size() == 1) ends.push_back(n);
    }
    ASSERT_EQ(ends.size(), 2U);
    const bool first_on_border = (g.flags[ends[0]] & kBorder) != 0;
    const std::size_t border_end = first_on_border ? ends[0] : ends[1], junction = first_on_border ? ends[1] : ends[0];
    EXPECT_TRUE(g.flags[border_end] & kBorder);
    EXPECT_FALSE(g.flags[junction] & kBorder);
    ASSERT_EQ(across.count(junction), 1U);
    EXPECT_EQ(across.at(junction).size(), 2U);  // inside f1's chain, not at its end
    const auto i = static_cast<std::uint32_t>(junction % grids.ni), j = static_cast<std::uint32_t>(junction / grids.ni);
    ASSERT_EQ(node_copy_count(grids, g, i, j), 3);
    const std::set<std::int32_t> blocks{copy_block(g, junction, 0), copy_block(g, junction, 1),
                                        copy_block(g, junction, 2)};
    EXPECT_EQ(blocks.size(), 3U);
  }
}

// With the default placement the junction would have to move along f1 with its trace: on modelA5
// it moves by more than 3 km between box_top and h3, which one grid line cannot follow.
TEST(FaultJunction, ModelA5SharedPlacementRefusesTheMovingJunction) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const auto model = std::make_shared<const BasinModel>(gocad::read_gocad(model_a5()));
  const auto unfolded = std::make_shared<const UnfoldedModel>(unfolding::unfold_harmonic(model, {}));
  matching::MatchReport matched;
  const std::string refusal = test::refusal_of([&] {
    return matching::match_fault_paths(gridding::coons_grids(unfolded, {100, 100}), {}, matched);
  });
  EXPECT_NE(refusal.find("horizon box_top: following the shared fault chains folds quad"), std::string::npos)
      << refusal;
}

TEST(FaultJunction, SharedFaultPathsRefuseFaultsThatMeet) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const auto model = std::make_shared<const BasinModel>(gocad::read_gocad(model_a5()));
  unfolding::HarmonicSettings settings;
  settings.shared_fault_paths = true;
  EXPECT_EQ(test::refusal_of([&] { return unfolding::unfold_harmonic(model, settings); }),
            "horizon box_top: fault f3 ends on fault f1: fault_paths: shared does not place faults that meet yet "
            "(use own)");
}

}  // namespace
}  // namespace basinmesh
