// What a pyramid the fault bands put on a column cell's face must not cross.
#include "triangle_obstacles.hpp"

#include <gtest/gtest.h>

namespace basinmesh::assembly {
namespace {

// A unit square base (points 0-3) at z = 0; the pyramid's apex 0.35 above its centre.
VolumeMesh square() {
  VolumeMesh mesh;
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}}) mesh.add_point(p);
  return mesh;
}
constexpr std::array<std::int64_t, 4> kBase{0, 1, 2, 3};
constexpr Vec3 kApex{0.5, 0.5, 0.35};

TEST(TriangleObstacles, AFaultRisingGentlyFromABaseEdgeOverTheApexCrossesIt) {
  VolumeMesh mesh = square();
  mesh.add_point({0.5, 1.0, 0.5});  // 4: the fault rises 0.5 over the square from its edge 0-1
  const TriangleObstacles fault(mesh, {{0, 1, 4}});
  EXPECT_TRUE(fault.crossed_by(kBase, kApex));
  EXPECT_FALSE(fault.crossed_by(kBase, {0.5, 0.5, 0.2}));  // a lower apex stays under it
}

TEST(TriangleObstacles, AFaultLeaningAwayFromTheBaseDoesNotCrossIt) {
  VolumeMesh mesh = square();
  mesh.add_point({0.5, -1.0, 0.5});  // 4: from edge 0-1 away from the square
  const TriangleObstacles fault(mesh, {{0, 1, 4}});
  EXPECT_FALSE(fault.crossed_by(kBase, kApex));
}

TEST(TriangleObstacles, APyramidAddedLaterIsAnObstacleToo) {
  VolumeMesh mesh = square();
  mesh.add_point({5, 5, 0});
  mesh.add_point({6, 5, 0});
  mesh.add_point({5, 6, 0});  // 4-6: far away, only to size the buckets
  TriangleObstacles obstacles(mesh, {{4, 5, 6}});
  EXPECT_FALSE(obstacles.crossed_by(kBase, kApex));
  // A pyramid on the square's side face x = 0 (0, 3, 3 up, 0 up) whose apex reaches over the
  // square's centre: its sides cross the floor pyramid's.
  mesh.add_point({0, 1, 1});
  mesh.add_point({0, 0, 1});        // 7, 8
  mesh.add_point({0.8, 0.5, 0.3});  // 9: the side pyramid's apex
  for (const auto& t : {std::array<std::int64_t, 3>{0, 3, 9}, {3, 7, 9}, {7, 8, 9}, {8, 0, 9}}) obstacles.add(t);
  EXPECT_TRUE(obstacles.crossed_by(kBase, kApex));
}

}  // namespace
}  // namespace basinmesh::assembly
