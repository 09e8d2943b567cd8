// readers.vtu / readers.vtp / readers.surface / writers.surface: what
// writers.vtu and writers.vtp write comes back identical (XML and legacy
// VTK), cubes in OBJ/OFF/PLY/STL written here by hand come back with exact
// counts and coordinates, and garbage fails with a message naming the file
// while nothing reaches stderr.
#include "expect_identification.hpp"
#include "mesh_expect.hpp"
#include "mesh_samples.hpp"
#include "surface_files.hpp"
#include "vtk_conversion.hpp"
#include "vtk_readers.hpp"
#include "workflow_test.hpp"

#include <basinmesh/executor.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/validator.hpp>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataWriter.h>
#include <vtkUnstructuredGridWriter.h>

#include <array>
#include <charconv>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

class MeshFiles : public test::TempDirTest {};

VolumeMesh mesh_with_crs() {
  auto mesh = test::mixed_mesh();
  mesh.crs.datum = "WGS84";
  mesh.crs.axis_units = {"m", "m", "ft"};
  mesh.crs.z_was_depth = true;
  mesh.crs.map_axes = {0.0, 1.0, 0.0, 0.0, 1.0, 0.0};
  return mesh;
}

// ------------------------------------------------------------------------------------------- VTU

TEST_F(MeshFiles, VtuWrittenByWritersVtuComesBackIdentical) {
  const auto mesh = mesh_with_crs();
  write_vtu(mesh, dir_ / "mesh.vtu");
  VtkReadNotes notes;
  test::CapturedOutput output;
  const auto back = read_vtu(dir_ / "mesh.vtu", {}, &notes);
  EXPECT_EQ(output.finish(), "");
  test::expect_same_mesh(back, mesh);
  EXPECT_EQ(back.crs, mesh.crs);
  EXPECT_TRUE(notes.messages.empty()) << notes.messages.front();
  VtuReadOptions no_faces;
  no_faces.faces = false;
  EXPECT_TRUE(read_vtu(dir_ / "mesh.vtu", no_faces).face_tag.empty());
  fs::remove(dir_ / "mesh_faces.vtp");
  try {
    (void)read_vtu(dir_ / "mesh.vtu");
    ADD_FAILURE() << "a missing companion was not noticed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh_faces.vtp, which is missing"), std::string::npos) << e.what();
  }
}

TEST_F(MeshFiles, BigBlocksComeBackIdentical) {
  for (const auto& mesh : {test::hex_block(5, 4, 3), test::tetrahedralize(test::hex_block(3, 3, 2))}) {
    write_vtu(mesh, dir_ / "block.vtu");
    test::expect_same_mesh(read_vtu(dir_ / "block.vtu"), mesh);
  }
}

TEST_F(MeshFiles, LegacyVtkUnstructuredGrid) {
  const auto mesh = mesh_with_crs();
  for (const bool binary : {true, false}) {
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetInputData(to_unstructured_grid(mesh));
    writer->SetFileName((dir_ / "mesh.vtk").c_str());
    if (binary) writer->SetFileTypeToBinary();
    ASSERT_EQ(writer->Write(), 1);
    const auto back = read_vtu(dir_ / "mesh.vtk");
    EXPECT_EQ(back.cell_types, mesh.cell_types);
    EXPECT_EQ(back.connectivity, mesh.connectivity);
    EXPECT_EQ(back.face_tag_names, mesh.face_tag_names);
    if (binary) {
      EXPECT_TRUE(test::same_bits(back.points, mesh.points));
      test::expect_same_arrays(back.cell_data, mesh.cell_data, "cell data");
      test::expect_same_arrays(back.point_data, mesh.point_data, "point data");
    }
    EXPECT_EQ(identify_vtu(dir_ / "mesh.vtk", test::contents(dir_ / "mesh.vtk").substr(0, 200)), Identification::yes);
    EXPECT_EQ(identify_vtp(dir_ / "mesh.vtk", test::contents(dir_ / "mesh.vtk").substr(0, 200)), Identification::no);
  }
}

