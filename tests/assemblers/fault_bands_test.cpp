// band_surface's steps on hand-made input: the diagonal that cuts a quad only bands meet, and the
// points of a fault's trace between two of its points.
#include "fault_bands.hpp"
#include "fault_surface.hpp"

#include <gtest/gtest.h>

namespace basinmesh::assembly {
namespace {

TEST(FaultBandsSteps, FullerDiagonalAvoidsTheSliver) {
  // A square: both diagonals give two equal triangles; the first is taken.
  EXPECT_EQ(fuller_diagonal({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}), 1);
  // Corner 2 pulled in (a reflex corner in plan, whatever its height): only the diagonal through it
  // keeps both triangles the right way up.
  EXPECT_EQ(fuller_diagonal({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.3, 0.3, 5}, Vec3{0, 1, 0}}), 1);
  EXPECT_EQ(fuller_diagonal({Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0.7, 0.3, -5}}), 2);
  // A convex quad: 0-2 gives areas 20 and 10, 1-3 gives 8 and 22; the same quad listed from its
  // second corner.
  EXPECT_EQ(fuller_diagonal({Vec3{0, 0, 0}, Vec3{4, 0, 0}, Vec3{5, 5, 0}, Vec3{0, 2, 0}}), 1);
  EXPECT_EQ(fuller_diagonal({Vec3{4, 0, 0}, Vec3{5, 5, 0}, Vec3{0, 2, 0}, Vec3{0, 0, 0}}), 2);
}

TEST(FaultBandsSteps, TraceBetweenTwoPointsOfOneTrace) {
  FaultSurface faults;
  faults.traces = {{10, 11, 12, 13}, {20, 21}};
  for (std::size_t t = 0; t < faults.traces.size(); ++t)
    for (std::size_t k = 0; k < faults.traces[t].size(); ++k) faults.trace_position[faults.traces[t][k]] = {t, k};
  EXPECT_EQ(trace_between(faults, 10, 13), (std::vector<std::int64_t>{11, 12}));
  EXPECT_EQ(trace_between(faults, 13, 10), (std::vector<std::int64_t>{12, 11}));
  EXPECT_EQ(trace_between(faults, 11, 12), std::vector<std::int64_t>{});
  EXPECT_FALSE(trace_between(faults, 10, 21).has_value());  // two traces
  EXPECT_FALSE(trace_between(faults, 10, 99).has_value());  // not on a trace
}

}  // namespace
}  // namespace basinmesh::assembly
