// readers.grdecl's products and writers.grdecl: orientation whatever the
// handedness, pinched cells as real elements, shared points, faults, MAPAXES,
// the model's horizons and faults, the writer's round trip and refusals, the
// real files (counts made here independently), and the stages in a workflow.
#include "grdecl_mesh.hpp"
#include "corner_point.hpp"
#include "grdecl_deck.hpp"
#include "grdecl_model.hpp"
#include "grdecl_test_grids.hpp"
#include "grdecl_writer.hpp"

#include "workflow_test.hpp"

#include "temp_dir_test.hpp"

#include <gtest/gtest.h>
#include <basinmesh/executor.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/validator.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace basinmesh::grdecl {
namespace {

namespace fs = std::filesystem;

// --------------------------------------------------------------- independent element volumes
Vec3 point(const VolumeMesh& m, std::int64_t id) {
  const auto* p = m.points.data() + 3 * id;
  return {p[0], p[1], p[2]};
}
double tet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]},
      w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6;
}
// Signed volume in VTK's orientation; exact for flat faces (what the tests below use): a hexahedron
// as 6 tetrahedra on its 0-6 diagonal, a wedge as 3, a pyramid as 2.
double element_volume(const VolumeMesh& m, std::size_t cell) {
  std::vector<Vec3> p;
  for (auto n = m.offsets[cell]; n < m.offsets[cell + 1]; ++n) p.push_back(point(m, m.connectivity[n]));
  switch (static_cast<CellType>(m.cell_types[cell])) {
    case CellType::tetra:
      return tet(p[0], p[1], p[2], p[3]);
    case CellType::pyramid:
      return tet(p[0], p[1], p[2], p[4]) + tet(p[0], p[2], p[3], p[4]);
    case CellType::wedge:  // VTK: (0,1,2) faces away from (3,4,5), so these tetrahedra come out negative
      return -(tet(p[0], p[1], p[2], p[3]) + tet(p[1], p[2], p[3], p[4]) + tet(p[2], p[3], p[4], p[5]));
    case CellType::hexahedron:
      return tet(p[0], p[1], p[2], p[6]) + tet(p[0], p[2], p[3], p[6]) + tet(p[0], p[3], p[7], p[6]) +
             tet(p[0], p[7], p[4], p[6]) + tet(p[0], p[4], p[5], p[6]) + tet(p[0], p[5], p[1], p[6]);
  }
  return 0;
}

const std::vector<double>& array(const VolumeMesh& m, const std::string& name) {
  const auto* a = m.find_cell_data(name);
  if (!a) throw std::runtime_error("no cell array " + name);
  return a->values;
}

VolumeMesh mesh_of(const std::string& text, MeshReport* report = nullptr, const MeshOptions& options = {}) {
  return build_volume_mesh(parse_grdecl(text, "test.grdecl"), options, report);
}

// ------------------------------------------------------------------------------ orientation
TEST(GrdeclMesh, PositiveVolumesWhateverTheHandedness) {
  for (bool mirror : {false, true}) {
    test::BoxGrid box(3, 2, 2, 100, 50, 10, mirror);
    MeshReport report;
    const auto mesh = mesh_of(box.text(), &report);
    ASSERT_EQ(mesh.cell_count(), 12U);
    // i, j, k-down along x, +-y, -z: left-handed in (x, y, z up) unless y is mirrored.
    EXPECT_EQ(report.left_handed, !mirror);
    for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
      EXPECT_NEAR(element_volume(mesh, c), 100 * 50 * 10, 1e-6) << "cell " << c << " mirror " << mirror;
      EXPECT_DOUBLE_EQ(array(mesh, "volume")[c], 100 * 50 * 10);
      EXPECT_DOUBLE_EQ(array(mesh, "cell_volume")[c], 100 * 50 * 10);
    }
    EXPECT_TRUE(mesh.crs.z_was_depth);
    // z up: the top of layer 1 at depth 1000 is z = -1000.
    double top = -1e300;
    for (std::size_t p = 0; p < mesh.point_count(); ++p) top = std::max(top, mesh.points[3 * p + 2]);
    EXPECT_EQ(top, -1000);
  }
}

