// writers.tsurf and builders.model: written and read back identical, the
// written text checked by the independent scan, a model rebuilt from one .ts
// per surface equal to the Model3d's, and the three stages in workflows.
#include "gocad_reader.hpp"
#include "gocad_test_support.hpp"
#include "model_builder.hpp"
#include "text_scanner.hpp"
#include "tsurf_writer.hpp"
#include "workflow_test.hpp"

#include <basinmesh/executor.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/validator.hpp>
#include <basinmesh/workflow.hpp>

#include <bit>
#include <cstdint>

namespace basinmesh {
namespace {

using test::names;
using test::ringmesh;
namespace fs = std::filesystem;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Every field of two models, coordinates and values bit for bit.
void expect_identical(const BasinModel& a, const BasinModel& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.crs.name, b.crs.name);
  EXPECT_EQ(a.crs.projection, b.crs.projection);
  EXPECT_EQ(a.crs.datum, b.crs.datum);
  EXPECT_EQ(a.crs.axis_names, b.crs.axis_names);
  EXPECT_EQ(a.crs.axis_units, b.crs.axis_units);
  EXPECT_EQ(a.crs.z_was_depth, b.crs.z_was_depth);
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary}) {
    const auto& sa = a.surfaces(role);
    const auto& sb = b.surfaces(role);
    ASSERT_EQ(names(sa), names(sb)) << to_string(role);
    for (std::size_t i = 0; i < sa.size(); ++i) {
      const auto& x = sa[i];
      const auto& y = sb[i];
      SCOPED_TRACE(x.name);
      EXPECT_EQ(x.role, y.role);
      EXPECT_EQ(x.geological_type, y.geological_type);
      ASSERT_EQ(x.mesh.n_vertices(), y.mesh.n_vertices());
      ASSERT_EQ(x.mesh.n_faces(), y.mesh.n_faces());
      ASSERT_EQ(x.mesh.n_edges(), y.mesh.n_edges());
      for (auto v : x.mesh.vertices())
        for (int k = 0; k < 3; ++k) ASSERT_EQ(bits(x.mesh.point(v)[k]), bits(y.mesh.point(v)[k])) << v.idx();
      for (auto f : x.mesh.faces()) {
        std::vector<int> fx, fy;
        for (auto v : x.mesh.fv_range(f)) fx.push_back(v.idx());
        for (auto v : y.mesh.fv_range(f)) fy.push_back(v.idx());
        ASSERT_EQ(fx, fy) << f.idx();
      }
      EXPECT_EQ(x.face_part, y.face_part);
      ASSERT_EQ(x.vertex_arrays.size(), y.vertex_arrays.size());
      for (std::size_t p = 0; p < x.vertex_arrays.size(); ++p) {
        EXPECT_EQ(x.vertex_arrays[p].name, y.vertex_arrays[p].name);
        EXPECT_EQ(x.vertex_arrays[p].components, y.vertex_arrays[p].components);
        ASSERT_EQ(x.vertex_arrays[p].values.size(), y.vertex_arrays[p].values.size());
        for (std::size_t k = 0; k < x.vertex_arrays[p].values.size(); ++k)
          ASSERT_EQ(bits(x.vertex_arrays[p].values[k]), bits(y.vertex_arrays[p].values[k]));
      }
      ASSERT_EQ(x.edge_tag.size(), y.edge_tag.size());
      EXPECT_TRUE(x.edge_tag == y.edge_tag);
    }
  }
}

class TSurfRoundTrip : public test::TempDirTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(TSurfRoundTrip, WrittenAndReadBackIdentical) {
  const auto path = ringmesh(GetParam());
  GOCAD_NEEDS(path);
  const auto model = gocad::read_gocad(path);
  const auto out = dir_ / "model.ts";
  gocad::write_tsurf(model, out);
  const auto back = gocad::read_gocad(out);
  expect_identical(model, back);
  // Once more: the text itself is stable.
  gocad::write_tsurf(back, dir_ / "again.ts");
  EXPECT_EQ(read_file(out), read_file(dir_ / "again.ts"));
}

