// adapters.metric's pieces: expressions, the seed's metric and intersections, Hessian recovery (exact
// for quadratics), remeshing in constant metrics, the P1 error measure.
#include "adaptation.hpp"
#include "boundary_mesh.hpp"
#include "expression.hpp"
#include "hessian_recovery.hpp"
#include "horizon_adaptation.hpp"
#include "metric.hpp"
#include "metric_remesh.hpp"
#include "p1_error.hpp"
#include "square_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace basinmesh::adaptation {
namespace {

TEST(Expression, ReadsArithmeticFunctionsAndPrecedence) {
  const Expression f("10*x^3 + y^3 + atan2(0.01, sin(5*y) - 2*x)");
  for (double x : {-0.9, 0.1, 0.7})
    for (double y : {-0.3, 0.5})
      EXPECT_DOUBLE_EQ(f(x, y), 10 * std::pow(x, 3) + std::pow(y, 3) + std::atan2(0.01, std::sin(5 * y) - 2 * x));
  EXPECT_DOUBLE_EQ(Expression("2^3^2")(0, 0), 512);     // right-associative
  EXPECT_DOUBLE_EQ(Expression("-2^2")(0, 0), -4);       // the power binds first
  EXPECT_DOUBLE_EQ(Expression("1 - 2 - 3")(0, 0), -4);  // left-associative
  EXPECT_DOUBLE_EQ(Expression("max(x, y) / min(x, y) + pi*0")(2, 4), 2);
  EXPECT_DOUBLE_EQ(Expression("sqrt(abs(-x)) * exp(log(y))")(9, 5), 15);
}

TEST(Expression, RefusesWhatItCannotReadSayingWhere) {
  const auto message = [](const std::string& text) {
    try {
      (void)Expression(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("x +"), "expression: at character 4 of 'x +': expected a number, x, y, a function or '('");
  EXPECT_EQ(message("sin x"), "expression: at character 5 of 'sin x': expected '(' after sin");
  EXPECT_EQ(message("z * 2"), "expression: at character 1 of 'z * 2': expected x, y, pi or a known function (not 'z')");
  EXPECT_EQ(message("atan2(1)"),
            "expression: at character 8 of 'atan2(1)': expected ',' between the two arguments of atan2");
  EXPECT_EQ(message("(x"), "expression: at character 3 of '(x': expected ')'");
  EXPECT_EQ(message("x y"), "expression: at character 3 of 'x y': expected an operator or the end");
}

double weight(const Metric& m, double x, double y) { return m.a * x * x + 2 * m.b * x * y + m.c * y * y; }

TEST(Metric, TheSeedsMetricOfAHessianWithItsClamps) {
  const MetricBounds bounds{0.01, 1e-3, 1.0};
  // H = R diag(4, -0.5) R^T at 30 degrees: m = (400, 50) on the same axes.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const double hxx = 4 * c * c - 0.5 * s * s, hxy = 4.5 * c * s, hyy = 4 * s * s - 0.5 * c * c;
  const Metric m = hessian_metric(hxx, hxy, hyy, bounds);
  EXPECT_NEAR(weight(m, c, s), 400, 1e-9);
  EXPECT_NEAR(weight(m, -s, c), 50, 1e-9);
  EXPECT_NEAR(weight(m, c, s + 1) - weight(m, c, s) - weight(m, 0, 1), 2 * (m.b * c + m.c * s), 1e-9);
  // A flat function gets h_max, a huge curvature h_min.
  const Metric flat = hessian_metric(0, 0, 0, bounds);
  EXPECT_NEAR(flat.a, 1, 1e-12);
  EXPECT_NEAR(flat.c, 1, 1e-12);
  const Metric sharp = hessian_metric(1e9, 0, 1e9, bounds);
  EXPECT_NEAR(sharp.a, 1e6, 1e-3);
}

TEST(Metric, IntersectionHoldsBothAndIsExactOnSharedAxes) {
  std::mt19937_64 random(2);
  std::uniform_real_distribution<double> u(-1, 1), l(0.1, 100);
  for (int trial = 0; trial < 200; ++trial) {
    const auto make = [&] {
      const double angle = std::numbers::pi * u(random), c = std::cos(angle), s = std::sin(angle), l1 = l(random),
                   l2 = l(random);
      return Metric{l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c};
    };
    const Metric m1 = make(), m2 = make(), m = intersect(m1, m2);
    for (int k = 0; k < 16; ++k) {
      const double angle = std::numbers::pi * k / 16, x = std::cos(angle), y = std::sin(angle);
      EXPECT_GE(weight(m, x, y), std::max(weight(m1, x, y), weight(m2, x, y)) * (1 - 1e-9));
    }
    const Metric same = intersect(m1, m1);
    EXPECT_NEAR(same.a, m1.a, 1e-9 * m1.a);
    EXPECT_NEAR(same.c, m1.c, 1e-9 * m1.c);
  }
  const Metric a{4, 0, 1}, b{1, 0, 9};
  for (const Metric& m : {intersect(a, b), intersect_seed_rule(a, b)}) {
    EXPECT_NEAR(m.a, 4, 1e-12);
    EXPECT_NEAR(m.b, 0, 1e-12);
    EXPECT_NEAR(m.c, 9, 1e-12);
  }
}

TriangleMesh2D square_mesh(int per_side, double lo, double hi) {
  const TriangleMesh2D graph = test::square_graph(per_side, lo, hi);
  delaunay::BoundaryMeshReport report;
  return delaunay::mesh_from_boundary(graph, delaunay::Region::parity, {}, report);
}

TEST(HessianRecovery, IsExactForAQuadraticOnAnUnstructuredMesh) {
  const auto mesh = square_mesh(12, 0, 1);
  std::vector<double> values(mesh.point_count());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto p = mesh.point(i);
    values[i] = 3 * p[0] * p[0] - 2 * p[0] * p[1] + 0.5 * p[1] * p[1] + p[0] - 7;
  }
  for (const auto& h : recover_hessians(mesh, values)) {
    EXPECT_NEAR(h[0], 6, 1e-7);
    EXPECT_NEAR(h[1], -2, 1e-7);
    EXPECT_NEAR(h[2], 1, 1e-7);
  }
}

// Edge lengths in a constant metric, over the mesh.
std::pair<double, double> mean_extent(const TriangleMesh2D& mesh) {
  double x = 0, y = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto a = mesh.point(mesh.triangles[3 * t + k]), b = mesh.point(mesh.triangles[3 * t + (k + 1) % 3]);
      x += std::abs(b[0] - a[0]);
      y += std::abs(b[1] - a[1]);
    }
  return {x / (3.0 * mesh.triangle_count()), y / (3.0 * mesh.triangle_count())};
}

TEST(MetricRemesh, AConstantMetricGivesEdgesOfLengthOneInIt) {
  const auto start = square_mesh(4, 0, 1);
  for (const auto& [hx, hy] : {std::pair{0.05, 0.05}, std::pair{0.1, 0.01}}) {
    std::vector<Metric> metric(start.point_count(), Metric{1 / (hx * hx), 0, 1 / (hy * hy)});
    RemeshReport report;
    const auto mesh = remesh_in_metric(start, metric, report);
    double area = 0, length = 0;
    std::size_t edges = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const auto a = mesh.point(mesh.triangles[3 * t]), b = mesh.point(mesh.triangles[3 * t + 1]),
                 c = mesh.point(mesh.triangles[3 * t + 2]);
      const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      EXPECT_GT(twice, 0);
      area += twice / 2;
      for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
        length += metric[0].length(q[0] - p[0], q[1] - p[1]);
        ++edges;
      }
    }
    EXPECT_NEAR(area, 1, 1e-12);
    const double mean = length / static_cast<double>(edges);
    EXPECT_GT(mean, 0.7) << hx << ' ' << hy;
    EXPECT_LT(mean, 1.3) << hx << ' ' << hy;
    // The boundary is divided into pieces of metric length 1: 1/hx on the horizontal sides, 1/hy on the others.
    EXPECT_NEAR(static_cast<double>(report.boundary_points), 2 / hx + 2 / hy, 4);
    const auto [x, y] = mean_extent(mesh);
    EXPECT_NEAR(x / y, hx / hy, 0.5 * hx / hy);  // stretched as asked
  }
}

