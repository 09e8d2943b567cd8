// The parsers and the triangulation on small grids written in the test, where
// every node, triangle and orientation can be checked by hand.
#include "grid_test_support.hpp"

#include <basinmesh/data/polyline_set.hpp>

#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

// ------------------------------------------------------------------------------------------- helpers

SurfaceGrid small_grid(std::int64_t nx, std::int64_t ny, std::vector<double> values) {
  SurfaceGrid g;
  g.name = "small";
  g.nx = nx;
  g.ny = ny;
  g.xori = 1000;
  g.yori = 2000;
  g.xinc = 10;
  g.yinc = 20;
  g.values = std::move(values);
  return g;
}

double signed_area(const TriMesh& mesh, TriMesh::FaceHandle f) {
  std::vector<OpenMesh::Vec3d> p;
  for (auto v : mesh.fv_range(f)) p.push_back(mesh.point(v));
  return 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
}

std::vector<int> face_vertices(const TriMesh& mesh, int face) {
  std::vector<int> ids;
  for (auto v : mesh.fv_range(mesh.face_handle(face))) ids.push_back(v.idx());
  // Start at the smallest id so the order (not the rotation) is compared.
  while (ids[0] != std::min({ids[0], ids[1], ids[2]})) std::rotate(ids.begin(), ids.begin() + 1, ids.end());
  return ids;
}

// Big-endian Fortran records as RMS writes them, built here independently of the reader.
std::string record(const std::vector<std::uint32_t>& words) {
  std::string out;
  auto put = [&out](std::uint32_t w) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((w >> shift) & 0xffU));
  };
  put(static_cast<std::uint32_t>(4 * words.size()));
  for (auto w : words) put(w);
  put(static_cast<std::uint32_t>(4 * words.size()));
  return out;
}
std::uint32_t f32(double v) { return std::bit_cast<std::uint32_t>(static_cast<float>(v)); }
std::uint32_t i32(std::int32_t v) { return std::bit_cast<std::uint32_t>(v); }

std::string irap_binary(const SurfaceGrid& g) {
  std::string out = record({i32(-996), i32(static_cast<std::int32_t>(g.ny)), f32(g.xori),
                            f32(g.xori + static_cast<double>(g.nx - 1) * g.xinc), f32(g.yori),
                            f32(g.yori + static_cast<double>(g.ny - 1) * g.yinc), f32(g.xinc), f32(g.yinc)});
  out += record({i32(static_cast<std::int32_t>(g.nx)), f32(g.rotation), f32(g.xori), f32(g.yori)});
  out += record({0, 0, 0, 0, 0, 0, 0});
  for (std::int64_t j = 0; j < g.ny; ++j) {
    std::vector<std::uint32_t> row;
    for (std::int64_t i = 0; i < g.nx; ++i) {
      const double v = g.values[static_cast<std::size_t>(j * g.nx + i)];
      row.push_back(f32(std::isnan(v) ? 1e30 : v));
    }
    out += record(row);
  }
  return out;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The halfedge structure is sound: OpenMesh's own checker, plus each halfedge's next starting where it ends.
void expect_sound(const TriMesh& mesh, const std::string& where) {
  std::ostringstream report;
  OpenMesh::Utils::MeshCheckerT<TriMesh> checker(mesh);
  EXPECT_TRUE(checker.check(OpenMesh::Utils::MeshCheckerT<TriMesh>::CHECK_ALL, report)) << where << report.str();
  for (auto h : mesh.halfedges()) {
    ASSERT_EQ(mesh.to_vertex_handle(h), mesh.from_vertex_handle(mesh.next_halfedge_handle(h))) << where;
    ASSERT_EQ(mesh.face_handle(h), mesh.face_handle(mesh.next_halfedge_handle(h))) << where;
  }
}

std::size_t boundary_loops(const TriMesh& mesh) {
  std::set<int> seen;
  std::size_t loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen.count(h.idx())) continue;
    ++loops;
    for (auto g = h; seen.insert(g.idx()).second; g = mesh.next_halfedge_handle(g)) {
    }
  }
  return loops;
}

