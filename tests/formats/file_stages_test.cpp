// The kernel's stage plumbing for the file formats: FileReader and FileWriter
// (path, cancellation, progress, the read/wrote line), CellCounts, join and
// enum choice parameters.
#include <basinmesh/atomic_file.hpp>
#include <basinmesh/data/volume_mesh.hpp>
#include <basinmesh/file_stages.hpp>
#include <basinmesh/strings.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

class FakeContext final : public RunContext {
 public:
  Params params_;
  std::vector<std::string> log;  // "info: ...", "warn: ...", "progress 1", "out mesh"
  bool cancel = false;

  std::string_view stage_id() const override { return "test.stage"; }
  const Params& params() const override { return params_; }
  int threads() const override { return 1; }
  std::vector<std::shared_ptr<const Data>> inputs(std::string_view) const override { return {}; }
  std::vector<std::string> input_sources(std::string_view) const override { return {}; }
  void output(std::string_view port, std::shared_ptr<const Data>) override {
    log.push_back("out " + std::string(port));
  }
  void info(std::string_view m) override { log.push_back("info: " + std::string(m)); }
  void warn(std::string_view m) override { log.push_back("warn: " + std::string(m)); }
  void progress(double f) override { log.push_back("progress " + std::to_string(static_cast<int>(f * 100))); }
  bool cancelled() const override { return cancel; }
};

enum class Shade : std::uint8_t { light, dark };

const EnumChoices<Shade>& shades() {
  static const EnumChoices<Shade> choices{{"light", Shade::light}, {"dark", Shade::dark}};
  return choices;
}

class Reader final : public FileReader {
 public:
  static StageDescriptor describe() {
    return descriptor("readers.test", "A test file", "Reads nothing.", "the .t file", {"Test", {".t"}, nullptr},
                      "beside its .u")
        .output<VolumeMesh>("mesh", "the mesh")
        .choice_param("shade", shades(), Shade::dark, "light or dark");
  }
  int reads = 0;

 protected:
  std::string read(RunContext& ctx, const std::filesystem::path& path) override {
    ++reads;
    ctx.warn("a note on " + path.filename().string());
    VolumeMesh mesh;
    ctx.out("mesh", std::move(mesh));
    return std::string("3 things, ") + (ctx.params().choice("shade", shades()) == Shade::dark ? "dark" : "light");
  }
};

class Writer final : public FileWriter {
 public:
  static StageDescriptor describe() {
    return descriptor("writers.test", "A test file", "Writes one line.", "the .t file", {"Test", {".t"}, nullptr});
  }

 protected:
  std::string write(RunContext&, const std::filesystem::path& path) override {
    AtomicFile::write(path, "one line\n");
    return "1 line";
  }
  std::string shown_path(const std::filesystem::path& path) const override { return path.stem().string() + ".*"; }
};

TEST(FileStages, DescriptorsCarryThePathParameterAndTheFormat) {
  const auto r = Reader::describe();
  EXPECT_EQ(r.id(), "readers.test");
  EXPECT_EQ(r.doc(), "Reads nothing.");
  ASSERT_NE(r.param("path"), nullptr);
  EXPECT_EQ(r.param("path")->type, ParamType::path);
  EXPECT_EQ(r.param("path")->doc, "the .t file to read (beside its .u)");
  EXPECT_EQ(r.params().front().name, "path");
  ASSERT_NE(r.format(), nullptr);
  EXPECT_EQ(r.format()->extensions, std::vector<std::string>{".t"});
  const auto* shade = r.param("shade");
  ASSERT_NE(shade, nullptr);
  EXPECT_EQ(shade->type, ParamType::choice);
  EXPECT_EQ(shade->choices, (std::vector<std::string>{"light", "dark"}));
  EXPECT_EQ(format_value(*shade->default_value), "dark");

  const auto w = Writer::describe();
  EXPECT_EQ(w.param("path")->doc, "the .t file to write (replaced whole, never left half-written)");
}

