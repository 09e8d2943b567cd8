// readers.gocad on the four ringmesh models and on small texts: counts against
// an independent line scan, roles and order, z up, border tags, properties.
#include "gocad_reader.hpp"
#include "expect_identification.hpp"
#include "gocad_objects.hpp"
#include "gocad_test_support.hpp"
#include "manifold_builder.hpp"
#include "text_scanner.hpp"

#include <algorithm>
#include <set>

namespace basinmesh {
namespace {

using gocad::parse_gocad;
using gocad::read_gocad;
using test::names;
using test::ringmesh;
using test::Scan;
using test::scan_gocad;

struct Expected {
  std::string name;
  SurfaceRole role;
  std::size_t vertices, triangles;
};

// What every surface should hold, from the scan alone: the role by the model's TFACE type;
// a boundary's parts lying flat at the file's smallest stored depth (the top, once z is up) or
// largest (the bottom) leave it as "<name>_top" / "<name>_bottom", or take it whole.
std::vector<Expected> expected_surfaces(const Scan& scan) {
  std::vector<Expected> out;
  for (const auto& o : scan.objects) {
    const auto& type = scan.face_type.at(o.name);
    const auto role = type.find("fault") != std::string::npos      ? SurfaceRole::fault
                      : type.find("boundary") != std::string::npos ? SurfaceRole::boundary
                                                                   : SurfaceRole::horizon;
    if (role != SurfaceRole::boundary) {
      out.push_back({o.name, role, o.vertices, o.triangles});
      continue;
    }
    Expected top{o.name + "_top", SurfaceRole::horizon, 0, 0}, bottom{o.name + "_bottom", SurfaceRole::horizon, 0, 0},
        rest{o.name, SurfaceRole::boundary, 0, 0};
    std::size_t n_top = 0, n_bottom = 0;
    for (const auto& p : o.parts) {
      auto& into = p.zmin == scan.zmin && p.zmax == scan.zmin   ? top
                   : p.zmin == scan.zmax && p.zmax == scan.zmax ? bottom
                                                                : rest;
      n_top += &into == &top ? 1 : 0;
      n_bottom += &into == &bottom ? 1 : 0;
      into.vertices += p.vertices;
      into.triangles += p.triangles;
    }
    if (n_top == o.parts.size()) top.name = o.name;
    if (n_bottom == o.parts.size()) bottom.name = o.name;
    for (const auto* e : {&top, &bottom, &rest})
      if (e->triangles > 0) out.push_back(*e);
  }
  return out;
}

const Surface* find(const BasinModel& model, SurfaceRole role, const std::string& name) {
  for (const auto& s : model.surfaces(role))
    if (s.name == name) return &s;
  return nullptr;
}

class Ringmesh : public ::testing::TestWithParam<std::string> {};

TEST_P(Ringmesh, EverySurfaceHasTheTrianglesAndVerticesOfTheFile) {
  const auto path = ringmesh(GetParam());
  GOCAD_NEEDS(path);
  const auto scan = scan_gocad(path);
  gocad::GocadReadReport report;
  const auto model = read_gocad(path, &report);
  const auto expected = expected_surfaces(scan);
  ASSERT_EQ(model.surface_count(), expected.size());
  std::size_t vertices = 0, triangles = 0;
  for (const auto& e : expected) {
    const auto* s = find(model, e.role, e.name);
    ASSERT_NE(s, nullptr) << e.name << " as " << to_string(e.role);
    EXPECT_EQ(s->mesh.n_faces(), e.triangles) << e.name;
    EXPECT_EQ(s->mesh.n_vertices(), e.vertices) << e.name;
    EXPECT_EQ(s->face_part.size(), s->mesh.n_faces()) << e.name;
    EXPECT_EQ(s->edge_tag.size(), s->mesh.n_edges()) << e.name;
    vertices += s->mesh.n_vertices();
    triangles += s->mesh.n_faces();
  }
  EXPECT_EQ(triangles, scan.triangles);
  EXPECT_EQ(vertices, scan.vertices);
  EXPECT_EQ(report.split_vertices, 0U);
  EXPECT_EQ(report.key_triangles_found, report.model_faces);
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
}

TEST_P(Ringmesh, EveryHorizonBorderEdgeLiesOnTheSurfaceItIsTaggedWith) {
  const auto path = ringmesh(GetParam());
  GOCAD_NEEDS(path);
  const auto model = read_gocad(path);
  // The tagged surface's vertex positions, exactly (shared vertices are bit-identical in these files).
  auto positions = [&](const BorderTag& tag) {
    std::set<std::array<double, 3>> out;
    const auto& s = model.surfaces(tag.role).at(static_cast<std::size_t>(tag.index));
    for (auto v : s.mesh.vertices()) out.insert({s.mesh.point(v)[0], s.mesh.point(v)[1], s.mesh.point(v)[2]});
    return out;
  };
  std::map<std::pair<int, int>, std::set<std::array<double, 3>>> cache;
  std::size_t border = 0, untagged = 0;
  for (const auto& h : model.horizons) {
    for (auto e : h.mesh.edges()) {
      const auto& tag = h.edge_tag.at(static_cast<std::size_t>(e.idx()));
      if (!h.mesh.is_boundary(e)) {
        EXPECT_FALSE(tag.tagged());
        continue;
      }
      ++border;
      if (!tag.tagged()) {
        ++untagged;
        continue;
      }
      EXPECT_NE(tag.role, SurfaceRole::horizon) << h.name;
      const auto key = std::pair{static_cast<int>(tag.role), tag.index};
      if (!cache.count(key)) cache[key] = positions(tag);
      const auto& on = cache[key];
      for (auto v : {h.mesh.from_vertex_handle(h.mesh.halfedge_handle(e, 0)),
                     h.mesh.to_vertex_handle(h.mesh.halfedge_handle(e, 0))}) {
        const auto& p = h.mesh.point(v);
        EXPECT_TRUE(on.count({p[0], p[1], p[2]})) << h.name << " edge " << e.idx();
      }
    }
  }
  EXPECT_GT(border, 0U);
  EXPECT_EQ(untagged, 0U);
}

TEST_P(Ringmesh, ZIsUpAndKeepsTheFileValuesNegated) {
  const auto path = ringmesh(GetParam());
  GOCAD_NEEDS(path);
  const auto scan = scan_gocad(path);
  const auto model = read_gocad(path);
  EXPECT_TRUE(model.crs.z_was_depth);
  EXPECT_EQ(model.crs.axis_units, (std::array<std::string, 3>{"m", "m", "m"}));
  EXPECT_EQ(model.crs.name, "Default");
  // A surface kept whole has its vertices in file order: elevation = -stored depth, bit for bit.
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model.surfaces(role)) {
      const auto it = std::find_if(scan.objects.begin(), scan.objects.end(),
                                   [&](const test::ScanObject& o) { return o.name == s.name; });
      if (it == scan.objects.end() || it->vertices != s.mesh.n_vertices()) continue;
      for (std::size_t v = 0; v < it->stored.size(); ++v) {
        const auto& p = s.mesh.point(TriMesh::VertexHandle(static_cast<int>(v)));
        ASSERT_EQ(p[0], it->stored[v][0]) << s.name << " vertex " << v;
        ASSERT_EQ(p[1], it->stored[v][1]) << s.name << " vertex " << v;
        ASSERT_EQ(p[2], -it->stored[v][2]) << s.name << " vertex " << v;
      }
    }
}

TEST_P(Ringmesh, HorizonsRunFromTheBoxTopDownToTheBoxBottom) {
  const auto path = ringmesh(GetParam());
  GOCAD_NEEDS(path);
  const auto scan = scan_gocad(path);
  const auto model = read_gocad(path);
  ASSERT_EQ(model.horizons.size(), 5U);
  // The first horizon lies flat at the top of the model, the last at its bottom.
  for (auto v : model.horizons.front().mesh.vertices()) ASSERT_EQ(model.horizons.front().mesh.point(v)[2], -scan.zmin);
  for (auto v : model.horizons.back().mesh.vertices()) ASSERT_EQ(model.horizons.back().mesh.point(v)[2], -scan.zmax);
  // In between, the mean vertex elevation goes down from one horizon to the next.
  double above = std::numeric_limits<double>::infinity();
  for (const auto& h : model.horizons) {
    double z = 0;
    for (auto v : h.mesh.vertices()) z += h.mesh.point(v)[2];
    z /= static_cast<double>(h.mesh.n_vertices());
    EXPECT_LT(z, above) << h.name;
    above = z;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Ringmesh, ::testing::Values("modelA1.ml", "modelA2.ml", "modelA4.ml", "modelA5.ml"),
                         [](const auto& model) { return model.param.substr(0, model.param.find('.')); });

TEST(RingmeshRoles, AsTheModelsLabelThem) {
  struct Case {
    std::string file;
    std::vector<std::string> horizons, faults, boundaries;
  };
  // modelA1 labels horizons "none", A2/A4/A5 "top"; faults are "normal_fault"; the box "boundary".
  // A1 and A4 have their box top and bottom as surfaces of their own, A2 and A5 as parts of one box.
  const std::vector<Case> cases{
      {"modelA1.ml", {"Top", "h1_model1", "h2_model1", "h3_model1", "Bottom"}, {}, {"Back", "Front", "Left", "Right"}},
      {"modelA2.ml",
       {"box_model_3_top", "h1_model3", "h2_model3", "h3_model3", "box_model_3_bottom"},
       {"f1_model3_0", "f2_model3_0"},
       {"box_model_3"}},
      {"modelA4.ml",
       {"voi_top_boundary", "H1b_horizon", "H2b_horizon", "H3b_horizon", "voi_bottom_boundary"},
       {"F1fault", "F2fault"},
       {"voi_N0boundary", "voi_W90boundary", "voi_N180boundary", "voi_E90boundary"}},
      {"modelA5.ml", {"box_top", "h1", "h2", "h3", "box_bottom"}, {"f1", "f3"}, {"box"}},
  };
  for (const auto& c : cases) {
    const auto path = ringmesh(c.file);
    GOCAD_NEEDS(path);
    const auto model = read_gocad(path);
    EXPECT_EQ(names(model.horizons), c.horizons) << c.file;
    EXPECT_EQ(names(model.faults), c.faults) << c.file;
    EXPECT_EQ(names(model.boundaries), c.boundaries) << c.file;
    for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
      for (const auto& s : model.surfaces(role)) EXPECT_EQ(s.role, role) << s.name;
  }
}

TEST(RingmeshModelA1, LiesInTheKnownBox) {
  const auto path = ringmesh("modelA1.ml");
  GOCAD_NEEDS(path);
  const auto model = read_gocad(path);
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model.surfaces(role))
      for (auto v : s.mesh.vertices())
        for (int k = 0; k < 3; ++k) {
          lo[static_cast<std::size_t>(k)] = std::min(lo[static_cast<std::size_t>(k)], s.mesh.point(v)[k]);
          hi[static_cast<std::size_t>(k)] = std::max(hi[static_cast<std::size_t>(k)], s.mesh.point(v)[k]);
        }
  // x [-5291, 10949], y [-3583, 5817], stored z [-3247, 1838] -> elevation [-1838, 3247].
  EXPECT_NEAR(lo[0], -5291, 1);
  EXPECT_NEAR(hi[0], 10949, 1);
  EXPECT_NEAR(lo[1], -3583, 1);
  EXPECT_NEAR(hi[1], 5817, 1);
  EXPECT_NEAR(lo[2], -1838, 1);
  EXPECT_NEAR(hi[2], 3247, 1);
  // Tags of modelA1's horizons: the four sides of the box, nothing else (no fault).
  std::set<std::string> on;
  for (std::size_t h = 1; h + 1 < model.horizons.size(); ++h)
    for (const auto& t : model.horizons[h].edge_tag)
      if (t.tagged()) on.insert(model.surfaces(t.role)[static_cast<std::size_t>(t.index)].name);
  EXPECT_EQ(on, (std::set<std::string>{"Back", "Front", "Left", "Right"}));
}

TEST(RingmeshModelA2, HorizonsAreCutByBothFaults) {
  const auto path = ringmesh("modelA2.ml");
  GOCAD_NEEDS(path);
  const auto model = read_gocad(path);
  for (const auto& h : model.horizons) {
    std::set<std::string> on;
    for (const auto& t : h.edge_tag)
      if (t.tagged()) on.insert(model.surfaces(t.role)[static_cast<std::size_t>(t.index)].name);
    EXPECT_EQ(on, (std::set<std::string>{"box_model_3", "f1_model3_0", "f2_model3_0"})) << h.name;
    // Three fault blocks: three parts, as the file's three TFACEs per horizon.
    EXPECT_EQ(*std::max_element(h.face_part.begin(), h.face_part.end()), 2) << h.name;
  }
}

TEST(RingmeshModelA4, ThrowAndOtherPropertiesComeFromPvrtxAndPatom) {
  const auto path = ringmesh("modelA4.ml");
  GOCAD_NEEDS(path);
  const auto scan = scan_gocad(path);
  const auto model = read_gocad(path);
  std::size_t atoms = 0;
  for (const auto& o : scan.objects) {
    if (o.properties.empty()) continue;
    const Surface* s = nullptr;
    for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
      if (!s) s = find(model, role, o.name);
    ASSERT_NE(s, nullptr) << o.name;
    ASSERT_EQ(s->vertex_arrays.size(), o.properties.size()) << o.name;
    for (std::size_t p = 0; p < o.properties.size(); ++p) {
      const auto& a = s->vertex_arrays[p];
      EXPECT_EQ(a.name, o.properties[p]);
      EXPECT_EQ(a.components, 1);
      ASSERT_EQ(a.values.size(), s->mesh.n_vertices()) << o.name << " " << a.name;
      for (std::size_t v = 0; v < o.values.size(); ++v) ASSERT_EQ(a.values[v], o.values[v].at(p)) << o.name << " " << v;
    }
    // PATOM: a vertex of its own at the position of the one it names, with values of its own.
    for (std::size_t v = 0; v < o.atom.size(); ++v) {
      if (!o.atom[v]) continue;
      ++atoms;
      const TriMesh::VertexHandle copy(static_cast<int>(v)), of(static_cast<int>(o.atom_of[v]));
      EXPECT_NE(copy, of);
      EXPECT_EQ(s->mesh.point(copy), s->mesh.point(of));
    }
  }
  EXPECT_EQ(atoms, 690U);
  const auto* f1 = find(model, SurfaceRole::fault, "F1fault");
  ASSERT_NE(f1, nullptr);
  EXPECT_EQ(f1->vertex_arrays.back().name, "model3b_skua_model_H2b_t_throw");
  EXPECT_EQ(f1->geological_type, "normal_fault");
}

TEST(RingmeshModelA4, FastConnectivityIsWhatAddFaceBuilds) {
  const auto path = ringmesh("modelA4.ml");
  GOCAD_NEEDS(path);
  const auto text = read_file(path);
  const auto file = gocad::parse_gocad_objects(text, path);
  for (const auto& o : file.objects) {
    TriMesh fast, slow;
    for (const auto& p : o.positions) {
      fast.add_vertex(TriMesh::Point(p[0], p[1], p[2]));
      slow.add_vertex(TriMesh::Point(p[0], p[1], p[2]));
    }
    ASSERT_TRUE(gocad::add_manifold_triangles(fast, o.triangles)) << o.name;
    for (const auto& t : o.triangles)
      slow.add_face(TriMesh::VertexHandle(t[0]), TriMesh::VertexHandle(t[1]), TriMesh::VertexHandle(t[2]));
    ASSERT_EQ(fast.n_edges(), slow.n_edges());
    ASSERT_EQ(fast.n_faces(), slow.n_faces());
    for (auto h : slow.halfedges()) {
      ASSERT_EQ(fast.to_vertex_handle(h), slow.to_vertex_handle(h)) << o.name;
      ASSERT_EQ(fast.face_handle(h), slow.face_handle(h)) << o.name;
      ASSERT_EQ(fast.next_halfedge_handle(h), slow.next_halfedge_handle(h)) << o.name;
      ASSERT_EQ(fast.prev_halfedge_handle(h), slow.prev_halfedge_handle(h)) << o.name;
    }
    for (auto f : slow.faces()) ASSERT_EQ(fast.halfedge_handle(f), slow.halfedge_handle(f));
    for (auto v : slow.vertices()) {
      ASSERT_EQ(fast.is_boundary(v), slow.is_boundary(v));
      if (slow.is_boundary(v)) {
        ASSERT_EQ(fast.halfedge_handle(v), slow.halfedge_handle(v));
      }
      ASSERT_EQ(fast.valence(v), slow.valence(v));
    }
  }
}

TEST(FastConnectivity, RefusesWhatIsNotAManifold) {
  TriMesh mesh;
  for (int i = 0; i < 7; ++i) mesh.add_vertex(TriMesh::Point(i, 0, 0));
  EXPECT_FALSE(gocad::add_manifold_triangles(mesh, {{0, 1, 2}, {0, 1, 3}}));             // edge 0->1 twice
  EXPECT_FALSE(gocad::add_manifold_triangles(mesh, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}));  // three on one edge
  EXPECT_FALSE(gocad::add_manifold_triangles(mesh, {{0, 1, 2}, {0, 3, 4}}));             // two fans at 0
  EXPECT_FALSE(gocad::add_manifold_triangles(mesh, {{0, 1, 1}}));
  EXPECT_EQ(mesh.n_edges(), 0U);
  EXPECT_TRUE(gocad::add_manifold_triangles(mesh, {{0, 1, 2}, {2, 1, 3}}));
  EXPECT_EQ(mesh.n_faces(), 2U);
}