// The same triangles through OpenMesh's add_face, for comparison.
std::vector<std::vector<int>> faces_by_add_face(const TriMesh& built) {
  TriMesh mesh;
  for (auto v : built.vertices()) mesh.add_vertex(built.point(v));
  std::vector<std::vector<int>> faces;
  for (auto f : built.faces()) {
    std::vector<TriMesh::VertexHandle> vs;
    for (auto v : built.fv_range(f)) vs.push_back(v);
    const auto added = mesh.add_face(vs);
    EXPECT_TRUE(added.is_valid()) << "add_face refused face " << f.idx();
    std::vector<int> ids;
    for (auto v : mesh.fv_range(added)) ids.push_back(v.idx());
    faces.push_back(ids);
  }
  return faces;
}

// ------------------------------------------------------------------------------------------- triangulation

TEST(Triangulation, FullCellsGiveTwoTrianglesOnTheDiagonalFromIJToIPlus1JPlus1) {
  // 3 x 2 nodes: vertices 0 1 2 on j = 0, 3 4 5 on j = 1.
  const auto model = triangulate_grid(small_grid(3, 2, {1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(model.horizons.size(), 1U);
  const auto& s = model.horizons[0];
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.role, SurfaceRole::horizon);
  ASSERT_EQ(s.mesh.n_vertices(), 6U);
  ASSERT_EQ(s.mesh.n_faces(), 4U);
  EXPECT_EQ(face_vertices(s.mesh, 0), (std::vector<int>{0, 1, 4}));
  EXPECT_EQ(face_vertices(s.mesh, 1), (std::vector<int>{0, 4, 3}));
  EXPECT_EQ(face_vertices(s.mesh, 2), (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(face_vertices(s.mesh, 3), (std::vector<int>{1, 5, 4}));
  for (auto f : s.mesh.faces()) EXPECT_DOUBLE_EQ(signed_area(s.mesh, f), 100.0);  // 10 x 20 / 2, counterclockwise
  EXPECT_EQ(s.mesh.point(s.mesh.vertex_handle(4)), OpenMesh::Vec3d(1010, 2020, -5));
  EXPECT_EQ(s.face_part, std::vector<std::int32_t>(4, 0));
  ASSERT_EQ(s.edge_tag.size(), s.mesh.n_edges());
  for (const auto& tag : s.edge_tag) EXPECT_FALSE(tag.tagged());
  EXPECT_TRUE(model.crs.z_was_depth);
}

TEST(Triangulation, ACellWithThreeDefinedNodesGivesOneTriangle) {
  // Each corner missing in turn: the triangle is the other three, counterclockwise.
  for (int missing = 0; missing < 4; ++missing) {
    std::vector<double> v{1, 2, 3, 4};  // nodes (0,0) (1,0) (0,1) (1,1)
    v[static_cast<std::size_t>(missing)] = kNaN;
    const auto model = triangulate_grid(small_grid(2, 2, v));
    const auto& mesh = model.horizons[0].mesh;
    ASSERT_EQ(mesh.n_vertices(), 3U) << missing;
    ASSERT_EQ(mesh.n_faces(), 1U) << missing;
    EXPECT_DOUBLE_EQ(signed_area(mesh, mesh.face_handle(0)), 100.0) << missing;
  }
  // Two defined nodes: nothing.
  EXPECT_EQ(triangulate_grid(small_grid(2, 2, {1, kNaN, kNaN, 4})).horizons[0].mesh.n_faces(), 0U);
}

TEST(Triangulation, MirroredAndRotatedGridsStayCounterclockwise) {
  auto g = small_grid(3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  for (double xinc : {10.0, -10.0})
    for (double yinc : {20.0, -20.0})
      for (double rotation : {0.0, 30.0, 140.0, -75.0}) {
        g.xinc = xinc;
        g.yinc = yinc;
        g.rotation = rotation;
        const auto model = triangulate_grid(g);
        const auto& mesh = model.horizons[0].mesh;
        ASSERT_EQ(mesh.n_faces(), 8U);
        for (auto f : mesh.faces())
          EXPECT_NEAR(signed_area(mesh, f), 100.0, 1e-9) << xinc << " " << yinc << " " << rotation;
      }
}

TEST(Triangulation, RotationIsAnticlockwiseAboutTheOrigin) {
  auto g = small_grid(2, 2, {1, 2, 3, 4});
  g.rotation = 90;
  auto p = g.position(1, 0);  // +i points to +y after a quarter turn anticlockwise
  EXPECT_NEAR(p[0], 1000.0, 1e-9);
  EXPECT_NEAR(p[1], 2010.0, 1e-9);
  p = g.position(0, 1);  // +j points to -x
  EXPECT_NEAR(p[0], 980.0, 1e-9);
  EXPECT_NEAR(p[1], 2000.0, 1e-9);
  g.rotation = 30;
  p = g.position(1, 1);
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  EXPECT_NEAR(p[0], 1000 + 10 * c - 20 * s, 1e-9);
  EXPECT_NEAR(p[1], 2000 + 10 * s + 20 * c, 1e-9);
}

TEST(Triangulation, ZSenseElevationKeepsZ) {
  const auto model = triangulate_grid(small_grid(2, 2, {1, 2, 3, 4}), ZSense::elevation);
  EXPECT_FALSE(model.crs.z_was_depth);
  EXPECT_EQ(model.horizons[0].mesh.point(model.horizons[0].mesh.vertex_handle(3))[2], 4.0);
}

// Random masks: OpenMesh takes every triangle (non-manifold vertices where two
// fans touch included), and the counts match a count made here from the mask.
TEST(Triangulation, RandomMasksTriangulateCompletely) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 3000; ++round) {
    const std::int64_t nx = 2 + round % 13, ny = 2 + (round / 13) % 11;
    const double p = 0.2 + 0.1 * (round % 8);
    std::bernoulli_distribution defined(p);
    std::vector<double> v(static_cast<std::size_t>(nx * ny));
    std::size_t vertices = 0;
    for (auto& x : v) {
      x = defined(rng) ? 1.0 : kNaN;
      vertices += std::isnan(x) ? 0 : 1;
    }
    std::size_t triangles = 0;
    auto at = [&](std::int64_t i, std::int64_t j) { return !std::isnan(v[static_cast<std::size_t>(j * nx + i)]); };
    for (std::int64_t j = 0; j + 1 < ny; ++j)
      for (std::int64_t i = 0; i + 1 < nx; ++i) {
        const int n = at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1);
        triangles += n == 4 ? 2 : n == 3 ? 1 : 0;
      }
    auto g = small_grid(nx, ny, v);
    g.rotation = 17.0 * round;
    BasinModel model;
    ASSERT_NO_THROW(model = triangulate_grid(g)) << "round " << round;
    const auto& mesh = model.horizons[0].mesh;
    ASSERT_EQ(mesh.n_vertices(), vertices) << "round " << round;
    ASSERT_EQ(mesh.n_faces(), triangles) << "round " << round;
    for (auto f : mesh.faces()) ASSERT_NEAR(signed_area(mesh, f), 100.0, 1e-6) << "round " << round;
    expect_sound(mesh, "round " + std::to_string(round));
    // The same faces, in the same order and orientation, as OpenMesh's add_face makes of them.
    const auto reference = faces_by_add_face(mesh);
    for (auto f : mesh.faces()) {
      std::vector<int> ids;
      for (auto vh : mesh.fv_range(f)) ids.push_back(vh.idx());
      auto rotated = reference[static_cast<std::size_t>(f.idx())];
      while (rotated[0] != ids[0]) std::rotate(rotated.begin(), rotated.begin() + 1, rotated.end());
      ASSERT_EQ(ids, rotated) << "round " << round << " face " << f.idx();
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(Triangulation, FansTouchingAtAVertexShareOneBoundaryLoopAndHolesHaveTheirOwn) {
  // Two triangles touching only at the centre node of a 3 x 3 grid (a bowtie): one border through it twice.
  for (double yinc : {20.0, -20.0}) {
    auto g = small_grid(3, 3, {1, 1, kNaN, kNaN, 1, kNaN, kNaN, 1, 1});
    g.yinc = yinc;
    const auto model = triangulate_grid(g);
    const auto& mesh = model.horizons[0].mesh;
    ASSERT_EQ(mesh.n_faces(), 2U);
    expect_sound(mesh, "bowtie");
    EXPECT_EQ(boundary_loops(mesh), 1U) << yinc;
    std::size_t length = 0;
    for (auto h : mesh.halfedges()) length += mesh.is_boundary(h) ? 1 : 0;
    EXPECT_EQ(length, 6U);
  }
  // A 5 x 5 grid without its centre node: the four cells around it keep one triangle each; an outer
  // border and the hole's.
  std::vector<double> v(25, 1.0);
  v[12] = kNaN;
  const auto holed = triangulate_grid(small_grid(5, 5, v));
  expect_sound(holed.horizons[0].mesh, "hole");
  EXPECT_EQ(holed.horizons[0].mesh.n_faces(), 32U - 4U);
  EXPECT_EQ(boundary_loops(holed.horizons[0].mesh), 2U);
}

// ------------------------------------------------------------------------------------------- IRAP

TEST(IrapBinary, ReadsWhatTheTestWrites) {
  auto g = small_grid(4, 3, {1500, 1501, 1502, 1503, 1510, kNaN, 1512, 1513, 1520, 1521, 1522, 1523});
  g.rotation = 30;
  const auto bytes = irap_binary(g);
  const auto read = parse_irap_binary(bytes, "dir/small.gri");
  EXPECT_EQ(read.name, "small");
  EXPECT_EQ(read.nx, 4);
  EXPECT_EQ(read.ny, 3);
  EXPECT_EQ(read.xori, 1000);
  EXPECT_EQ(read.yori, 2000);
  EXPECT_EQ(read.xinc, 10);
  EXPECT_EQ(read.yinc, 20);
  EXPECT_EQ(read.rotation, 30);
  ASSERT_EQ(read.values.size(), 12U);
  for (std::size_t n = 0; n < 12; ++n) {
    if (n == 5)
      EXPECT_TRUE(std::isnan(read.values[n]));
    else
      EXPECT_EQ(read.values[n], g.values[n]) << n;
  }
  EXPECT_EQ(read.defined_count(), 11U);
  EXPECT_EQ(identify_irap_binary("x", bytes), Identification::yes);
  EXPECT_EQ(identify_irap_binary("x", bytes.substr(0, 7)), Identification::no);
  EXPECT_EQ(identify_irap_binary("x", "-996 3 10 10\n"), Identification::no);
}

TEST(IrapBinary, AcceptsRecordsOfAnyLengthAndBothUndefinedMarkers) {
  auto g = small_grid(4, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
  std::string bytes = irap_binary(g).substr(0, 100);  // the header
  bytes += record({f32(1), f32(9999900.0), f32(3), f32(4), f32(5)});
  bytes += record({f32(6), f32(7)});
  bytes += record({f32(8), f32(9), f32(10), f32(11), f32(1e30)});
  const auto read = parse_irap_binary(bytes, "x.gri");
  EXPECT_EQ(read.defined_count(), 10U);
  EXPECT_TRUE(std::isnan(read.values[1]));
  EXPECT_TRUE(std::isnan(read.values[11]));
  EXPECT_EQ(read.values[10], 11.0);
}

TEST(IrapAscii, ReadsFreeFormatValues) {
  const std::string text =
      "-996 3 10.000000 20.000000\n"
      "1000.000000 1030.000000 2000.000000 2040.000000\n"
      "4 30.000000 1000.000000 2000.000000\n"
      "0 0 0 0 0 0 0\n"
      " 1500.0 1501.0 1502.0 1503.0 1510.0 9999900.0\n"
      " 1512.0 1513.0\n 1520.0 1521.0 1522.0\n 1523.0\n";
  const auto g = parse_irap_ascii(text, "small.fgr");
  EXPECT_EQ(g.nx, 4);
  EXPECT_EQ(g.ny, 3);
  EXPECT_EQ(g.xinc, 10);
  EXPECT_EQ(g.yinc, 20);
  EXPECT_EQ(g.rotation, 30);
  EXPECT_EQ(g.defined_count(), 11U);
  EXPECT_EQ(g.values[11], 1523.0);
  EXPECT_EQ(identify_irap_ascii("x", text), Identification::yes);
  EXPECT_EQ(identify_irap_ascii("x", "  \n-996 3"), Identification::yes);
  EXPECT_EQ(identify_irap_ascii("x", "-9960 3"), Identification::no);
  EXPECT_EQ(identify_irap_ascii("x", "GOCAD TSurf 1\n"), Identification::no);
}

// ------------------------------------------------------------------------------------------- ZMAP+

TEST(Zmap, ValuesRunColumnByColumnFromYmaxDown) {
  const std::string text =
      "! comment\n"
      "@small HEADER, GRID, 3\n"
      "     15, -99999.0000, , 4, 1\n"
      "      3, 2, 1000.0, 1010.0, 2000.0, 2040.0,\n"  // a trailing comma, as some writers leave
      "      0.0, 0.0, 0.0\n"
      "@\n"
      "+ Grid data starts after this line\n"
      " 1500.0 1501.0 -99999.0000\n"
      " 1510.0 1511.0 1512.0\n";
  const auto g = parse_zmap(text, "dir/file.zmap");
  EXPECT_EQ(g.name, "small");
  EXPECT_EQ(g.nx, 2);  // ncol
  EXPECT_EQ(g.ny, 3);  // nrow
  EXPECT_EQ(g.xinc, 10);
  EXPECT_EQ(g.yinc, 20);
  EXPECT_EQ(g.rotation, 0);
  // Column x = 1000 from y = 2040 down: 1500, 1501, null; column x = 1010: 1510, 1511, 1512.
  EXPECT_EQ(g.values[g.index(0, 2)], 1500.0);
  EXPECT_EQ(g.values[g.index(0, 1)], 1501.0);
  EXPECT_TRUE(std::isnan(g.values[g.index(0, 0)]));
  EXPECT_EQ(g.values[g.index(1, 2)], 1510.0);
  EXPECT_EQ(g.values[g.index(1, 0)], 1512.0);
  const auto model = triangulate_grid(g);
  const auto& mesh = model.horizons[0].mesh;
  EXPECT_EQ(mesh.n_vertices(), 5U);
  EXPECT_EQ(mesh.n_faces(), 3U);
  EXPECT_EQ(mesh.point(mesh.vertex_handle(0)), OpenMesh::Vec3d(1010, 2000, -1512));
  EXPECT_EQ(identify_zmap_grid("x", text), Identification::yes);
  EXPECT_EQ(identify_zmap_polygons("x", text), Identification::no);
  EXPECT_EQ(identify_zmap_grid("x", "! only a comment\n"), Identification::unknown);
  EXPECT_EQ(identify_zmap_grid("x", "-996 3 10 10\n"), Identification::no);
}

TEST(Zmap, UserNullValueWhenTheDefaultIsEmpty) {
  const std::string text =
      "@g HEADER, GRID, 4\n 15, , 1.0E+30, 4, 1\n 2, 2, 0.0, 1.0, 0.0, 1.0\n 0.0, 0.0, 0.0\n@\n"
      " 1.0 1.0E+30 3.0 4.0\n";
  EXPECT_EQ(parse_zmap(text, "g.zmap").defined_count(), 3U);
}

TEST(ZmapPolygons, OnePolylinePerSegmentIdAndABreakAtNullPoints) {
  const std::string text =
      "!\n@FREE POINT , DATA, 80, 1\n"
      "X (EASTING) , 1, 1, 1, 1, 20,, 1.0E+30,,, 4, 0\n"
      "Y (NORTHING) , 2, 2, 1, 21, 40,, 1.0E+30,,, 4, 0\n"
      "Z VALUE , 3, 3, 1, 41, 60,, 1.0E+30,,, 4, 0\n"
      "SEG I.D. , 4, 35, 1, 61, 70,, 1.0E+30,,, 0, 0\n"
      "@\n"
      "  1.0 2.0 100.0 0\n  3.0 4.0 101.0 0\n"
      "  1.0E+30 1.0E+30 1.0E+30 0\n"
      "  5.0 6.0 102.0 0\n"
      "  7.0 8.0 103.0 4\n";
  const auto set = parse_zmap_polygons(text, "dir/poly.zmap");
  EXPECT_EQ(set.name, "poly");
  ASSERT_EQ(set.lines.size(), 3U);
  EXPECT_EQ(set.lines[0].points, (std::vector<Vec3>{{1, 2, -100}, {3, 4, -101}}));
  EXPECT_EQ(set.lines[1].points, (std::vector<Vec3>{{5, 6, -102}}));
  EXPECT_EQ(set.lines[1].id, 0);
  EXPECT_EQ(set.lines[2].id, 4);
  EXPECT_TRUE(set.crs.z_was_depth);
  EXPECT_EQ(identify_zmap_polygons("x", text), Identification::yes);
  EXPECT_EQ(identify_zmap_grid("x", text), Identification::no);
}

// ------------------------------------------------------------------------------------------- polygons

TEST(PolygonsXyz, SeparatorsEndPolygonsAndTheLastMayLackOne) {
  const std::string text = "1 2 3\n4 5 6\n999.0 999.0 999.0\n\n7 8 9\n";
  const auto set = parse_polygons_xyz(text, "p.xyz", ZSense::elevation);
  ASSERT_EQ(set.lines.size(), 2U);
  EXPECT_EQ(set.lines[0].points, (std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}}));
  EXPECT_EQ(set.lines[1].points, (std::vector<Vec3>{{7, 8, 9}}));
  EXPECT_EQ(set.lines[0].id, -1);
  EXPECT_FALSE(set.lines[0].closed);
  EXPECT_FALSE(set.crs.z_was_depth);
  EXPECT_EQ(identify_polygons_xyz("x", text), Identification::yes);
  EXPECT_EQ(identify_polygons_xyz("x", "1 2 3\n4 5 6\n"), Identification::unknown);
  EXPECT_EQ(identify_polygons_xyz("x", "X_UTME,Y_UTMN\n"), Identification::no);
}

TEST(PolygonsCsv, ColumnsByNameInAnyOrder) {
  const std::string text = ",POLY_ID,Z_TVDSS,X_UTME,Y_UTMN\n0,3,100.5,1.0,2.0\n1,3,101.5,3.0,4.0\n2,5,102.5,5.0,6.0\n";
  const auto set = parse_polygons_csv(text, "p.csv");
  ASSERT_EQ(set.lines.size(), 2U);
  EXPECT_EQ(set.lines[0].id, 3);
  EXPECT_EQ(set.lines[0].points, (std::vector<Vec3>{{1, 2, -100.5}, {3, 4, -101.5}}));
  EXPECT_EQ(set.lines[1].id, 5);
  EXPECT_EQ(set.crs.axis_names, (std::array<std::string, 3>{"X_UTME", "Y_UTMN", "Z_TVDSS"}));
  EXPECT_EQ(identify_polygons_csv("x", text), Identification::yes);
  EXPECT_EQ(identify_polygons_csv("x", "X_UTME,Y_UTMN,Z_TVDSS\n"), Identification::no);
}

TEST(PolygonsXyz, WriteThenReadBackAndNothingLeftOnFailure) {
  test::TempDir dir;
  PolylineSet set;
  set.crs.z_was_depth = true;
  set.lines.push_back({"a", 0, {{460442.178467, 5933082.582123, -1696.099487}, {1, 2, -3}}, false});
  set.lines.push_back({"b", 1, {{10, 20, -30}, {11, 21, -31}}, true});
  const auto path = dir.path() / "p.xyz";
  write_polygons_xyz(set, path);
  EXPECT_EQ(test::contents(path),
            "460442.178467 5933082.582123 1696.099487\n1.000000 2.000000 3.000000\n999.000000 999.000000 "
            "999.000000\n10.000000 20.000000 30.000000\n11.000000 21.000000 31.000000\n10.000000 20.000000 "
            "30.000000\n999.000000 999.000000 999.000000\n");
  const auto back = read_polygons_xyz(path);
  ASSERT_EQ(back.lines.size(), 2U);
  EXPECT_EQ(back.lines[0].points, set.lines[0].points);
  EXPECT_EQ(back.lines[1].points.size(), 3U);  // the closing point is written out

  set.lines[1].points[1][0] = kNaN;
  const auto bad = dir.path() / "bad.xyz";
  EXPECT_THROW(write_polygons_xyz(set, bad), std::invalid_argument);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.insert(e.path().filename().string());
  EXPECT_EQ(names, std::set<std::string>{"p.xyz"});
}

}  // namespace
}  // namespace basinmesh