TEST(GrdeclMesh, PointsAreSharedWhereTheGridIsContinuousOnly) {
  test::BoxGrid box(2, 1, 1);
  EXPECT_EQ(mesh_of(box.text()).point_count(), 12U);      // 6 pillars x 2 depths
  for (int c : {0, 2, 4, 6}) box.depth(1, 0, 0, c) += 3;  // throw on the middle pillars, right of them
  const auto mesh = mesh_of(box.text());
  EXPECT_EQ(mesh.point_count(), 16U);
  // Both cells' corners on the middle pillars share x, y but not the nodes.
  const auto& pillar = mesh.point_data.at(0);
  EXPECT_EQ(pillar.name, "pillar");
  EXPECT_EQ(std::count(pillar.values.begin(), pillar.values.end(), 1.0), 4);
}

TEST(GrdeclMesh, CellArraysNameTheCells) {
  test::BoxGrid box(3, 2, 2);
  box.actnum[4] = 0;  // i=1, j=1, k=0
  box.extra = "PORO\n";
  for (int c = 0; c < 12; ++c) box.extra += std::to_string(c) + " ";
  box.extra += "/\n";
  const auto mesh = mesh_of(box.text());
  ASSERT_EQ(mesh.cell_count(), 11U);
  const auto& index = array(mesh, "actnum_index");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto a = static_cast<int>(index[c]);
    EXPECT_NE(a, 4);
    EXPECT_EQ(array(mesh, "i")[c], a % 3);
    EXPECT_EQ(array(mesh, "j")[c], a / 3 % 2);
    EXPECT_EQ(array(mesh, "k")[c], a / 6);
    EXPECT_EQ(array(mesh, "PORO")[c], a);
  }
}

// ------------------------------------------------------------------------------- pinched cells
// A 100 x 100 x 10 cell whose pillar edges named in `collapsed` (corner di + 2 dj) have no thickness.
VolumeMesh pinched(const std::vector<int>& collapsed, bool mirror, MeshReport* report) {
  test::BoxGrid box(1, 1, 1, 100, 100, 10, mirror);
  for (int q : collapsed) box.depth(0, 0, 0, q + 4) = box.depth(0, 0, 0, q);
  return mesh_of(box.text(), report);
}

TEST(GrdeclMesh, PinchedCellsAreTheElementsTheyAre) {
  struct Case {
    std::vector<int> collapsed;
    std::vector<CellType> types;
    double volume;  // of the elements: flat faces
  };
  const std::vector<Case> cases = {
      {{0, 1}, {CellType::wedge}, 1e5 / 2},                      // side by side: a wedge
      {{0}, {CellType::pyramid, CellType::pyramid}, 2e5 / 3},    // one edge: two pyramids
      {{0, 3}, {CellType::tetra, CellType::tetra}, 1e5 / 3},     // diagonal: two tetrahedra
      {{0, 1, 2}, {CellType::tetra, CellType::tetra}, 1e5 / 3},  // three: two tetrahedra
      {{1, 3}, {CellType::wedge}, 1e5 / 2},
  };
  for (bool mirror : {false, true})
    for (const auto& c : cases) {
      MeshReport report;
      const auto mesh = pinched(c.collapsed, mirror, &report);
      ASSERT_EQ(mesh.cell_count(), c.types.size())
          << "collapsed " << *c.collapsed.begin() << " of " << c.collapsed.size() << ", mirror " << mirror;
      double sum = 0;
      for (std::size_t e = 0; e < mesh.cell_count(); ++e) {
        EXPECT_EQ(static_cast<CellType>(mesh.cell_types[e]), c.types[e]);
        // No repeated nodes, no coincident nodes.
        std::set<std::array<double, 3>> nodes;
        for (auto n = mesh.offsets[e]; n < mesh.offsets[e + 1]; ++n) nodes.insert(point(mesh, mesh.connectivity[n]));
        EXPECT_EQ(nodes.size(), static_cast<std::size_t>(mesh.offsets[e + 1] - mesh.offsets[e]));
        const double v = element_volume(mesh, e);
        EXPECT_GT(v, 0) << "element " << e << " mirror " << mirror;
        EXPECT_NEAR(array(mesh, "volume")[e], v, 1e-6);
        sum += v;
      }
      EXPECT_NEAR(sum, c.volume, 1e-6) << "mirror " << mirror;
      EXPECT_EQ(report.split, c.types.size() > 1 ? 1 : 0);
    }
  // The corner-point (trilinear) volume of the cell itself: thickness bilinear over the base.
  MeshReport report;
  const auto mesh = pinched({0}, false, &report);
  EXPECT_NEAR(array(mesh, "cell_volume")[0], 1e5 * 3 / 4, 1e-6);
  EXPECT_NEAR(array(mesh, "cell_volume")[1], 1e5 * 3 / 4, 1e-6);
}