TEST(P1Error, IsZeroForALinearFunctionAndTheOffsetForAShiftedOne) {
  const auto mesh = square_mesh(6, -1, 1);
  const Expression linear("3*x - y + 2");
  std::vector<double> values(mesh.point_count()), shifted(mesh.point_count());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = linear(mesh.point(i)[0], mesh.point(i)[1]);
    shifted[i] = values[i] + 0.25;
  }
  EXPECT_NEAR(p1_l2_error(mesh, values, linear, -1, 1, 200), 0, 1e-12);
  EXPECT_NEAR(p1_l2_error(mesh, shifted, linear, -1, 1, 200), 0.25 * 2, 1e-12);  // sqrt(0.25^2 * area 4)
}

TEST(Adaptation, AnLShapedDomainWithACircularFrontKeepsItsShape) {
  // A non-convex domain, its six corners kept, and a front of width 0.02 along a circle: every pass
  // gives a valid mesh of the same area, finer along the front than away from it.
  TriangleMesh2D graph;
  const double corners[6][2] = {{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}};
  for (int k = 0; k < 6; ++k) {
    graph.points.insert(graph.points.end(), {corners[k][0], corners[k][1]});
    graph.segments.insert(graph.segments.end(), {k, (k + 1) % 6});
    graph.segment_labels.push_back(k + 1);
  }
  delaunay::BoundaryMeshReport boundary;
  const auto start = delaunay::mesh_from_boundary(graph, delaunay::Region::parity, {}, boundary);
  AdaptSettings settings;
  settings.functions = {"tanh(50 * (x^2 + y^2 - 0.25))", "0.1 * x"};  // two fields: intersected
  settings.bounds = {0.01, 1e-3, 0.5, 2};
  for (const auto rule : {Intersection::reduction, Intersection::seed_rule}) {
    settings.intersection = rule;
    std::vector<AdaptPass> passes;
    const auto mesh = adapt(start, settings, passes);
    ASSERT_EQ(passes.size(), 4U);
    ASSERT_EQ(mesh.point_data.size(), 2U);
    EXPECT_EQ(mesh.point_data[0].name, "f1");
    double area = 0, near_front = 0, far = 0;
    std::size_t near_count = 0, far_count = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const auto a = mesh.point(mesh.triangles[3 * t]), b = mesh.point(mesh.triangles[3 * t + 1]),
                 c = mesh.point(mesh.triangles[3 * t + 2]);
      const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      ASSERT_GT(twice, 0);
      area += twice / 2;
      const double r = std::hypot((a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3);
      (std::abs(r - 0.5) < 0.02 ? near_front : far) += twice / 2;
      (std::abs(r - 0.5) < 0.02 ? near_count : far_count) += 1;
    }
    EXPECT_NEAR(area, 3, 1e-12);
    // Triangles on the front are much smaller than the others.
    EXPECT_LT(near_front / static_cast<double>(near_count), 0.05 * far / static_cast<double>(far_count));
    for (int k = 0; k < 6; ++k) {  // the corners are still points of the mesh
      bool found = false;
      for (std::size_t i = 0; i < mesh.point_count() && !found; ++i)
        found = mesh.point(i)[0] == corners[k][0] && mesh.point(i)[1] == corners[k][1];
      EXPECT_TRUE(found) << k;
    }
  }
}