TEST_P(TSurfRoundTrip, TheScanReadsTheFileValuesBackFromTheText) {
  const auto path = ringmesh(GetParam());
  GOCAD_NEEDS(path);
  const auto in = test::scan_gocad(path);
  gocad::write_tsurf(gocad::read_gocad(path), dir_ / "model.ts");
  const auto out = test::scan_gocad(dir_ / "model.ts");
  EXPECT_EQ(out.triangles, in.triangles);
  EXPECT_EQ(out.vertices, in.vertices);
  // Surfaces kept whole: the same stored (depth) coordinates and property values, bit for bit.
  std::size_t compared = 0;
  for (const auto& o : out.objects) {
    const auto it =
        std::find_if(in.objects.begin(), in.objects.end(), [&](const test::ScanObject& i) { return i.name == o.name; });
    if (it == in.objects.end() || it->vertices != o.vertices) continue;
    ++compared;
    EXPECT_EQ(o.triangles, it->triangles) << o.name;
    EXPECT_EQ(o.properties, it->properties) << o.name;
    EXPECT_EQ(o.parts.size(), it->parts.size()) << o.name;
    for (std::size_t v = 0; v < o.stored.size(); ++v) {
      for (std::size_t k = 0; k < 3; ++k) ASSERT_EQ(bits(o.stored[v][k]), bits(it->stored[v][k])) << o.name << " " << v;
      ASSERT_EQ(o.values[v], it->values[v]) << o.name << " " << v;
    }
  }
  EXPECT_GE(compared, 5U);  // the box of modelA2 and A5 is split, the rest kept whole
}

INSTANTIATE_TEST_SUITE_P(Models, TSurfRoundTrip,
                         ::testing::Values("modelA1.ml", "modelA2.ml", "modelA4.ml", "modelA5.ml"),
                         [](const auto& model) { return model.param.substr(0, model.param.find('.')); });

class TSurfWriter : public test::TempDirTest {};

TEST_F(TSurfWriter, WritesTheGocadKeywords) {
  const auto path = ringmesh("modelA4.ml");
  GOCAD_NEEDS(path);
  const auto model = gocad::read_gocad(path);
  const auto text = gocad::format_tsurf(model, "F1fault");
  EXPECT_EQ(text.rfind("GOCAD TSurf 1\nHEADER {\nname:F1fault\nbasinmesh_role:fault\nbasinmesh_model:modelA4\n}\n", 0),
            0U)
      << text.substr(0, 200);
  for (const auto* key : {"\nZPOSITIVE Depth\n", "\nAXIS_UNIT \"m\" \"m\" \"m\"\n", "\nGEOLOGICAL_TYPE normal_fault\n",
                          "\nPROPERTIES U V model3b_skua_model_H2b_t_plus", "\nESIZES 1 1 1 1 1\n", "\nTFACE\nPVRTX 1 ",
                          "\nTRGL ", "\nEND\n"})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  std::size_t tfaces = 0;
  for (std::size_t at = text.find("\nTFACE\n"); at != std::string::npos; at = text.find("\nTFACE\n", at + 1)) ++tfaces;
  EXPECT_EQ(tfaces, 8U);  // F1fault's eight parts
}

TEST_F(TSurfWriter, OneSurfaceAlone) {
  const auto path = ringmesh("modelA1.ml");
  GOCAD_NEEDS(path);
  const auto model = gocad::read_gocad(path);
  gocad::write_tsurf(model, dir_ / "h1.ts", "h1_model1");
  const auto back = gocad::read_gocad(dir_ / "h1.ts");
  ASSERT_EQ(names(back.horizons), std::vector<std::string>{"h1_model1"});
  EXPECT_TRUE(back.faults.empty() && back.boundaries.empty());
  EXPECT_EQ(back.name, "modelA1");
  EXPECT_EQ(back.horizons[0].mesh.n_faces(), model.horizons[1].mesh.n_faces());
  EXPECT_EQ(back.horizons[0].mesh.point(TriMesh::VertexHandle(0)),
            model.horizons[1].mesh.point(TriMesh::VertexHandle(0)));
}