TEST(GrdeclMesh, FullyCollapsedCellsAreLeftOutAndCounted) {
  test::BoxGrid box(2, 1, 1);
  for (int q = 0; q < 4; ++q) box.depth(1, 0, 0, q + 4) = box.depth(1, 0, 0, q);
  MeshReport report;
  const auto mesh = mesh_of(box.text(), &report);
  EXPECT_EQ(mesh.cell_count(), 1U);
  EXPECT_EQ(report.collapsed, 1);
  EXPECT_EQ(report.active, 2);
}

TEST(GrdeclMesh, InvertedAndTwistedCellsAreCountedNotHidden) {
  test::BoxGrid box(3, 1, 1);
  for (int q = 0; q < 4; ++q) std::swap(box.depth(1, 0, 0, q), box.depth(1, 0, 0, q + 4));  // upside down
  box.depth(2, 0, 0, 7) = box.depth(2, 0, 0, 3) - 5;  // one bottom corner above its top corner
  MeshReport report;
  const auto mesh = mesh_of(box.text(), &report);
  ASSERT_EQ(mesh.cell_count(), 3U);
  EXPECT_EQ(report.inverted, 1);
  EXPECT_EQ(report.twisted, 1);
  EXPECT_EQ(array(mesh, "cell_check"), (std::vector<double>{0, 2, 1}));
  EXPECT_LT(array(mesh, "cell_volume")[1], 0);
  EXPECT_GT(array(mesh, "cell_volume")[2], 0);
}

TEST(GrdeclMesh, FaultFacesAreTagged) {
  test::BoxGrid box(2, 2, 1);
  box.extra = "FAULTS\n 'F1' 1 1 1 2 1 1 I /\n 'F2' 1 2 1 1 1 1 J /\n/\n";
  const auto mesh = mesh_of(box.text());
  EXPECT_EQ(mesh.face_tag_names, (std::vector<std::string>{"F1", "F2"}));
  EXPECT_EQ(mesh.face_tag, (std::vector<std::int32_t>{0, 0, 1, 1}));
  EXPECT_EQ(mesh.face_offsets.size(), 5U);
}

TEST(GrdeclMesh, MapAxesKeptOrApplied) {
  test::BoxGrid box(1, 1, 1);
  // Origin (1000, 2000); X axis along (0, 1) (north), Y axis along (-1, 0): a 90 degree rotation.
  const std::string text = "MAPUNITS\n 'METRES' /\nMAPAXES\n 0 2000  1000 2000  1000 2001 /\n" + box.text();
  const auto kept = mesh_of(text);
  EXPECT_EQ(kept.crs.map_axes, (std::vector<double>{0, 2000, 1000, 2000, 1000, 2001}));
  EXPECT_EQ(kept.crs.name, "MAPUNITS METRES");
  EXPECT_EQ(kept.points[0], 0);
  MeshOptions apply;
  apply.apply_mapaxes = true;
  MeshReport report;
  const auto mapped = mesh_of(text, &report, apply);
  EXPECT_TRUE(report.mapaxes_applied);
  EXPECT_TRUE(mapped.crs.map_axes.empty());
  for (std::size_t p = 0; p < kept.point_count(); ++p) {
    EXPECT_NEAR(mapped.points[3 * p], 1000 - kept.points[3 * p + 1], 1e-9);
    EXPECT_NEAR(mapped.points[3 * p + 1], 2000 + kept.points[3 * p], 1e-9);
  }
  for (std::size_t c = 0; c < mapped.cell_count(); ++c) EXPECT_GT(element_volume(mapped, c), 0);
}

TEST(GrdeclMesh, GridUnitKeptInTheCrs) {
  test::BoxGrid box(1, 1, 1);
  const auto mesh = mesh_of("GRIDUNIT\n 'FEET' /\n" + box.text());
  EXPECT_EQ(mesh.crs.axis_units, (std::array<std::string, 3>{"ft", "ft", "ft"}));
  EXPECT_EQ(mesh.points[3], 100);  // feet stay feet
}