TEST_F(MeshFiles, OtherCellTypesAreRefusedOrSkipped) {
  auto grid = to_unstructured_grid(test::mixed_mesh());
  const vtkIdType triangle[] = {0, 1, 2};
  grid->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  for (int i = 0; i < grid->GetCellData()->GetNumberOfArrays(); ++i) {
    auto* a = grid->GetCellData()->GetArray(i);
    std::vector<double> tuple(static_cast<std::size_t>(a->GetNumberOfComponents()), 9.0);
    a->InsertNextTuple(tuple.data());
  }
  try {
    (void)volume_mesh_from(grid, "g");
    ADD_FAILURE() << "a triangle was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "g: cell 4 has VTK type 5; a VolumeMesh holds tetra (10), hexahedron (12), wedge (13) and pyramid (14) "
              "(set skip_other_cells to drop the others)");
  }
  VtuReadOptions options;
  options.skip_other_cells = true;
  VtkReadNotes notes;
  const auto mesh = volume_mesh_from(grid, "g", options, &notes);
  EXPECT_EQ(mesh.cell_count(), 4U);
  test::expect_same_mesh(mesh, [] {
    auto m = test::mixed_mesh();
    m.face_offsets = {0};
    m.face_connectivity.clear();
    m.face_tag.clear();
    return m;
  }());
  ASSERT_EQ(notes.messages.size(), 1U);
  EXPECT_EQ(notes.messages[0], "g: skipped 1 cells of VTK type 5");
}

// ------------------------------------------------------------------------------------------- VTP

// Two horizons, a fault and a boundary; border edges tagged with the fault and the boundary,
// parts on the first horizon, a vertex array on the second, UTM-sized coordinates.
BasinModel sample_model() {
  BasinModel model;
  model.name = "sample";
  model.crs.name = "Default";
  model.crs.axis_units = {"m", "m", "m"};
  model.crs.z_was_depth = true;
  const auto grid = [](double z, int n) {
    Surface s;
    std::vector<TriMesh::VertexHandle> v;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        v.push_back(s.mesh.add_vertex({459621.0512345678 + i, 5934843.012345679 + j, z + 0.1 * i * j}));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto a = v[static_cast<std::size_t>(j * (n + 1) + i)],
                   b = v[static_cast<std::size_t>(j * (n + 1) + i + 1)];
        const auto c = v[static_cast<std::size_t>((j + 1) * (n + 1) + i + 1)],
                   d = v[static_cast<std::size_t>((j + 1) * (n + 1) + i)];
        s.mesh.add_face(a, b, c);
        s.mesh.add_face(a, c, d);
      }
    return s;
  };
  Surface h1 = grid(-1000, 3), h2 = grid(-1500, 2), f1 = grid(-2000, 1), b1 = grid(-2500, 1);
  h1.name = "H1";
  h1.geological_type = "top";
  h1.face_part.resize(h1.mesh.n_faces());
  for (std::size_t f = 0; f < h1.face_part.size(); ++f) h1.face_part[f] = static_cast<std::int32_t>(f % 2);
  h1.edge_tag.resize(h1.mesh.n_edges());
  for (auto e : h1.mesh.edges())
    if (h1.mesh.is_boundary(e))
      h1.edge_tag[static_cast<std::size_t>(e.idx())] =
          e.idx() % 3 == 0 ? BorderTag{SurfaceRole::fault, 0} : BorderTag{SurfaceRole::boundary, 0};
  h2.name = "H2";
  h2.geological_type = "unconformity";
  h2.vertex_arrays = {{"throw", 1, {}}, {"normal", 3, {}}};
  for (std::size_t v = 0; v < h2.mesh.n_vertices(); ++v) {
    h2.vertex_arrays[0].values.push_back(0.25 * static_cast<double>(v));
    h2.vertex_arrays[1].values.insert(h2.vertex_arrays[1].values.end(), {0, 0, 1 + 1e-300});
  }
  f1.name = "F1";
  f1.role = SurfaceRole::fault;
  f1.geological_type = "normal_fault";
  b1.name = "B1";
  b1.role = SurfaceRole::boundary;
  b1.geological_type = "boundary";
  model.horizons = {std::move(h1), std::move(h2)};
  model.faults = {std::move(f1)};
  model.boundaries = {std::move(b1)};
  return model;
}

// Triangles as vertex triples starting at their smallest index (a face's first vertex is OpenMesh's choice).
std::vector<std::array<int, 3>> triangles(const TriMesh& mesh) {
  std::vector<std::array<int, 3>> out;
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    std::size_t i = 0;
    for (auto v : mesh.fv_range(f)) t[i++] = v.idx();
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  return out;
}