TEST_F(TSurfWriter, RefusesWhatItCannotWriteAndLeavesNoFile) {
  BasinModel model;
  model.name = "m";
  Surface s;
  s.name = "a";
  for (int i = 0; i < 3; ++i) s.mesh.add_vertex(TriMesh::Point(i, i * i, 0));
  s.mesh.add_face(TriMesh::VertexHandle(0), TriMesh::VertexHandle(1), TriMesh::VertexHandle(2));
  s.vertex_arrays.push_back({"throw", 1, {1.0, 2.0}});  // 2 values for 3 vertices
  model.horizons.push_back(s);
  EXPECT_THROW(gocad::write_tsurf(model, dir_ / "bad.ts"), std::invalid_argument);
  model.horizons[0].vertex_arrays.clear();
  EXPECT_THROW(gocad::write_tsurf(model, dir_ / "bad.ts", "b"), std::invalid_argument);  // no surface b
  model.horizons[0].name = "two\nlines";
  EXPECT_THROW(gocad::write_tsurf(model, dir_ / "bad.ts"), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir_));
  // A surface made elsewhere, without parts or tags, writes and reads back.
  model.horizons[0].name = "a";
  gocad::write_tsurf(model, dir_ / "ok.ts");
  const auto back = gocad::read_gocad(dir_ / "ok.ts");
  ASSERT_EQ(back.horizons.size(), 1U);
  EXPECT_EQ(back.horizons[0].mesh.n_faces(), 1U);
  EXPECT_EQ(back.horizons[0].face_part, std::vector<std::int32_t>{0});
}

// ----------------------------------------------------------------------------------- builders.model

class ModelBuilder : public test::TempDirTest {};

TEST_F(ModelBuilder, OneTsPerSurfaceGivesBackTheModel3d) {
  const auto path = ringmesh("modelA2.ml");
  GOCAD_NEEDS(path);
  const auto model = gocad::read_gocad(path);
  std::vector<BasinModel> parts;
  std::vector<SurfaceRole> roles;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model.surfaces(role)) {
      const auto file = dir_ / (s.name + ".ts");
      gocad::write_tsurf(model, file, s.name);
      parts.push_back(gocad::read_gocad(file));
      roles.push_back(role);
    }
  std::vector<const BasinModel*> inputs;
  for (const auto& p : parts) inputs.push_back(&p);
  gocad::BuildReport report;
  const auto built = gocad::build_model(inputs, roles, "modelA2", &report);
  expect_identical(model, built);
  EXPECT_EQ(report.borders.untagged[0], 0U);
  EXPECT_TRUE(report.warnings.empty());
}

TEST_F(ModelBuilder, RolesComeFromTheWorkflowNotTheFiles) {
  const auto path = ringmesh("modelA1.ml");
  GOCAD_NEEDS(path);
  const auto model = gocad::read_gocad(path);
  // h2 given as a "fault": h1 and h3 keep the given order, their borders on the box sides.
  std::vector<const BasinModel*> inputs;
  std::vector<BasinModel> parts;
  for (const auto* name : {"h3_model1", "h2_model1", "h1_model1", "Left", "Right", "Back", "Front"}) {
    gocad::write_tsurf(model, dir_ / "s.ts", name);
    parts.push_back(gocad::read_gocad(dir_ / "s.ts"));
  }
  for (const auto& p : parts) inputs.push_back(&p);
  using R = SurfaceRole;
  const auto built = gocad::build_model(
      inputs, {R::horizon, R::fault, R::horizon, R::boundary, R::boundary, R::boundary, R::boundary});
  EXPECT_EQ(names(built.horizons), (std::vector<std::string>{"h3_model1", "h1_model1"}));
  EXPECT_EQ(names(built.faults), std::vector<std::string>{"h2_model1"});
  EXPECT_EQ(built.name, "modelA1");
  for (const auto& h : built.horizons)
    for (auto e : h.mesh.edges())
      if (h.mesh.is_boundary(e)) {
        const auto& tag = h.edge_tag[static_cast<std::size_t>(e.idx())];
        EXPECT_TRUE(tag.tagged() && tag.role == SurfaceRole::boundary) << h.name << " edge " << e.idx();
      }
}

TEST(ModelBuilderErrors, ListsMustAgreeAndUnitsMatch) {
  BasinModel a, b;
  a.name = "a";
  b.name = "b";
  b.crs.axis_units = {"ft", "ft", "ft"};
  EXPECT_THROW(gocad::build_model({&a}, {SurfaceRole::horizon, SurfaceRole::fault}), std::invalid_argument);
  EXPECT_THROW(gocad::build_model({}, {}), std::invalid_argument);
  EXPECT_THROW(gocad::build_model({&a, &b}, {SurfaceRole::horizon, SurfaceRole::fault}), std::invalid_argument);
  EXPECT_EQ(gocad::parse_role("boundary"), SurfaceRole::boundary);
  EXPECT_THROW(gocad::parse_role("layer"), std::invalid_argument);
}

// ------------------------------------------------------------------------------------------- stages

class GocadStages : public test::WorkflowTest {};