// ------------------------------------------------------------------------------------ model
TEST(GrdeclModel, HorizonsSplitAtFaultsAndTagged) {
  test::BoxGrid box(2, 1, 2);
  box.extra = "FAULTS\n 'F1' 1 1 1 1 1 2 I /\n/\n";
  ModelReport report;
  auto model = build_basin_model(parse_grdecl(box.text(), "t.grdecl"), {}, &report);
  ASSERT_EQ(model.horizons.size(), 3U);
  EXPECT_EQ(model.horizons[0].name, "layer 1 top");
  EXPECT_EQ(model.horizons[2].name, "layer 2 bottom");
  for (const auto& h : model.horizons) {
    EXPECT_EQ(h.mesh.n_faces(), 4U);
    EXPECT_EQ(h.mesh.n_vertices(), 6U);  // continuous: shared middle pillar
    EXPECT_EQ(std::set<std::int32_t>(h.face_part.begin(), h.face_part.end()).size(), 1U);
    for (auto f : h.mesh.faces()) EXPECT_GT(h.mesh.calc_face_normal(f)[2], 0);  // up
  }
  ASSERT_EQ(model.faults.size(), 1U);
  EXPECT_EQ(model.faults[0].name, "F1");
  EXPECT_EQ(model.faults[0].mesh.n_faces(), 4U);  // 2 cells x 2 triangles
  EXPECT_EQ(model.faults[0].mesh.n_vertices(), 6U);

  // A throw on the right column: the horizons fall apart, their border on F1 tagged.
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 8; ++c) box.depth(1, 0, k, c) += 4;
  model = build_basin_model(parse_grdecl(box.text(), "t.grdecl"), {}, &report);
  for (const auto& h : model.horizons) {
    EXPECT_EQ(h.mesh.n_vertices(), 8U);
    EXPECT_EQ(std::set<std::int32_t>(h.face_part.begin(), h.face_part.end()).size(), 2U);
    int tagged = 0;
    for (auto e : h.mesh.edges())
      if (h.edge_tag[static_cast<std::size_t>(e.idx())] == BorderTag{SurfaceRole::fault, 0}) {
        EXPECT_TRUE(e.is_boundary());
        EXPECT_NEAR(h.mesh.point(e.v0())[0], 100, 1e-12);
        ++tagged;
      }
    EXPECT_EQ(tagged, 2) << h.name;  // one edge on each side of the fault
  }
  EXPECT_EQ(model.crs.z_was_depth, true);
}

TEST(GrdeclModel, AStaircaseFaultIsOneOrientedSurface) {
  // I face, J- face, I face: a staircase as FAULTS writes them (Reek's F1), the J face listed from
  // the other side than the I faces' normals would suggest.
  test::BoxGrid box(3, 3, 1);
  box.extra = "FAULTS\n 'F' 1 1 1 1 1 1 I /\n 'F' 2 2 2 2 1 1 J- /\n 'F' 2 2 2 2 1 1 I /\n/\n";
  ModelReport report;
  const auto model = build_basin_model(parse_grdecl(box.text(), "t.grdecl"), {}, &report);
  ASSERT_EQ(model.faults.size(), 1U);
  const auto& f = model.faults[0].mesh;
  EXPECT_EQ(f.n_faces(), 6U);
  EXPECT_EQ(f.n_vertices(), 8U);  // 4 pillars x 2 depths, shared along the stairs
  EXPECT_EQ(report.separated_faces, 0);
  EXPECT_EQ(report.split_vertices, 0);
  std::size_t inner = 0;
  for (auto e : f.edges()) inner += e.is_boundary() ? 0 : 1;
  EXPECT_EQ(inner, 5U);  // 3 diagonals, 2 pillar edges between the steps
  EXPECT_EQ(model.faults[0].face_part, (std::vector<std::int32_t>{0, 0, 1, 1, 2, 2}));
}

