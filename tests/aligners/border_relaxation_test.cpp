// aligners.relaxation on two hand-made horizons of one square box, 100 m apart: the top maps its
// unfolded plane straight down, the bottom stretched along each side, so the border columns lean
// up to 45 degrees. Relaxed, the border columns stand vertical, every node stays on its own
// border and in its order, and corners, fault nodes and interior nodes do not move.
#include "border_relaxation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace basinmesh::alignment {
namespace {

constexpr double kSide = 1000;    // m
constexpr double kStretch = 0.4;  // the bottom's border nodes sit up to kStretch * kSide / 4 off the top's

// The bottom's plan position of (u, v): each coordinate pushed along by a parabola that vanishes at
// the corners, so that every side maps onto itself, not onto the top's spacing.
Vec2 stretched(double u, double v) {
  return {u + kStretch * u * (kSide - u) / kSide, v + kStretch * v * (kSide - v) / kSide};
}

// The unit square as an m x m triangulated plane, its border counter-clockwise from the SW corner.
UnfoldedHorizon unfolded(bool bottom, std::uint32_t m) {
  UnfoldedHorizon h;
  const double step = kSide / m;
  for (std::uint32_t j = 0; j <= m; ++j)
    for (std::uint32_t i = 0; i <= m; ++i) {
      const double u = i * step, v = j * step;
      h.uv.push_back({u, v});
      const Vec2 p = bottom ? stretched(u, v) : Vec2{u, v};
      h.xyz.push_back({p[0], p[1], bottom ? -100.0 : 0.0});
    }
  auto at = [m](std::uint32_t i, std::uint32_t j) { return j * (m + 1) + i; };
  for (std::uint32_t j = 0; j < m; ++j)
    for (std::uint32_t i = 0; i < m; ++i) {
      h.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      h.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  h.triangle_xyz = h.triangles;
  h.triangle_block.assign(h.triangles.size(), 0);
  h.border.closed = true;
  for (std::uint32_t i = 0; i < m; ++i) h.border.points.push_back(h.uv[at(i, 0)]);
  for (std::uint32_t j = 0; j < m; ++j) h.border.points.push_back(h.uv[at(m, j)]);
  for (std::uint32_t i = m; i > 0; --i) h.border.points.push_back(h.uv[at(i, m)]);
  for (std::uint32_t j = m; j > 0; --j) h.border.points.push_back(h.uv[at(0, j)]);
  h.border_corners = {0, m, 2 * m, 3 * m};
  return h;
}

// n x n grid nodes on both horizons, at the same unfolded positions.
GridStack leaning_box(std::uint32_t n) {
  auto unfolded_model = std::make_shared<UnfoldedModel>();
  unfolded_model->horizons = {unfolded(false, 64), unfolded(true, 64)};
  GridStack grids;
  grids.ni = grids.nj = n;
  grids.unfolded = unfolded_model;
  for (int h = 0; h < 2; ++h) {
    HorizonGrid g;
    for (std::uint32_t j = 0; j < n; ++j)
      for (std::uint32_t i = 0; i < n; ++i) {
        const double u = kSide * i / (n - 1), v = kSide * j / (n - 1);
        g.uv.push_back({u, v});
        const Vec2 p = h == 1 ? stretched(u, v) : Vec2{u, v};
        g.xyz.push_back({p[0], p[1], h == 1 ? -100.0 : 0.0});
        const bool border = i == 0 || j == 0 || i + 1 == n || j + 1 == n;
        const bool corner = (i == 0 || i + 1 == n) && (j == 0 || j + 1 == n);
        g.flags.push_back(static_cast<std::uint8_t>((border ? kBorder : 0) | (corner ? kCorner : 0)));
      }
    g.edge_fault.assign(g.uv.size(), {-1, -1, -1, -1});
    g.block.assign(g.uv.size(), 0);
    grids.horizons.push_back(std::move(g));
  }
  return grids;
}

double plan_gap(const GridStack& grids, std::size_t node) {
  const Vec3& a = grids.horizons[0].xyz[node];
  const Vec3& b = grids.horizons[1].xyz[node];
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

// Whether a point of the plane lies on the box's border.
bool on_border(const Vec3& p) {
  constexpr double kTol = 1e-6;
  return std::abs(p[0]) < kTol || std::abs(p[1]) < kTol || std::abs(p[0] - kSide) < kTol ||
         std::abs(p[1] - kSide) < kTol;
}

TEST(BorderRelaxation, StandsTheBorderColumnsUpright) {
  for (const StepRule rule : {StepRule::constant, StepRule::dichotomy}) {
    const GridStack grids = leaning_box(21);
    AlignSettings settings;
    settings.rule = rule;
    AlignReport report;
    const GridStack out = align_borders(grids, settings, report);
    SCOPED_TRACE(rule == StepRule::constant ? "constant" : "dichotomy");
    // Before: the side's midpoint leans kStretch * kSide / 4 = 100 m over a 100 m layer.
    EXPECT_NEAR(report.tilt_before_max, 45.0, 0.01);
    EXPECT_LT(report.tilt_after_max, 0.5);
    EXPECT_LT(report.tilt_after_mean, 0.1);
    EXPECT_LT(report.iterations, settings.max_iterations);
    EXPECT_LT(report.largest_move, settings.tolerance * kSide / 20);
    for (std::uint32_t j = 0; j < grids.nj; ++j)
      for (std::uint32_t i = 0; i < grids.ni; ++i) {
        const std::size_t n = grids.node(i, j);
        const bool border = grids.horizons[0].flags[n] & kBorder;
        if (!border) {  // the smoother's, not the aligner's
          for (int h = 0; h < 2; ++h) EXPECT_EQ(out.horizons[h].xyz[n], grids.horizons[h].xyz[n]);
          continue;
        }
        EXPECT_LT(plan_gap(out, n), 2.0) << "node " << i << "," << j;
        for (int h = 0; h < 2; ++h) EXPECT_TRUE(on_border(out.horizons[h].xyz[n])) << "node " << i << "," << j;
      }
    // Along the south side the nodes keep their order on both horizons.
    for (int h = 0; h < 2; ++h)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i)
        EXPECT_LT(out.horizons[h].xyz[grids.node(i, 0)][0], out.horizons[h].xyz[grids.node(i + 1, 0)][0]);
  }
}

TEST(BorderRelaxation, KeepsCornersAndFaultNodesWithTheirNeighbours) {
  GridStack grids = leaning_box(21);
  const std::size_t fault = grids.node(10, 0);  // a fault meets the south side mid-way on the top
  grids.horizons[0].flags[fault] |= kFaultPath;
  AlignReport report;
  const GridStack out = align_borders(grids, AlignSettings{}, report);
  for (const std::size_t n : {grids.node(9, 0), fault, grids.node(11, 0), grids.node(0, 0), grids.node(20, 0),
                              grids.node(20, 20), grids.node(0, 20)})
    for (int h = 0; h < 2; ++h) EXPECT_EQ(out.horizons[h].xyz[n], grids.horizons[h].xyz[n]);
  EXPECT_LT(plan_gap(out, grids.node(5, 0)), 2.0);  // the others still align
  EXPECT_NEAR(report.tilt_after_max, 45.0, 0.01);   // the fault column keeps its lean
}

TEST(BorderRelaxation, AnAlignedStackDoesNotMove) {
  GridStack grids = leaning_box(11);
  grids.horizons[1].xyz = grids.horizons[0].xyz;
  for (auto& p : grids.horizons[1].xyz) p[2] = -100;
  auto unfolded_model = std::make_shared<UnfoldedModel>();
  unfolded_model->horizons = {unfolded(false, 16), unfolded(false, 16)};
  for (auto& p : unfolded_model->horizons[1].xyz) p[2] = -100;
  grids.unfolded = unfolded_model;
  AlignReport report;
  const GridStack out = align_borders(grids, AlignSettings{}, report);
  EXPECT_EQ(report.iterations, 1);
  EXPECT_LT(report.tilt_before_max, 1e-9);
  for (int h = 0; h < 2; ++h)
    for (std::size_t n = 0; n < grids.nodes_per_horizon(); ++n) EXPECT_NEAR(plan_gap(out, n), 0.0, 1e-6);
}

}  // namespace
}  // namespace basinmesh::alignment