TEST_F(GocadStages, DescribeThemselves) {
  const auto& reader = descriptor_of("readers.gocad");
  EXPECT_EQ(reader.output("model")->type_name, BasinModel::kTypeName);
  EXPECT_EQ(reader.param("path")->type, ParamType::path);
  ASSERT_NE(reader.format(), nullptr);
  EXPECT_EQ(reader.format()->extensions, (std::vector<std::string>{".ts", ".ml"}));
  EXPECT_EQ(reader.format()->identify("x.ml", "GOCAD Model3d 1\n"), Identification::yes);
  const auto& writer = descriptor_of("writers.tsurf");
  EXPECT_EQ(writer.input("model")->type_name, BasinModel::kTypeName);
  EXPECT_EQ(writer.format()->extensions, std::vector<std::string>{".ts"});
  const auto& builder = descriptor_of("builders.model");
  EXPECT_TRUE(builder.input("models")->list);
  EXPECT_EQ(builder.param("roles")->choices, (std::vector<std::string>{"horizon", "fault", "boundary"}));
}

TEST_F(GocadStages, ReadWriteAndBuildInWorkflows) {
  const auto path = ringmesh("modelA1.ml");
  GOCAD_NEEDS(path);
  auto result =
      run("basinmesh: 1\nstages:\n"
          "  read: { type: readers.gocad, params: { path: '" +
          path.string() +
          "' } }\n"
          "  all: { type: writers.tsurf, in: { model: read.model }, params: { path: all.ts } }\n"
          "  h1: { type: writers.tsurf, in: { model: read.model }, params: { path: h1.ts, surface: h1_model1 } }\n"
          "  left: { type: writers.tsurf, in: { model: read.model }, params: { path: left.ts, surface: Left } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  ASSERT_FALSE(result.stages[0].messages.empty());
  const auto& info = result.stages[0].messages[0];
  for (const auto* part : {"5 horizons top to bottom (Top, h1_model1, h2_model1, h3_model1, Bottom)", "0 faults",
                           "4 boundaries (Back, Front, Left, Right)", "horizons 746 tagged / 0 untagged",
                           "axes X Y Z in m m m", "ZPOSITIVE Depth"})
    EXPECT_NE(info.find(part), std::string::npos) << part << " in " << info;
  EXPECT_TRUE(fs::exists(dir_ / "all.ts") && fs::exists(dir_ / "h1.ts") && fs::exists(dir_ / "left.ts"));

  result =
      run("basinmesh: 1\nstages:\n"
          "  h1: { type: readers.gocad, params: { path: h1.ts } }\n"
          "  left: { type: readers.gocad, params: { path: left.ts } }\n"
          "  build: { type: builders.model, in: { models: [h1.model, left.model] }, params: { roles: [horizon, "
          "boundary] } }\n"
          "  write: { type: writers.tsurf, in: { model: build.model }, params: { path: built.ts } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  const auto built = gocad::read_gocad(dir_ / "built.ts");
  EXPECT_EQ(names(built.horizons), std::vector<std::string>{"h1_model1"});
  EXPECT_EQ(names(built.boundaries), std::vector<std::string>{"Left"});
  std::size_t on_left = 0;
  for (const auto& t : built.horizons[0].edge_tag) on_left += t == BorderTag{SurfaceRole::boundary, 0} ? 1 : 0;
  EXPECT_GT(on_left, 0U);

  // One role per input, or the run fails saying so.
  result =
      run("basinmesh: 1\nstages:\n"
          "  h1: { type: readers.gocad, params: { path: h1.ts } }\n"
          "  build: { type: builders.model, in: { models: [h1.model] }, params: { roles: [horizon, fault] } }\n");
  EXPECT_EQ(result.status, StageStatus::failed);
  EXPECT_NE(result.error.find("roles lists 2 roles for 1"), std::string::npos) << result.error;
}

TEST_F(GocadStages, ABrokenFileFailsTheRunWithItsLine) {
  const auto bad = dir_ / "bad.ts";
  std::ofstream(bad) << "GOCAD TSurf 1\nVRTX 1 0 0 0\nTRGL 1 2 3\nEND\n";
  const auto result = run("basinmesh: 1\nstages:\n  read: { type: readers.gocad, params: { path: bad.ts } }\n");
  EXPECT_EQ(result.status, StageStatus::failed);
  EXPECT_NE(result.error.find(bad.string() + ":3: expected the id of a vertex defined before in TRGL, found '2'"),
            std::string::npos)
      << result.error;
}

}  // namespace
}  // namespace basinmesh