// ------------------------------------------------------------------------------ what exporters write

const char* kTolerant =
    "# written by hand, the way several exporters do\r\n"
    "GOCAD Tsurf 1  \r\n"
    "HEADER {name:\"fault one\"}\r\n"
    "GOCAD_ORIGINAL_COORDINATE_SYSTEM\r\n"
    "NAME \"Local grid\"\r\n"
    "AXIS_NAME \"X\" \"Y\" \"Z\"\r\n"
    "AXIS_UNIT \"ft\" \"ft\" \"ft\"\r\n"
    "ZPOSITIVE Elevation\r\n"
    "END_ORIGINAL_COORDINATE_SYSTEM\r\n"
    "GEOLOGICAL_TYPE   fault\r\n"
    "PROPERTY_CLASS_HEADER Z {\r\n"
    "is_z: on\r\n"
    "}\r\n"
    "TFACE\r\n"
    "VRTX 101    0 0   -10 CNXYZ\r\n"
    "VRTX 102 1 0 -10.5 CNXYZ\r\n"
    "# a comment between vertices\r\n"
    "VRTX 103 0 1 -11\r\n"
    "TRGL   101 102 103\r\n"
    "TFACE\r\n"
    "VRTX 250 1 1 -12\r\n"
    "ATOM 251 102\r\n"
    "TRGL 251 250 103\r\n"
    "BSTONE 101\r\n"
    "BORDER 900 101 102\r\n"
    "END\r\n";

