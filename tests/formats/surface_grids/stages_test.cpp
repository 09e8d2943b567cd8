// The stages as users run them: loaded from the build's plugin folder by a
// Session, identified on the real files' first bytes, run in workflows.
#include "grid_test_support.hpp"
#include "workflow_test.hpp"

#include <basinmesh/executor.hpp>
#include <basinmesh/plugin_loader.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/validator.hpp>
#include <basinmesh/workflow.hpp>

#include <map>
#include <set>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kReaders{"readers.irap_binary",   "readers.irap_ascii",   "readers.zmap",
                                        "readers.zmap_polygons", "readers.polygons_xyz", "readers.polygons_csv"};

class SurfaceGridStages : public test::WorkflowTest {};

TEST_F(SurfaceGridStages, DescribeThemselves) {
  const std::map<std::string, std::vector<std::string>> extensions{
      {"readers.irap_binary", {".gri", ".irapbin"}}, {"readers.irap_ascii", {".fgr", ".irap", ".irapasc"}},
      {"readers.zmap", {".zmap", ".dat"}},           {"readers.zmap_polygons", {".zmap", ".dat"}},
      {"readers.polygons_xyz", {".xyz", ".pol"}},    {"readers.polygons_csv", {".csv"}},
      {"writers.polygons_xyz", {".xyz", ".pol"}}};
  for (const auto& [id, ext] : extensions) {
    SCOPED_TRACE(id);
    const auto* entry = session.registry().find(id);
    ASSERT_NE(entry, nullptr);
    const auto& d = entry->descriptor;
    ASSERT_NE(d.format(), nullptr);
    EXPECT_EQ(d.format()->extensions, ext);
    EXPECT_EQ(d.param("path")->type, ParamType::path);
    if (id.starts_with("readers.")) {
      EXPECT_NE(d.format()->identify, nullptr);
      ASSERT_NE(d.param("z"), nullptr);
      EXPECT_EQ(d.param("z")->choices, (std::vector<std::string>{"depth", "elevation"}));
      ASSERT_EQ(d.outputs().size(), 1U);
      const bool grid = id == "readers.irap_binary" || id == "readers.irap_ascii" || id == "readers.zmap";
      EXPECT_EQ(d.outputs()[0].name, grid ? "model" : "polylines");
      EXPECT_EQ(d.outputs()[0].type_name, grid ? BasinModel::kTypeName : PolylineSet::kTypeName);
    } else {
      EXPECT_EQ(d.inputs().at(0).type_name, PolylineSet::kTypeName);
    }
  }
}

// Each real file: its own reader says yes, every other reader of this plugin says no.
TEST_F(SurfaceGridStages, IdentifyTellsEveryRealFileApart) {
  SKIP_WITHOUT_SHARED_DATA();
  const std::map<std::string, std::string> owner{
      {"01_topreek_rota.gri", "readers.irap_binary"},
      {"04_basereek_rota.gri", "readers.irap_binary"},
      {"topreek_rota.fgr", "readers.irap_ascii"},
      {"topreek_nonrota.zmap", "readers.zmap"},
      {"zmap_example.zmap", "readers.zmap"},
      {"top_upper_reek_faultpoly.zmap", "readers.zmap_polygons"},
      {"top_upper_reek_faultpoly.xyz", "readers.polygons_xyz"},
      {"top_upper_reek_faultpoly.csv", "readers.polygons_csv"},
      {"reek_sim.grdecl", ""},
  };
  for (const auto& [file, reader] : owner) {
    auto head = test::contents(test::kXtgeoDir / file);
    head.resize(std::min<std::size_t>(head.size(), 4096));
    for (const auto& id : kReaders) {
      const auto got = session.registry().find(id)->descriptor.format()->identify(test::kXtgeoDir / file, head);
      EXPECT_EQ(got, id == reader ? Identification::yes : Identification::no) << file << " by " << id;
    }
  }
}

TEST_F(SurfaceGridStages, ReadAGridAndWriteItAsVtp) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto gri = (test::kXtgeoDir / "01_topreek_rota.gri").string();
  const auto result = run("basinmesh: 1\nstages:\n  read: { type: readers.irap_binary, params: { path: '" + gri +
                          "' } }\n  write: { type: writers.vtp, in: { model: read.model }, params: { path: "
                          "top.vtp } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  ASSERT_EQ(result.stages[0].messages.size(), 1U);
  const auto& message = result.stages[0].messages[0];
  EXPECT_NE(message.find("554 x 451 nodes"), std::string::npos) << message;
  EXPECT_NE(message.find("rotation 140.000015 deg"), std::string::npos) << message;
  EXPECT_NE(message.find("z was depth, negated (z up)"), std::string::npos) << message;
  EXPECT_EQ(files(), std::set<std::string>{"top.vtp"});
}

TEST_F(SurfaceGridStages, ElevationKeepsTheStoredZ) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto zmap = (test::kXtgeoDir / "zmap_example.zmap").string();
  const auto result = run("basinmesh: 1\nstages:\n  read: { type: readers.zmap, params: { path: '" + zmap +
                          "', z: elevation } }\n  write: { type: writers.vtp, in: { model: read.model }, params: "
                          "{ path: e.vtp } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  EXPECT_NE(result.stages[0].messages[0].find("kept as stored (elevation)"), std::string::npos);
}

// The CSV polygons written as xyz are the RMS xyz file, byte for byte.
TEST_F(SurfaceGridStages, CsvPolygonsWrittenAsXyzGiveTheRmsFileBack) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto csv = (test::kXtgeoDir / "top_upper_reek_faultpoly.csv").string();
  const auto result =
      run("basinmesh: 1\nstages:\n  read: { type: readers.polygons_csv, params: { path: '" + csv +
          "' } }\n  write: { type: writers.polygons_xyz, in: { polylines: read.polylines }, params: { path: "
          "p.xyz } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  EXPECT_NE(result.stages[0].messages[0].find("7 polylines, 754 points"), std::string::npos)
      << result.stages[0].messages[0];
  EXPECT_EQ(test::contents(dir_ / "p.xyz"), test::contents(test::kXtgeoDir / "top_upper_reek_faultpoly.xyz"));
}

TEST_F(SurfaceGridStages, ABrokenFileFailsTheRunAndWritesNothing) {
  const auto bad = (test::kSourceDir / "tests" / "corpus" / "irap" / "marker_mismatch.gri").string();
  const auto result = run("basinmesh: 1\nstages:\n  read: { type: readers.irap_binary, params: { path: '" + bad +
                          "' } }\n  write: { type: writers.vtp, in: { model: read.model }, params: { path: "
                          "out.vtp } }\n");
  EXPECT_EQ(result.status, StageStatus::failed);
  EXPECT_EQ(result.failed_stage, "read");
  EXPECT_NE(result.error.find("marker_mismatch.gri:byte 144: expected the end marker 16"), std::string::npos)
      << result.error;
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace basinmesh
