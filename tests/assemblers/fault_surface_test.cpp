// rebuild_faults' steps on hand-made input: which fault ends on which, two chains zipped along the
// strike, and triangles split in fans on the edges a junction line's points cut.
#include "fault_surface.hpp"

#include <gtest/gtest.h>

namespace basinmesh::assembly {
namespace {

Lip lip(std::vector<std::size_t> nodes) {
  Lip l;
  l.nodes = std::move(nodes);
  return l;
}

TEST(FaultSurfaceSteps, FaultHostsAreTheFaultsALipEndsOn) {
  // Two horizons: fault 0 runs along nodes 10..14; fault 1 ends on it at node 12 on both, from
  // node 2 (the box side) on the first and from 7 (a tip inside) on the second; fault 2 meets
  // no other.
  FaultLips lips(3, std::vector<Lip>(2));
  lips[0] = {lip({10, 11, 12, 13, 14}), lip({10, 11, 12, 13, 14})};
  lips[1] = {lip({2, 7, 12}), lip({7, 12})};
  lips[2] = {lip({30, 31}), Lip{}};
  const auto host = fault_hosts(lips);
  ASSERT_EQ(host.size(), 3U);
  EXPECT_EQ(host[0], (std::array<std::int32_t, 2>{-1, -1}));
  EXPECT_EQ(host[1], (std::array<std::int32_t, 2>{-1, 0}));
  EXPECT_EQ(host[2], (std::array<std::int32_t, 2>{-1, -1}));
}

TEST(FaultSurfaceSteps, ZipByStrikeTakesTheNearerPointNext) {
  const std::vector<double> p{0, 1, 2, 3}, q{0, 0.5, 2.5, 3};
  const auto triangles = zip_by_strike(p, q, 0, 3, 0, 3);
  // One triangle per edge of either chain, each with an edge of one chain and a point of the other.
  ASSERT_EQ(triangles.size(), 6U);
  const std::vector<std::array<std::int32_t, 3>> expected{{0, -2, -1}, {0, 1, -2}, {1, 2, -2},
                                                          {2, -3, -2}, {2, 3, -3}, {3, -4, -3}};
  EXPECT_EQ(triangles, expected);
  // A strip zipped from the middle on: the first edges stay out.
  const auto tail = zip_by_strike(p, q, 2, 3, 2, 3);
  EXPECT_EQ(tail, (std::vector<std::array<std::int32_t, 3>>{{2, 3, -3}, {3, -4, -3}}));
  // A chain of one point: a fan.
  const auto fan = zip_by_strike({5}, q, 0, 0, 0, 3);
  EXPECT_EQ(fan, (std::vector<std::array<std::int32_t, 3>>{{0, -2, -1}, {0, -3, -2}, {0, -4, -3}}));
}

TEST(FaultSurfaceSteps, SplitOnEdgesFansThroughThePointsInOrder) {
  const std::vector<FaultSurface::Triangle> triangles{
      {{1, 2, 3}, {0, -1}, 7}, {{2, 1, 4}, {1, -1}, 7}, {{3, 4, 5}, {2, -1}, 8}};
  // Edge (1, 2) holds points 10 then 11 from 1.
  const std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::int64_t>> points{{{1, 2}, {10, 11}}};
  const auto split = split_on_edges(triangles, points);
  ASSERT_EQ(split.size(), 7U);
  const std::vector<std::array<std::int64_t, 3>> corners{{1, 10, 3},  {10, 11, 3}, {11, 2, 3}, {2, 11, 4},
                                                         {11, 10, 4}, {10, 1, 4},  {3, 4, 5}};
  for (std::size_t t = 0; t < split.size(); ++t) {
    EXPECT_EQ(split[t].corners, corners[t]) << t;
    EXPECT_EQ(split[t].tag, t < 6 ? 7 : 8);
    EXPECT_EQ(split[t].layers[0], t < 3 ? 0 : t < 6 ? 1 : 2);
  }
}

}  // namespace
}  // namespace basinmesh::assembly