TEST(FileStages, ReaderSaysWhatItReadAndReportsProgress) {
  FakeContext ctx;
  ctx.params_.set("path", std::string("/data/a.t"));
  ctx.params_.set("shade", std::string("light"));
  Reader reader;
  reader.run(ctx);
  EXPECT_EQ(ctx.log, (std::vector<std::string>{"warn: a note on a.t", "out mesh",
                                               "info: read /data/a.t: 3 things, light", "progress 100"}));
}

TEST(FileStages, ReaderStopsWhenCancelled) {
  FakeContext ctx;
  ctx.params_.set("path", std::string("/data/a.t"));
  ctx.params_.set("shade", std::string("dark"));
  ctx.cancel = true;
  Reader reader;
  EXPECT_THROW(reader.run(ctx), Cancelled);
  EXPECT_EQ(reader.reads, 0);
  EXPECT_TRUE(ctx.log.empty());
}

TEST(FileStages, WriterWritesThroughATemporaryAndSaysWhatItWrote) {
  const test::TempDir dir;
  FakeContext ctx;
  ctx.params_.set("path", (dir / "sub" / "out.t").string());
  Writer writer;
  writer.run(ctx);
  EXPECT_EQ(ctx.log, (std::vector<std::string>{"progress 100", "info: wrote out.*: 1 line"}));
  std::ifstream in(dir / "sub" / "out.t");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "one line");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1U);  // no temporary left
}

TEST(FileStages, WriterWritesNothingWhenCancelled) {
  const test::TempDir temp;
  const auto dir = temp / "out";  // a folder the writer would create
  FakeContext ctx;
  ctx.params_.set("path", (dir / "out.t").string());
  ctx.cancel = true;
  Writer writer;
  EXPECT_THROW(writer.run(ctx), Cancelled);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(EnumChoices, NamesAndValues) {
  EXPECT_EQ(shades().value("dark"), Shade::dark);
  EXPECT_EQ(shades().name(Shade::light), "light");
  EXPECT_THROW((void)shades().value("grey"), std::invalid_argument);
  Params params;
  params.set("shade", std::string("light"));
  EXPECT_EQ(params.choice("shade", shades()), Shade::light);
}

TEST(CellCounts, CountsAndDescribesEveryType) {
  VolumeMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.add_point({static_cast<double>(i), 0.0, 0.0});
  mesh.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  mesh.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  mesh.add_cell(CellType::wedge, {0, 1, 2, 3, 4, 5});
  mesh.add_cell(CellType::tetra, {0, 1, 2, 3});
  const auto counts = mesh.cell_counts();
  EXPECT_EQ(counts.hexahedra, 2U);
  EXPECT_EQ(counts.wedges, 1U);
  EXPECT_EQ(counts.pyramids, 0U);
  EXPECT_EQ(counts.tetrahedra, 1U);
  EXPECT_EQ(counts.total(), 4U);
  EXPECT_EQ(counts.describe(), "2 hexahedra, 1 wedges, 0 pyramids, 1 tetrahedra");
  EXPECT_EQ(counts.describe("prisms"), "2 hexahedra, 1 prisms, 0 pyramids, 1 tetrahedra");
  EXPECT_EQ(VolumeMesh{}.cell_counts().describe(), "0 hexahedra, 0 wedges, 0 pyramids, 0 tetrahedra");
}

TEST(Join, SeparatesItems) {
  EXPECT_EQ(join(std::vector<std::string>{}, ", "), "");
  EXPECT_EQ(join(std::vector<std::string>{"a"}, ", "), "a");
  EXPECT_EQ(join(std::vector<std::string>{"a", "b", "c"}, ", "), "a, b, c");
  const std::vector<std::filesystem::path> paths{"x/a", "b"};
  EXPECT_EQ(join(paths, "; ", [](const std::filesystem::path& p) { return p.string(); }), "x/a; b");
}

}  // namespace
}  // namespace basinmesh