// ----------------------------------------------------------------------------------- writer
void expect_same_mesh(const VolumeMesh& a, const VolumeMesh& b, double xy_tolerance) {
  ASSERT_EQ(a.point_count(), b.point_count());
  for (std::size_t n = 0; n < a.points.size(); ++n) {
    if (n % 3 == 2)
      ASSERT_EQ(a.points[n], b.points[n]) << "z of point " << n / 3;
    else
      ASSERT_NEAR(a.points[n], b.points[n], xy_tolerance) << "point " << n / 3;
  }
  EXPECT_EQ(a.cell_types, b.cell_types);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.connectivity, b.connectivity);
  for (const char* name : {"i", "j", "k", "actnum_index", "cell_check"})
    EXPECT_EQ(array(a, name), array(b, name)) << name;
  EXPECT_EQ(a.point_data.at(0).values, b.point_data.at(0).values);
  EXPECT_EQ(a.crs.map_axes, b.crs.map_axes);
  EXPECT_EQ(a.crs.axis_units, b.crs.axis_units);
  EXPECT_EQ(a.crs.name, b.crs.name);
}

class GrdeclFiles : public test::TempDirTest {};

TEST_F(GrdeclFiles, WriterRoundTripsPinchedFaultedGrids) {
  for (bool mirror : {false, true}) {
    test::BoxGrid box(3, 2, 3, 100, 80, 10, mirror);
    for (int q : {0, 1}) box.depth(0, 0, 1, q + 4) = box.depth(0, 0, 1, q);  // a wedge
    box.depth(2, 1, 2, 4) = box.depth(2, 1, 2, 0);                           // two pyramids
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 8; ++c) box.depth(2, 0, k, c) += 3;  // a throw
    box.actnum[4] = 0;
    const auto first = mesh_of("MAPAXES\n 0 1 0 0 1 0 /\nGRIDUNIT\n 'FEET' /\n" + box.text());
    const auto deck = write_grdecl(first, dir_ / "a.grdecl");
    EXPECT_EQ(deck.dims, (std::array<std::int64_t, 3>{3, 2, 3}));
    const auto second = build_volume_mesh(read_grdecl(dir_ / "a.grdecl"));
    expect_same_mesh(first, second, 0);  // vertical pillars: bit-exact
    (void)write_grdecl(second, dir_ / "b.grdecl");
    EXPECT_EQ(test::file_text(dir_ / "a.grdecl"), test::file_text(dir_ / "b.grdecl"));
  }
}

TEST_F(GrdeclFiles, WriterPlacesHexahedraWithoutThePillarArray) {
  test::BoxGrid box(2, 2, 2);
  auto mesh = mesh_of(box.text());
  mesh.point_data.clear();
  (void)write_grdecl(mesh, dir_ / "a.grdecl");
  auto back = build_volume_mesh(read_grdecl(dir_ / "a.grdecl"));
  EXPECT_EQ(back.connectivity, mesh.connectivity);
  EXPECT_EQ(back.points, mesh.points);
}