// Tagged edges as (smaller vertex, larger vertex) -> tag.
std::map<std::pair<int, int>, BorderTag> tagged_edges(const Surface& s) {
  std::map<std::pair<int, int>, BorderTag> out;
  for (std::size_t e = 0; e < s.edge_tag.size(); ++e) {
    if (!s.edge_tag[e].tagged()) continue;
    const auto h = s.mesh.halfedge_handle(TriMesh::EdgeHandle(static_cast<int>(e)), 0);
    const int a = s.mesh.from_vertex_handle(h).idx(), b = s.mesh.to_vertex_handle(h).idx();
    out[{std::min(a, b), std::max(a, b)}] = s.edge_tag[e];
  }
  return out;
}

void expect_same_model(const BasinModel& got, const BasinModel& want) {
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.crs, want.crs);
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary}) {
    const auto& a = got.surfaces(role);
    const auto& b = want.surfaces(role);
    ASSERT_EQ(a.size(), b.size()) << to_string(role);
    for (std::size_t i = 0; i < a.size(); ++i) {
      SCOPED_TRACE(b[i].name);
      EXPECT_EQ(a[i].name, b[i].name);
      EXPECT_EQ(a[i].role, b[i].role);
      EXPECT_EQ(a[i].geological_type, b[i].geological_type);
      ASSERT_EQ(a[i].mesh.n_vertices(), b[i].mesh.n_vertices());
      for (auto v : b[i].mesh.vertices())
        for (int k = 0; k < 3; ++k) EXPECT_EQ(a[i].mesh.point(v)[k], b[i].mesh.point(v)[k]);
      EXPECT_EQ(triangles(a[i].mesh), triangles(b[i].mesh));
      EXPECT_EQ(a[i].face_part, b[i].face_part);
      EXPECT_EQ(tagged_edges(a[i]), tagged_edges(b[i]));
      test::expect_same_arrays(a[i].vertex_arrays, b[i].vertex_arrays, "vertex arrays");
    }
  }
}

TEST_F(MeshFiles, VtpWrittenByWritersVtpComesBackTheSameModel) {
  const auto model = sample_model();
  write_vtp(model, dir_ / "model.vtp");
  test::CapturedOutput output;
  const auto back = read_vtp(dir_ / "model.vtp");
  EXPECT_EQ(output.finish(), "");
  expect_same_model(back, model);
  EXPECT_EQ(tagged_edges(back.horizons[0]).size(), 12U);  // the 3 x 3 grid's border
}

TEST_F(MeshFiles, LegacyVtkPolyData) {
  const auto model = sample_model();
  vtkNew<vtkPolyDataWriter> writer;
  writer->SetInputData(to_polydata(model));
  writer->SetFileName((dir_ / "model.vtk").c_str());
  writer->SetFileTypeToBinary();
  ASSERT_EQ(writer->Write(), 1);
  expect_same_model(read_vtp(dir_ / "model.vtk"), model);
  EXPECT_EQ(identify_vtp(dir_ / "model.vtk", test::contents(dir_ / "model.vtk").substr(0, 200)), Identification::yes);
  EXPECT_EQ(identify_vtu(dir_ / "model.vtk", test::contents(dir_ / "model.vtk").substr(0, 200)), Identification::no);
}

TEST_F(MeshFiles, ForeignPolyDataIsOneHorizon) {
  write_vtp(sample_model(), dir_ / "model.vtp");
  // Strip our arrays: what another tool might write.
  auto data = to_polydata(sample_model());
  data->GetCellData()->Initialize();
  data->GetFieldData()->Initialize();
  data->GetPointData()->Initialize();
  data->SetLines(nullptr);
  VtkReadNotes notes;
  const auto model = basin_model_from(data, "other.vtp", &notes);
  ASSERT_EQ(model.horizons.size(), 1U);
  EXPECT_EQ(model.horizons[0].name, "other");
  EXPECT_EQ(model.horizons[0].mesh.n_faces(), 18U + 8 + 2 + 2);
  EXPECT_TRUE(model.faults.empty());
}

// ------------------------------------------------------------------------------------------- surfaces