TEST(GocadText, ToleratesWhatExportersWrite) {
  gocad::GocadReadReport report;
  const auto model = parse_gocad(kTolerant, "hand.ts", &report);
  ASSERT_EQ(model.faults.size(), 1U);
  const auto& s = model.faults[0];
  EXPECT_EQ(s.name, "fault one");
  EXPECT_EQ(model.name, "fault one");
  EXPECT_EQ(s.geological_type, "fault");
  EXPECT_EQ(s.mesh.n_vertices(), 5U);
  EXPECT_EQ(s.mesh.n_faces(), 2U);
  EXPECT_EQ(s.face_part, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(report.atoms, 1U);
  // The ATOM is a vertex of its own at vertex 102's place: the two triangles share no edge.
  EXPECT_EQ(s.mesh.point(TriMesh::VertexHandle(4)), s.mesh.point(TriMesh::VertexHandle(1)));
  EXPECT_EQ(s.mesh.n_edges(), 6U);
  EXPECT_EQ(s.mesh.point(TriMesh::VertexHandle(3)), TriMesh::Point(1, 1, -12));  // Elevation: z kept
  EXPECT_FALSE(model.crs.z_was_depth);
  EXPECT_EQ(model.crs.name, "Local grid");
  EXPECT_EQ(model.crs.axis_units, (std::array<std::string, 3>{"ft", "ft", "ft"}));
}

TEST(GocadText, SeveralObjectsInOneTsAreOrderedAndTagged) {
  // Two flat horizons given bottom first, and a vertical fault they both end on.
  const std::string text =
      "GOCAD TSurf 1\nHEADER {\nname: low\n}\nTFACE\nVRTX 1 0 0 -5\nVRTX 2 1 0 -5\nVRTX 3 0 1 -5\nTRGL 1 2 3\nEND\n"
      "GOCAD TSurf 1\nHEADER {\nname: high\n}\nTFACE\nVRTX 1 0 0 5\nVRTX 2 1 0 5\nVRTX 3 0 1 5\nTRGL 1 2 3\nEND\n"
      "GOCAD TSurf 1\nHEADER {\nname: wall\n}\nGEOLOGICAL_TYPE normal_fault\nTFACE\n"
      "VRTX 1 0 0 -5\nVRTX 2 1 0 -5\nVRTX 3 0 0 5\nVRTX 4 1 0 5\nTRGL 1 2 3\nTRGL 3 2 4\nEND\n";
  gocad::GocadReadReport report;
  const auto model = parse_gocad(text, "three.ts", &report);
  EXPECT_EQ(model.name, "three");
  EXPECT_EQ(names(model.horizons), (std::vector<std::string>{"high", "low"}));
  ASSERT_EQ(model.faults.size(), 1U);
  for (const auto& h : model.horizons) {
    std::size_t on_wall = 0;
    for (auto e : h.mesh.edges())
      if (h.edge_tag[static_cast<std::size_t>(e.idx())] == BorderTag{SurfaceRole::fault, 0}) ++on_wall;
    EXPECT_EQ(on_wall, 1U) << h.name;
  }
  EXPECT_EQ(report.borders.untagged[0], 4U);  // the two other edges of each triangle lie on nothing
}

TEST(GocadText, DepthIsNegatedPerObject) {
  const std::string text =
      "GOCAD TSurf 1\nHEADER {\nname: a\n}\nGOCAD_ORIGINAL_COORDINATE_SYSTEM\nZPOSITIVE Depth\n"
      "END_ORIGINAL_COORDINATE_SYSTEM\nVRTX 7 1 2 300\nVRTX 8 2 2 300\nVRTX 9 1 3 0\nTRGL 7 8 9\nEND\n";
  const auto model = parse_gocad(text, "a.ts");
  EXPECT_TRUE(model.crs.z_was_depth);
  const auto& m = model.horizons.at(0).mesh;
  EXPECT_EQ(m.point(TriMesh::VertexHandle(0))[2], -300.0);
  EXPECT_TRUE(std::signbit(m.point(TriMesh::VertexHandle(2))[2]));  // -0: the negation of 0, exactly
}

TEST(GocadText, KeepsEveryTriangleOfANonManifoldSurface) {
  // The same triangle twice, then a third one on edge 1-2: OpenMesh cannot attach them, so
  // they go on copies of their corners and no triangle is lost (a fuzzer case).
  const std::string text =
      "GOCAD TSurf 1\nHEADER {\nname: soup\n}\nTFACE\nVRTX 1 0 0 0\nVRTX 2 1 0 0\nVRTX 3 0 1 0\nVRTX 4 1 1 1\n"
      "TRGL 1 2 3\nTRGL 1 2 3\nTRGL 2 1 4\nTRGL 1 2 4\nEND\n";
  gocad::GocadReadReport report;
  const auto model = parse_gocad(text, "soup.ts", &report);
  const auto& m = model.horizons.at(0).mesh;
  EXPECT_EQ(m.n_faces(), 4U);
  EXPECT_EQ(report.split_vertices, 6U);
  EXPECT_EQ(m.n_vertices(), 10U);
  EXPECT_EQ(m.point(TriMesh::VertexHandle(4)), m.point(TriMesh::VertexHandle(0)));
}

TEST(GocadText, IdentifiesItsSignatures) {
  using gocad::identify_gocad;
  test::expect_identification(identify_gocad, Identification::yes,
                              {{"a.ts", "GOCAD TSurf 1\nHEADER"},
                               {"a.ts", "GOCAD Tsurf 1 \r\n"},
                               {"a.ml", "\xEF\xBB\xBF# comment\nGOCAD Model3d 1\n"}});
  test::expect_identification(identify_gocad, Identification::no, {{"a.pl", "GOCAD PLine 1\n"}});
  test::expect_identification(identify_gocad, Identification::unknown,
                              {{"a.vtu", "<?xml version=\"1.0\"?>"}, {"a.ts", ""}});
}

}  // namespace
}  // namespace basinmesh