TEST(HorizonAdaptation, ACurvedHorizonKeepsItsHeightsWithFewerTriangles) {
  // A 101 x 101 grid on z = 50 sin(x / 300) cos(y / 200) over 2 km x 2 km, like a surface grid's
  // horizon: adapted to within about a metre, with far fewer triangles, every node still close.
  Surface horizon;
  horizon.name = "dome";
  std::vector<OpenMesh::VertexHandle> v;
  for (int j = 0; j <= 100; ++j)
    for (int i = 0; i <= 100; ++i) {
      const double x = 20.0 * i, y = 20.0 * j;
      v.push_back(horizon.mesh.add_vertex({x, y, 50 * std::sin(x / 300) * std::cos(y / 200)}));
    }
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      horizon.mesh.add_face(v[101 * j + i], v[101 * j + i + 1], v[101 * (j + 1) + i + 1]);
      horizon.mesh.add_face(v[101 * j + i], v[101 * (j + 1) + i + 1], v[101 * (j + 1) + i]);
    }
  AdaptSettings settings;
  settings.bounds = {1.0, 5.0, 500.0, 0};
  settings.passes = 2;
  HorizonAdaptReport report;
  adapt_horizon(horizon, settings, report);
  EXPECT_EQ(report.triangles_before, 20000U);
  EXPECT_LT(report.triangles_after, 8000U);
  EXPECT_LT(report.max_vertical_error, 2.0);
  EXPECT_EQ(horizon.mesh.n_faces(), report.triangles_after);
  EXPECT_EQ(horizon.face_part.size(), horizon.mesh.n_faces());
  double area = 0;
  for (const auto f : horizon.mesh.faces()) {
    auto it = horizon.mesh.cfv_iter(f);
    const auto a = horizon.mesh.point(*it++), b = horizon.mesh.point(*it++), c = horizon.mesh.point(*it);
    const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_GT(twice, 0);
    area += twice / 2;
  }
  EXPECT_NEAR(area, 2000.0 * 2000.0, 1e-6);
  for (const auto w : horizon.mesh.vertices()) {  // every new point lies on the surface's own triangles
    const auto p = horizon.mesh.point(w);
    EXPECT_NEAR(p[2], 50 * std::sin(p[0] / 300) * std::cos(p[1] / 200), 0.5);
  }
}

TEST(Adaptation, RefusesAStartWithoutTrianglesOrFunctions) {
  std::vector<AdaptPass> passes;
  AdaptSettings settings;
  EXPECT_THROW((void)adapt(square_mesh(4, 0, 1), settings, passes), std::invalid_argument);
  settings.functions = {"x^2"};
  EXPECT_THROW((void)adapt(TriangleMesh2D{}, settings, passes), std::invalid_argument);
}

}  // namespace
}  // namespace basinmesh::adaptation