// A cube of side 1 at UTM-sized coordinates (Float32 would lose the decimals), 12 outward triangles.
constexpr std::array<std::array<double, 3>, 8> kCube{{{459621.0512345678, 5934843.012345679, -1685.5923},
                                                      {459622.0512345678, 5934843.012345679, -1685.5923},
                                                      {459622.0512345678, 5934844.012345679, -1685.5923},
                                                      {459621.0512345678, 5934844.012345679, -1685.5923},
                                                      {459621.0512345678, 5934843.012345679, -1684.5923},
                                                      {459622.0512345678, 5934843.012345679, -1684.5923},
                                                      {459622.0512345678, 5934844.012345679, -1684.5923},
                                                      {459621.0512345678, 5934844.012345679, -1684.5923}}};
constexpr std::array<std::array<int, 3>, 12> kCubeTriangles{{{0, 2, 1},
                                                             {0, 3, 2},
                                                             {4, 5, 6},
                                                             {4, 6, 7},
                                                             {0, 1, 5},
                                                             {0, 5, 4},
                                                             {1, 2, 6},
                                                             {1, 6, 5},
                                                             {2, 3, 7},
                                                             {2, 7, 6},
                                                             {3, 0, 4},
                                                             {3, 4, 7}}};

std::string number(double v) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, v).ptr};
}
std::string xyz(const std::array<double, 3>& p) { return number(p[0]) + " " + number(p[1]) + " " + number(p[2]); }

// What float32 makes of p. Through a volatile: GCC 12.2 -O2 vectorizes a (double)(float) round
// trip over neighbouring elements into nothing.
std::array<double, 3> single(const std::array<double, 3>& p) {
  std::array<double, 3> out{};
  for (std::size_t k = 0; k < 3; ++k) {
    volatile float f = static_cast<float>(p[k]);
    out[k] = f;
  }
  return out;
}