TEST_F(GrdeclFiles, WriterRefusesWhatIsNotCornerPoint) {
  test::BoxGrid box(2, 1, 1);
  auto mesh = mesh_of(box.text());
  const auto message = [&](const VolumeMesh& m) {
    try {
      (void)write_grdecl(m, dir_ / "x.grdecl");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto no_k = mesh;
  no_k.cell_data.erase(no_k.cell_data.begin() + 2);
  EXPECT_EQ(message(no_k),
            "not corner-point compatible: cell arrays i, j, k are required; cell array 'k' is missing (cell arrays: "
            "i, j, actnum_index, volume, cell_volume, cell_check)");
  // Pillar 0 holds three points (two layers); move the middle one off the line of the others.
  test::BoxGrid two(2, 1, 2);
  auto bent = mesh_of(two.text());
  for (std::size_t p = 0; p < bent.point_count(); ++p)
    if (bent.point_data[0].values[p] == 0 && bent.points[3 * p + 2] == -1010) bent.points[3 * p] += 0.5;
  EXPECT_NE(message(bent).find("not corner-point compatible: point"), std::string::npos) << message(bent);
  EXPECT_NE(message(bent).find("off the straight pillar (0, 0)"), std::string::npos) << message(bent);
  auto wrong = mesh;
  array(mesh, "i");  // the second cell claims to be at i = 0 too
  const_cast<std::vector<double>&>(wrong.find_cell_data("i")->values)[1] = 0;
  EXPECT_NE(message(wrong).find("not corner-point compatible"), std::string::npos);
  EXPECT_TRUE(files().empty());
}

// ------------------------------------------------------------------------------- real files
fs::path shared(const std::string& file) { return fs::path(BASINMESH_SHARED_DIR) / "data" / file; }

#define NEEDS_SHARED(file) \
  if (!fs::exists(shared(file))) GTEST_SKIP() << "needs ../shared/data: absent"

TEST(GrdeclRealFiles, ActiveCellsAsCountedHere) {
  for (const char* file : {"xtgeo/reek_sim.grdecl", "opm/SPE9.GRDECL", "opm/SPE10MODEL1.GRDECL"}) {
    NEEDS_SHARED(file);
    const auto deck = read_grdecl(shared(file));
    auto expected = test::count_active(shared(file));
    if (expected < 0) expected = deck.cell_count();  // no ACTNUM: every cell (SPE10)
    EXPECT_EQ(deck.active_count(), expected) << file;
    MeshReport report;
    const auto mesh = build_volume_mesh(deck, {}, &report);
    const auto& index = array(mesh, "actnum_index");
    EXPECT_EQ(static_cast<std::int64_t>(std::set<double>(index.begin(), index.end()).size()) + report.collapsed,
              expected)
        << file;
    for (std::size_t c = 0; c < mesh.cell_count(); ++c) ASSERT_GT(array(mesh, "cell_volume")[c], 0) << file;
  }
  EXPECT_EQ(test::count_active(shared("xtgeo/reek_sim.grdecl")), 35812);  // data/README.md
}

TEST(GrdeclRealFiles, ReekFaults) {
  NEEDS_SHARED("xtgeo/reek_sim_faults.grdecl");
  const auto deck = read_deck(shared("xtgeo/reek_sim_faults.grdecl"));
  // Counted here: record lines start with a quoted name.
  std::istringstream lines(test::file_text(shared("xtgeo/reek_sim_faults.grdecl")));
  std::string line;
  std::map<std::string, int> records;
  while (std::getline(lines, line))
    if (!line.empty() && line[0] == '\'') ++records[line.substr(1, line.find('\'', 1) - 1)];
  ASSERT_EQ(records.size(), 6U);
  std::size_t total = 0;
  for (const auto& [name, n] : records) total += static_cast<std::size_t>(n);
  EXPECT_EQ(total, 136U);
  ASSERT_EQ(deck.faults.size(), records.size());
  EXPECT_EQ(deck.fault_records, total);
  for (const auto& f : deck.faults) EXPECT_EQ(static_cast<int>(f.faces.size()), records.at(f.name)) << f.name;
}

TEST_F(GrdeclFiles, ReekGridWithItsFaults) {
  NEEDS_SHARED("xtgeo/reek_sim.grdecl");
  NEEDS_SHARED("xtgeo/reek_sim_faults.grdecl");
  // A deck that includes both (absolute paths), as a simulation deck would.
  std::ofstream(dir_ / "deck.grdecl") << "INCLUDE\n '" << shared("xtgeo/reek_sim.grdecl").string() << "' /\n"
                                      << "INCLUDE\n '" << shared("xtgeo/reek_sim_faults.grdecl").string() << "' /\n";
  const auto deck = read_grdecl(dir_ / "deck.grdecl");
  EXPECT_EQ(deck.faults.size(), 6U);
  EXPECT_EQ(deck.fault_records, 136U);
  ModelReport report;
  const auto model = build_basin_model(deck, {}, &report);
  ASSERT_EQ(model.horizons.size(), 15U);
  ASSERT_EQ(model.faults.size(), 6U);
  // Two triangles per active cell of the layer.
  for (std::int64_t h = 0; h <= 14; ++h) {
    const auto k = h == 0 ? 0 : h - 1;
    std::size_t active = 0;
    for (std::int64_t c = 0; c < 40 * 64; ++c) active += deck.active(c + k * 40 * 64) ? 1 : 0;
    EXPECT_EQ(model.horizons[static_cast<std::size_t>(h)].mesh.n_faces(), 2 * active) << h;
  }
  for (const auto& f : model.faults) EXPECT_GT(f.mesh.n_faces(), 0U) << f.name;
  EXPECT_GT(report.tagged_edges, 0);
  EXPECT_EQ(report.separated_faces, 0);  // every fault one oriented surface per piece
  const auto mesh = build_volume_mesh(deck);
  EXPECT_EQ(mesh.face_tag_names.size(), 6U);
}

TEST_F(GrdeclFiles, ReekAndSpe9RoundTripThroughTheWriter) {
  for (const char* file : {"xtgeo/reek_sim.grdecl", "opm/SPE9.GRDECL", "xtgeo/reek_sim_grid_mapaxes.grdecl"}) {
    NEEDS_SHARED(file);
    const auto first = build_volume_mesh(read_grdecl(shared(file)));
    (void)write_grdecl(first, dir_ / "a.grdecl");
    const auto second = build_volume_mesh(read_grdecl(dir_ / "a.grdecl"));
    // Pillars come back through each one's extreme corners, so other corners move by rounding only.
    expect_same_mesh(first, second, 1e-6);
    (void)write_grdecl(second, dir_ / "b.grdecl");
    EXPECT_EQ(test::file_text(dir_ / "a.grdecl"), test::file_text(dir_ / "b.grdecl")) << file;
    const auto third = build_volume_mesh(read_grdecl(dir_ / "b.grdecl"));
    expect_same_mesh(second, third, 0);
  }
}

// ----------------------------------------------------------------------------------- stages
class GrdeclStages : public test::WorkflowTest {};

TEST_F(GrdeclStages, DescribeThemselves) {
  const auto& reader = descriptor_of("readers.grdecl");
  EXPECT_EQ(reader.output("mesh")->type_name, VolumeMesh::kTypeName);
  EXPECT_EQ(reader.output("model")->type_name, BasinModel::kTypeName);
  EXPECT_EQ(reader.param("path")->type, ParamType::path);
  EXPECT_EQ(reader.param("apply_mapaxes")->type, ParamType::boolean);
  EXPECT_EQ(reader.format()->extensions, std::vector<std::string>{".grdecl"});
  const auto& writer = descriptor_of("writers.grdecl");
  EXPECT_EQ(writer.input("mesh")->type_name, VolumeMesh::kTypeName);
}

TEST_F(GrdeclStages, ReadWriteInAWorkflow) {
  test::BoxGrid box(2, 2, 2);
  for (int q : {0, 1}) box.depth(0, 0, 0, q + 4) = box.depth(0, 0, 0, q);
  box.extra = "FAULTS\n 'F1' 1 1 1 2 1 2 I /\n/\nPINCH\n/\n";
  std::ofstream(dir_ / "in.grdecl") << box.text();
  const auto result =
      run("basinmesh: 1\nstages:\n"
          "  read: { type: readers.grdecl, params: { path: in.grdecl } }\n"
          "  write: { type: writers.grdecl, in: { mesh: read.mesh }, params: { path: out.grdecl } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  std::string all;
  for (const auto& m : result.stages[0].messages) all += m + "\n";
  EXPECT_NE(all.find("SPECGRID 2 x 2 x 2, 8 of 8 cells active, 1 faults (1 FAULTS records)"), std::string::npos) << all;
  EXPECT_NE(all.find("7 hexahedra, 1 wedges"), std::string::npos) << all;
  EXPECT_NE(all.find("skipped keywords: PINCH"), std::string::npos) << all;
  EXPECT_NE(all.find("3 horizons"), std::string::npos) << all;
  EXPECT_TRUE(fs::exists(dir_ / "out.grdecl"));
}

TEST_F(GrdeclStages, AFailingWriteLeavesNoFile) {
  test::BoxGrid box(1, 1, 1);
  std::ofstream(dir_ / "in.grdecl") << box.text();
  // A mesh from VTK's side would lack i, j, k; here: a reader output stripped by nothing, so fake it
  // with a bad path instead (below a file, where no folder can be made).
  std::ofstream(dir_ / "plain") << "a file, not a folder";
  const auto result =
      run("basinmesh: 1\nstages:\n"
          "  read: { type: readers.grdecl, params: { path: in.grdecl } }\n"
          "  write: { type: writers.grdecl, in: { mesh: read.mesh }, params: { path: plain/out.grdecl } }\n");
  EXPECT_NE(result.status, StageStatus::ok);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "plain"));
}

}  // namespace
}  // namespace basinmesh::grdecl
