// readers.msh / writers.msh: round trips bit for bit, Gmsh's node order in the
// file (read independently from the text), physical groups, foreign files
// (sparse tags, unordered elements, lines, parametric nodes), the bad-input
// corpus, no file left behind on failure, and the stages through the kernel.
#include "msh.hpp"
#include "expect_identification.hpp"
#include "mesh_expect.hpp"
#include "mesh_samples.hpp"
#include "workflow_test.hpp"

#include <basinmesh/executor.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/validator.hpp>
#include <parse_error.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

class Msh : public test::TempDirTest {};

// Lines of the $Elements section as integer rows (a scan independent of the reader).
std::vector<std::vector<std::int64_t>> element_rows(const std::string& text) {
  std::vector<std::vector<std::int64_t>> rows;
  const auto begin = text.find("$Elements\n"), end = text.find("$EndElements");
  std::istringstream in(text.substr(begin + 10, end - begin - 10));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::int64_t> row;
    std::int64_t v;
    while (words >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

TEST_F(Msh, MixedMeshRoundTripsBitForBit) {
  const auto mesh = test::mixed_mesh();
  write_msh(mesh, dir_ / "mixed.msh");
  MshReadNotes notes;
  const auto back = read_msh(dir_ / "mixed.msh", &notes);
  test::expect_same_mesh(back, mesh);
  EXPECT_TRUE(notes.messages.empty()) << notes.messages.front();
  EXPECT_EQ(files(), std::set<std::string>{"mixed.msh"});
}

// Nodes and elements are formatted in chunks of 32768 side by side: the bytes do not depend on the thread
// count, and the file reads back as the mesh.
TEST_F(Msh, SameBytesWhateverTheThreadCount) {
  const auto mesh = test::hex_block(40, 30, 30);  // 36000 hexahedra, 39401 nodes: more than one chunk
  std::string first;
  for (const int threads : {1, 2, 3}) {
    MshWriteOptions options;
    options.threads = threads;
    write_msh(mesh, dir_ / "block.msh", options);
    const auto text = test::contents(dir_ / "block.msh");
    if (threads == 1) {
      first = text;
      test::expect_same_mesh(read_msh(dir_ / "block.msh"), mesh);
    }
    EXPECT_EQ(text, first) << threads << " threads";
  }
}

TEST_F(Msh, BlocksRoundTrip) {
  for (const auto& mesh : {test::hex_block(4, 3, 2), test::tetrahedralize(test::hex_block(3, 2, 2))}) {
    write_msh(mesh, dir_ / "block.msh");
    test::expect_same_mesh(read_msh(dir_ / "block.msh"), mesh);
  }
}

TEST_F(Msh, WithoutLayersOneVolumeGroupAndNoArray) {
  auto mesh = test::hex_block(2, 2, 1);
  mesh.cell_data.clear();
  write_msh(mesh, dir_ / "m.msh");
  const auto text = test::contents(dir_ / "m.msh");
  EXPECT_NE(text.find("3 1 \"volume\"\n"), std::string::npos);
  test::expect_same_mesh(read_msh(dir_ / "m.msh"), mesh);
}

TEST_F(Msh, FileHoldsGmshNodeOrderAndGroups) {
  const auto mesh = test::mixed_mesh();
  write_msh(mesh, dir_ / "mixed.msh");
  const auto text = test::contents(dir_ / "mixed.msh");
  EXPECT_TRUE(text.starts_with("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"));
  EXPECT_NE(text.find("3 1 \"layer_1\"\n3 2 \"layer_2\"\n2 1 \"H1\"\n2 2 \"F1\"\n2 3 \"boundary\"\n2 4 \"unused\"\n"
                      "2 5 \"untagged_faces\"\n"),
            std::string::npos);
  // Element tag c + 1 holds cell c; the prism's nodes are the wedge's 0 2 1 3 5 4 (node tags = index + 1).
  std::map<std::int64_t, std::vector<std::int64_t>> by_tag;
  std::map<std::int64_t, int> type_of;
  const auto rows = element_rows(text);
  for (std::size_t r = 1; r < rows.size();) {
    const auto& header = rows[r];  // dim entity type count
    for (std::int64_t i = 0; i < header[3]; ++i) {
      const auto& e = rows[r + 1 + static_cast<std::size_t>(i)];
      by_tag[e[0]] = std::vector<std::int64_t>(e.begin() + 1, e.end());
      type_of[e[0]] = static_cast<int>(header[2]);
    }
    r += 1 + static_cast<std::size_t>(header[3]);
  }
  ASSERT_EQ(by_tag.size(), 8U);
  EXPECT_EQ(type_of[1], 5);
  EXPECT_EQ(type_of[2], 6);
  EXPECT_EQ(type_of[3], 7);
  EXPECT_EQ(type_of[4], 4);
  EXPECT_EQ(type_of[5], 3);
  EXPECT_EQ(type_of[7], 2);
  EXPECT_EQ(by_tag[1], (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(by_tag[2], (std::vector<std::int64_t>{2, 9, 3, 6, 10, 7}));  // wedge 1 2 8 5 6 9, 1-based, 0 2 1 3 5 4
  EXPECT_EQ(by_tag[3], (std::vector<std::int64_t>{5, 6, 7, 8, 11}));
  EXPECT_EQ(by_tag[4], (std::vector<std::int64_t>{5, 11, 8, 12}));
}

TEST_F(Msh, ShortestExactNumbers) {
  VolumeMesh mesh;
  const double values[] = {0.1, 1e-300, -0.0, 5e-324, 1.7976931348623157e308, 459621.0512345678};
  for (double v : values) mesh.add_point({v, -v, v / 3});
  write_msh(mesh, dir_ / "p.msh");
  const auto text = test::contents(dir_ / "p.msh");
  EXPECT_NE(text.find("\n0.1 -0.1 0.03333333333333333\n"), std::string::npos);
  EXPECT_NE(text.find("\n-0 0 -0\n"), std::string::npos);
  EXPECT_NE(text.find("\n5e-324 -5e-324 0\n"), std::string::npos);
  EXPECT_TRUE(test::same_bits(read_msh(dir_ / "p.msh").points, mesh.points));
}

TEST_F(Msh, ForeignFeatures) {
  // Sparse node tags in two blocks (one parametric), elements out of tag order, a line and a point,
  // groups not named layer_*, an unnamed surface group, an ignored section, two time steps.
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Comments\nanything $Nodes\n$EndComments\n"
      "$PhysicalNames\n2\n3 7 \"rock\"\n2 9 \"wall\"\n$EndPhysicalNames\n"
      "$Entities\n1 1 2 1\n"
      "1 0 0 0 0\n"
      "1 0 0 0 1 0 0 0 2 1 -2\n"
      "1 0 0 0 1 1 0 1 9 0\n"
      "2 0 0 0 1 0 1 1 4 0\n"
      "1 0 0 0 1 1 1 1 7 0\n"
      "$EndEntities\n"
      "$Nodes\n2 4 10 400\n"
      "2 1 1 2\n400\n10\n0 1 0 0.5 0.5\n0 0 0 0 0\n"
      "3 1 0 2\n30\n20\n0 0 1\n1 0 0\n$EndNodes\n"
      "$Elements\n4 4 3 90\n"
      "3 1 4 1\n90 10 20 400 30\n"
      "2 1 2 1\n50 10 400 20\n"
      "2 2 2 1\n40 10 30 400\n"
      "1 1 1 1\n3 10 20\n"
      "$EndElements\n"
      "$ElementData\n1\n\"q\"\n1\n0.0\n3\n0\n1\n1\n90 2.5\n$EndElementData\n"
      "$ElementData\n1\n\"q\"\n1\n1.0\n3\n1\n1\n1\n90 3.5\n$EndElementData\n";
  MshReadNotes notes;
  const auto mesh = parse_msh(text, "foreign.msh", &notes);
  // Points in tag order 10 20 30 400.
  EXPECT_EQ(mesh.points, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0}));
  EXPECT_EQ(mesh.connectivity, (std::vector<MeshIndex>{0, 1, 3, 2}));
  // Faces in tag order: 40 (surface 2, unnamed group 4), 50 (surface 1, "wall").
  EXPECT_EQ(mesh.face_connectivity, (std::vector<MeshIndex>{0, 2, 3, 0, 3, 1}));
  EXPECT_EQ(mesh.face_tag_names, (std::vector<std::string>{"physical_4", "wall"}));
  EXPECT_EQ(mesh.face_tag, (std::vector<std::int32_t>{0, 1}));
  ASSERT_EQ(mesh.cell_data.size(), 2U);
  EXPECT_EQ(mesh.cell_data[0].name, "physical");
  EXPECT_EQ(mesh.cell_data[0].values, std::vector<double>{7});
  EXPECT_EQ(mesh.cell_data[1].name, "q");
  EXPECT_EQ(mesh.cell_data[1].values, std::vector<double>{2.5});
  EXPECT_EQ(notes.skipped_lines, 1U);
  EXPECT_EQ(notes.messages.size(), 2U);  // $Comments, the second time step of q
}

TEST_F(Msh, CorpusOfBadFiles) {
  // binary.msh is a binary MSH header with nothing after it.
  const auto cases = test::run_corpus(
      "msh", ".msh", [](const fs::path& file) { (void)parse_msh(test::contents(file), file.filename()); });
  EXPECT_GE(cases, 15U);
}

MshWriteOptions binary_options() {
  MshWriteOptions options;
  options.binary = true;
  return options;
}

TEST_F(Msh, BinaryReadsBackAsTheAsciiFileDoes) {
  auto no_layer = test::hex_block(2, 1, 1);
  no_layer.cell_data.clear();
  const std::pair<const char*, VolumeMesh> meshes[] = {{"mixed", test::mixed_mesh()},
                                                       {"block", test::hex_block(3, 2, 2)},
                                                       {"tets", test::tetrahedralize(test::hex_block(2, 2, 1))},
                                                       {"no_layer", no_layer},
                                                       {"empty", VolumeMesh{}}};
  for (const auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    const auto ascii = dir_ / (std::string(name) + ".msh"), binary = dir_ / (std::string(name) + "_binary.msh");
    const auto ascii_summary = write_msh(mesh, ascii);
    const auto binary_summary = write_msh(mesh, binary, binary_options());
    EXPECT_EQ(binary_summary.volume_entities, ascii_summary.volume_entities);
    EXPECT_EQ(binary_summary.physical_groups, ascii_summary.physical_groups);
    EXPECT_EQ(binary_summary.bytes, fs::file_size(binary));
    MshReadNotes ascii_notes, binary_notes;
    const auto from_ascii = read_msh(ascii, &ascii_notes);
    const auto from_binary = read_msh(binary, &binary_notes);
    test::expect_same_mesh(from_binary, from_ascii);
    test::expect_same_mesh(from_binary, mesh);
    EXPECT_EQ(binary_notes.messages, ascii_notes.messages);
  }
}

TEST_F(Msh, BinaryFileLayout) {
  const auto mesh = test::mixed_mesh();
  write_msh(mesh, dir_ / "b.msh", binary_options());
  const auto text = test::contents(dir_ / "b.msh");
  constexpr char kHeader[] = "$MeshFormat\n4.1 1 8\n\x01\0\0\0\n$EndMeshFormat\n";
  EXPECT_TRUE(text.starts_with(std::string_view(kHeader, sizeof kHeader - 1)));
  // Physical names and the section markers stay text.
  EXPECT_NE(text.find("$PhysicalNames\n7\n3 1 \"layer_1\"\n"), std::string::npos);
  for (const char* marker : {"\n$EndEntities\n$Nodes\n", "\n$EndNodes\n$Elements\n", "\n$EndElements\n"})
    EXPECT_NE(text.find(marker), std::string::npos) << marker;
  // $Nodes: 1 block, nodes, tags 1..n as size_t, then the block header and every coordinate.
  const auto nodes = text.find("$Nodes\n") + 7;
  std::uint64_t header[4];
  std::memcpy(header, text.data() + nodes, sizeof header);
  EXPECT_EQ(header[0], 1U);
  EXPECT_EQ(header[1], mesh.point_count());
  EXPECT_EQ(header[2], 1U);
  EXPECT_EQ(header[3], mesh.point_count());
  std::vector<double> xyz(mesh.points.size());
  const auto coordinates = nodes + 32 + 12 + 8 + 8 * mesh.point_count();
  std::memcpy(xyz.data(), text.data() + coordinates, xyz.size() * sizeof(double));
  EXPECT_EQ(xyz, mesh.points);
}

TEST_F(Msh, TruncatedBinaryFilesFailCleanly) {
  write_msh(test::mixed_mesh(), dir_ / "b.msh", binary_options());
  const auto text = test::contents(dir_ / "b.msh");
  for (std::size_t size = 0; size < text.find("$EndElements"); size += 7) {
    SCOPED_TRACE(size);
    EXPECT_THROW((void)parse_msh(std::string_view(text).substr(0, size), "cut.msh"), ParseError);
  }
}

TEST_F(Msh, Identify) {
  test::expect_identification(identify_msh, Identification::yes,
                              {{"a.msh", "$MeshFormat\n4.1 0 8\n"}, {"a.txt", "\xEF\xBB\xBF\n$MeshFormat\n"}});
  test::expect_identification(identify_msh, Identification::unknown, {{"a.msh", "$NOD\n3\n"}, {"a.msh", ""}});
  test::expect_identification(identify_msh, Identification::no, {{"a.ts", "GOCAD TSurf 1\n"}, {"a.vtu", "<?xml"}});
}

TEST_F(Msh, InconsistentMeshesWriteNothing) {
  const auto expect_invalid = [&](VolumeMesh mesh, const std::string& part) {
    try {
      write_msh(mesh, dir_ / "bad.msh");
      ADD_FAILURE() << "no error for " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  auto mesh = test::mixed_mesh();
  mesh.face_connectivity.push_back(0);
  mesh.face_offsets.back() += 1;  // a 4-node face... then a 5-node one
  mesh.face_connectivity.push_back(0);
  mesh.face_offsets.back() += 1;
  expect_invalid(mesh, "face 3 has 5 nodes");
  mesh = test::mixed_mesh();
  mesh.face_tag_names[1] = "F\"1";
  expect_invalid(mesh, "double quote");
  mesh = test::mixed_mesh();
  mesh.face_tag_names[1] = "untagged_faces";
  expect_invalid(mesh, "untagged_faces");
  mesh = test::mixed_mesh();
  mesh.cell_data[0].values[2] = std::nan("");
  expect_invalid(mesh, "cell 2 has the layer nan");
  mesh = test::mixed_mesh();
  mesh.connectivity[3] = 12;
  expect_invalid(mesh, "connectivity[3] = 12");
  mesh = test::mixed_mesh();
  mesh.cell_data[1].values.pop_back();
  expect_invalid(mesh, "'quality' has 3 values");
  EXPECT_TRUE(files().empty());
}

TEST_F(Msh, UnwritableTargetLeavesNothing) {
  test::write_text(dir_ / "plain", "a file, not a folder");
  EXPECT_THROW(write_msh(test::mixed_mesh(), dir_ / "plain" / "m.msh"), std::runtime_error);
  EXPECT_EQ(files(), std::set<std::string>{"plain"});
  fs::remove(dir_ / "plain");
  test::write_text(dir_ / "old.msh", "old");
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {  // root writes anyway
    EXPECT_THROW(write_msh(test::mixed_mesh(), dir_ / "old.msh"), std::runtime_error);
    EXPECT_EQ(test::contents(dir_ / "old.msh"), "old");
  }
  fs::permissions(dir_, fs::perms::owner_all);
}

TEST_F(Msh, NoDataOption) {
  MshWriteOptions options;
  options.data = false;
  write_msh(test::mixed_mesh(), dir_ / "m.msh", options);
  const auto back = read_msh(dir_ / "m.msh");
  EXPECT_TRUE(back.point_data.empty());
  ASSERT_EQ(back.cell_data.size(), 1U);
  EXPECT_EQ(back.cell_data[0].name, "layer");
}

// ------------------------------------------------------------------------------------------- stages
class MshStages : public test::WorkflowWithTestingPluginsTest {};

TEST_F(MshStages, DescribeThemselves) {
  const auto& reader = descriptor_of("readers.msh");
  EXPECT_EQ(reader.output("mesh")->type_name, VolumeMesh::kTypeName);
  EXPECT_EQ(reader.param("path")->type, ParamType::path);
  EXPECT_EQ(reader.format()->extensions, std::vector<std::string>{".msh"});
  EXPECT_EQ(reader.format()->identify("x.msh", "$MeshFormat\n"), Identification::yes);
  const auto& writer = descriptor_of("writers.msh");
  EXPECT_EQ(writer.input("mesh")->type_name, VolumeMesh::kTypeName);
  EXPECT_EQ(writer.format()->name, "Gmsh MSH 4.1");
}

TEST_F(MshStages, WriteThenReadInAWorkflow) {
  const auto result =
      run("basinmesh: 1\nstages:\n"
          "  mesh: { type: testing.mesh, params: { cells: 3 } }\n"
          "  write: { type: writers.msh, in: { mesh: mesh.mesh }, params: { path: m.msh } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  ASSERT_EQ(result.stages[1].messages.size(), 1U);
  EXPECT_NE(result.stages[1].messages[0].find("16 nodes, 3 cells (3 hexahedra"), std::string::npos)
      << result.stages[1].messages[0];
  EXPECT_NE(result.stages[1].messages[0].find("in 2 volume entities"), std::string::npos);
  const auto again =
      run("basinmesh: 1\nstages:\n"
          "  read: { type: readers.msh, params: { path: m.msh } }\n"
          "  write: { type: writers.msh, in: { mesh: read.mesh }, params: { path: n.msh } }\n");
  ASSERT_EQ(again.status, StageStatus::ok) << again.error;
  EXPECT_NE(again.stages[0].messages[0].find("16 points, 3 cells (3 hexahedra"), std::string::npos)
      << again.stages[0].messages[0];
  EXPECT_EQ(test::contents(dir_ / "m.msh"), test::contents(dir_ / "n.msh"));
}

TEST_F(MshStages, BinaryInAWorkflow) {
  const auto result =
      run("basinmesh: 1\nstages:\n"
          "  mesh: { type: testing.mesh, params: { cells: 3 } }\n"
          "  ascii: { type: writers.msh, in: { mesh: mesh.mesh }, params: { path: a.msh } }\n"
          "  binary: { type: writers.msh, in: { mesh: mesh.mesh }, params: { path: b.msh, binary: true } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  EXPECT_TRUE(result.stages[2].messages[0].ends_with(" bytes, binary")) << result.stages[2].messages[0];
  EXPECT_FALSE(result.stages[1].messages[0].ends_with(" bytes, binary"));
  EXPECT_TRUE(test::contents(dir_ / "b.msh").starts_with("$MeshFormat\n4.1 1 8\n"));
  test::expect_same_mesh(read_msh(dir_ / "b.msh"), read_msh(dir_ / "a.msh"));
}

TEST_F(MshStages, BadFileFailsTheStageNamingTheLine) {
  test::write_text(dir_ / "bad.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  const auto result = run("basinmesh: 1\nstages:\n  read: { type: readers.msh, params: { path: bad.msh } }\n");
  EXPECT_NE(result.status, StageStatus::ok);
  EXPECT_NE(result.error.find("bad.msh:2: expected MSH version 4.1, found '2.2'"), std::string::npos) << result.error;
}

}  // namespace
}  // namespace basinmesh