std::string cube_obj() {
  std::string s = "# a cube\no cube\n";
  for (const auto& p : kCube) s += "v " + xyz(p) + "\n";
  for (const auto& t : kCubeTriangles)
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return s;
}
std::string cube_off() {
  std::string s = "OFF\n# a cube\n8 12 18\n";
  for (const auto& p : kCube) s += xyz(p) + "\n";
  for (const auto& t : kCubeTriangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}
std::string cube_ply() {
  std::string s =
      "ply\nformat ascii 1.0\ncomment a cube\nelement vertex 8\nproperty double x\nproperty double y\n"
      "property double z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : kCube) s += xyz(p) + "\n";
  for (const auto& t : kCubeTriangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}
std::string cube_stl_ascii() {
  std::string s = "solid cube\n";
  for (const auto& t : kCubeTriangles) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int k : t) s += "vertex " + xyz(kCube[static_cast<std::size_t>(k)]) + "\n";
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

TEST_F(MeshFiles, CubesThroughOpenMesh) {
  const std::pair<const char*, std::string> files[] = {
      {"cube.obj", cube_obj()}, {"cube.off", cube_off()}, {"cube.ply", cube_ply()}, {"cube.stl", cube_stl_ascii()}};
  for (const auto& [name, text] : files) {
    SCOPED_TRACE(name);
    test::write_text(dir_ / name, text);
    EXPECT_EQ(identify_surface(dir_ / name, text.substr(0, 100)), Identification::yes);
    SurfaceReadNotes notes;
    test::CapturedOutput output;
    BasinModel model;
    try {
      model = read_surface(dir_ / name, &notes);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
    EXPECT_EQ(output.finish(), "");
    ASSERT_EQ(model.horizons.size(), 1U);
    EXPECT_EQ(model.name, "cube");
    const auto& mesh = model.horizons[0].mesh;
    EXPECT_EQ(mesh.n_vertices(), 8U);
    EXPECT_EQ(mesh.n_faces(), 12U);
    EXPECT_EQ(mesh.n_edges(), 18U);
    const bool stl = std::string(name) == "cube.stl";
    EXPECT_EQ(notes.exact, !stl);
    // STL vertices come in OpenMesh's order of first appearance; compare as sets.
    std::set<std::array<double, 3>> want, got;
    for (const auto& p : kCube) want.insert(stl ? single(p) : p);
    for (auto v : mesh.vertices()) got.insert({mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]});
    EXPECT_EQ(got, want);
    if (!stl) {
      for (std::size_t i = 0; i < kCube.size(); ++i)
        for (int k = 0; k < 3; ++k)
          EXPECT_EQ(mesh.point(TriMesh::VertexHandle(static_cast<int>(i)))[k], kCube[i][static_cast<std::size_t>(k)]);
    }
  }
}

TEST_F(MeshFiles, WritersSurfaceRoundTrip) {
  auto model = sample_model();
  for (const char* name : {"h.obj", "h.off", "h.ply", "h.stl"}) {
    SCOPED_TRACE(name);
    const auto summary = write_surface(model, dir_ / name, "H1");
    EXPECT_EQ(summary.triangles, 18U);
    const bool stl = std::string(name) == "h.stl";
    EXPECT_EQ(summary.rounded, stl ? 16U : 0U);
    const auto back = read_surface(dir_ / name);
    const auto& a = back.horizons[0].mesh;
    const auto& b = model.horizons[0].mesh;
    ASSERT_EQ(a.n_vertices(), b.n_vertices());
    EXPECT_EQ(a.n_faces(), b.n_faces());
    if (!stl) {
      EXPECT_EQ(triangles(a), triangles(b));
      for (auto v : b.vertices())
        for (int k = 0; k < 3; ++k) EXPECT_EQ(a.point(v)[k], b.point(v)[k]);
    }
  }
  EXPECT_THROW(write_surface(model, dir_ / "all.obj"), std::invalid_argument);  // four surfaces: which one?
  EXPECT_THROW(write_surface(model, dir_ / "x.obj", "nope"), std::invalid_argument);
  EXPECT_THROW(write_surface(model, dir_ / "x.dxf", "H1"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "all.obj"));
}

// ------------------------------------------------------------------------------------------- garbage

// Random bytes, a truncated file and an empty one in every format: an exception whose message
// starts with the file's path, nothing on stderr or stdout, no crash.
TEST_F(MeshFiles, GarbageFailsNamingTheFile) {
  std::mt19937 random(42);
  std::string noise(4096, '\0');
  for (auto& c : noise) c = static_cast<char>(random() & 0xff);
  write_vtu(test::mixed_mesh(), dir_ / "good.vtu");
  write_vtp(sample_model(), dir_ / "good.vtp");
  const auto good_vtu = test::contents(dir_ / "good.vtu"), good_vtp = test::contents(dir_ / "good.vtp");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"noise.vtu", noise},
      {"noise.vtp", noise},
      {"noise.vtk", "# vtk DataFile Version 3.0\n" + noise},
      {"noise.obj", noise},
      {"noise.off", noise},
      {"noise.ply", noise},
      {"noise.stl", noise},
      {"half.vtu", good_vtu.substr(0, good_vtu.size() / 2)},
      {"half.vtp", good_vtp.substr(0, good_vtp.size() / 2)},
      {"empty.vtu", ""},
      {"empty.obj", ""},
      {"text.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n"},
      {"tsurf.obj", "GOCAD TSurf 1\nVRTX 1 0 0 0\n"},
      {"bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
      {"polydata.vtu", good_vtp},
      {"huge.vtk",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 999999999999 double\n0 0 0\n"},
      {"huge.vtu",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"><UnstructuredGrid>"
       "<Piece NumberOfPoints=\"999999999999\" NumberOfCells=\"1\"><Points><DataArray type=\"Float64\" "
       "NumberOfComponents=\"3\" format=\"ascii\">0 0 0</DataArray></Points></Piece></UnstructuredGrid>"
       "</VTKFile>\n"},
      {"huge.off", "OFF\n999999999 1 0\n0 0 0\n"},
      {"huge.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n"},
      {"huge.obj", "v 0 0 0\nf 1 2 99999999999\n"}};
  for (const auto& [name, text] : cases) {
    SCOPED_TRACE(name);
    test::write_text(dir_ / name, text);
    const auto ext = fs::path(name).extension().string();
    test::CapturedOutput output;
    std::string message;
    try {
      if (ext == ".vtu" || ext == ".vtk")
        (void)read_vtu(dir_ / name);
      else if (ext == ".vtp")
        (void)read_vtp(dir_ / name);
      else
        (void)read_surface(dir_ / name);
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    const std::string printed = output.finish();
#if defined(__SANITIZE_ADDRESS__)
    // Under ASan a refused huge allocation prints the sanitizer's own warning; nothing else may be printed.
    if (printed.find("AddressSanitizer failed to allocate") == std::string::npos) {
      EXPECT_EQ(printed, "");
    }
#else
    EXPECT_EQ(printed, "");
#endif
    EXPECT_TRUE(message.starts_with((dir_ / name).string() + ": ")) << message;
    RecordProperty(name, message.substr(dir_.string().size() + 1));
  }
}

// tests/corpus/mesh_files: each case's message with the file's path shown as its name.
TEST_F(MeshFiles, CorpusOfBadFiles) {
  std::size_t cases = 0;
  for (const auto& entry : fs::directory_iterator(test::corpus_dir("mesh_files"))) {
    const auto& file = entry.path();
    if (file.extension() == ".expected") continue;
    ++cases;
    SCOPED_TRACE(file.filename().string());
    const auto expected_file = fs::path(file).replace_extension(".expected");
    ASSERT_TRUE(fs::exists(expected_file));
    const auto ext = file.extension().string();
    std::string message = "read without an error";
    test::CapturedOutput output;
    try {
      if (ext == ".vtu")
        (void)read_vtu(file);
      else if (ext == ".vtp")
        (void)read_vtp(file);
      else
        (void)read_surface(file);
    } catch (const std::runtime_error& e) {
      message = e.what();
      const auto prefix = file.parent_path().string() + "/";
      if (message.starts_with(prefix)) message.erase(0, prefix.size());
    }
    EXPECT_EQ(output.finish(), "");
    EXPECT_EQ(message, test::trimmed(test::contents(expected_file)));
  }
  EXPECT_GE(cases, 15U);
}

TEST_F(MeshFiles, Identify) {
  test::expect_identification(
      identify_vtu, Identification::yes,
      {{"a.vtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">"}});
  test::expect_identification(identify_vtu, Identification::no,
                              {{"a.vtp", "<VTKFile type=\"PolyData\">"}, {"a.msh", "$MeshFormat"}});
  test::expect_identification(identify_vtp, Identification::yes, {{"a.vtp", "<VTKFile type=\"PolyData\">"}});
  test::expect_identification(identify_vtu, Identification::unknown, {{"a.vtu", "garbage"}});
  test::expect_identification(identify_vtp, Identification::no, {{"a.vtk", "garbage"}});
  test::expect_identification(identify_surface, Identification::yes,
                              {{"a.obj", "# x\nv 1 2 3\n"}, {"a.off", "COFF\n"}, {"a.ply", "ply\n"}});
  test::expect_identification(identify_surface, Identification::unknown, {{"a.obj", "junk"}});
  test::expect_identification(identify_surface, Identification::no, {{"a.ts", "v 1 2 3\n"}});
}

// ------------------------------------------------------------------------------------------- stages
class MeshFileStages : public test::WorkflowWithTestingPluginsTest {};

TEST_F(MeshFileStages, ReadWriteInAWorkflow) {
  test::write_text(dir_ / "cube.obj", cube_obj());
  ASSERT_EQ(run("basinmesh: 1\nstages:\n"
                "  mesh: { type: testing.mesh, params: { cells: 4 } }\n"
                "  vtu: { type: writers.vtu, in: { mesh: mesh.mesh }, params: { path: a.vtu } }\n")
                .status,
            StageStatus::ok);
  const auto result =
      run("basinmesh: 1\nstages:\n"
          "  read: { type: readers.vtu, params: { path: a.vtu } }\n"
          "  vtu: { type: writers.vtu, in: { mesh: read.mesh }, params: { path: b.vtu } }\n"
          "  model: { type: readers.surface, params: { path: cube.obj } }\n"
          "  obj: { type: writers.surface, in: { model: model.model }, params: { path: again.obj } }\n"
          "  vtp: { type: writers.vtp, in: { model: model.model }, params: { path: cube.vtp } }\n"
          "  back: { type: readers.vtp, params: { path: cube.vtp } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  EXPECT_EQ(test::contents(dir_ / "a.vtu"), test::contents(dir_ / "b.vtu"));
  EXPECT_NE(result.stages[0].messages[0].find("20 points, 4 cells"), std::string::npos) << result.stages[0].messages[0];
  std::string all;
  for (const auto& s : result.stages)
    for (const auto& m : s.messages) all += s.id + ": " + m + "\n";
  EXPECT_NE(all.find("model: read " + (dir_ / "cube.obj").string() + ": 8 vertices, 12 triangles, coordinates exact"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("1 horizons, 0 faults, 0 boundaries, 12 triangles"), std::string::npos) << all;
}

}  // namespace
}  // namespace basinmesh
