// writers.vtp / writers.vtu: what VTK's own XML readers get back from the
// files, byte-identical reruns, and no file left behind on failure.
#include "vtk_conversion.hpp"
#include "vtk_sample.hpp"

#include "workflow_test.hpp"

#include "temp_dir_test.hpp"

#include <gtest/gtest.h>
#include <basinmesh/executor.hpp>
#include <basinmesh/session.hpp>
#include <basinmesh/validator.hpp>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

class VtkWriters : public test::TempDirTest {};

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The XML part of a file, before the raw appended bytes.
std::string xml_header(const fs::path& path) {
  auto text = contents(path);
  return text.substr(0, text.find("<AppendedData"));
}

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& path) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> read_vtp(const fs::path& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

std::vector<double> values(vtkDataArray* array) {
  std::vector<double> result;
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    for (int c = 0; c < array->GetNumberOfComponents(); ++c) result.push_back(array->GetComponent(t, c));
  return result;
}

std::vector<std::string> strings(vtkAbstractArray* array) {
  auto* text = vtkStringArray::SafeDownCast(array);
  if (text == nullptr) return {};
  std::vector<std::string> result;
  for (vtkIdType i = 0; i < text->GetNumberOfValues(); ++i) result.push_back(text->GetValue(i));
  return result;
}

// Text the VTU stores as '\0'-terminated UTF-8 bytes.
std::vector<std::string> byte_strings(vtkDataArray* array) {
  std::vector<std::string> result;
  std::string current;
  for (double b : values(array)) {
    if (b == 0) {
      result.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(b));
    }
  }
  EXPECT_TRUE(current.empty()) << "text not terminated";
  return result;
}

std::vector<vtkIdType> cell_nodes(vtkDataSet* data, vtkIdType cell) {
  vtkNew<vtkIdList> ids;
  data->GetCellPoints(cell, ids);
  return {ids->begin(), ids->end()};
}

void expect_same_bits(double expected, double actual, const std::string& where) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(expected), std::bit_cast<std::uint64_t>(actual))
      << where << ": " << expected << " != " << actual;
}

// ------------------------------------------------------------------------------------------- VTU

TEST_F(VtkWriters, VtuReadsBackExactly) {
  const auto mesh = test::sample_volume_mesh();
  const auto path = dir_ / "mesh.vtu";
  write_vtu(mesh, path);
  auto grid = read_vtu(path);

  ASSERT_EQ(grid->GetNumberOfPoints(), 12);
  ASSERT_EQ(grid->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (vtkIdType p = 0; p < 12; ++p) {
    double xyz[3];
    grid->GetPoint(p, xyz);
    for (int k = 0; k < 3; ++k)
      expect_same_bits(mesh.points[static_cast<std::size_t>(3 * p + k)], xyz[k], "point " + std::to_string(p));
  }

  ASSERT_EQ(grid->GetNumberOfCells(), 4);
  const int types[] = {VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID, VTK_TETRA};
  const std::vector<std::vector<vtkIdType>> nodes{
      {0, 1, 2, 3, 4, 5, 6, 7}, {1, 2, 8, 5, 6, 9}, {4, 5, 6, 7, 10}, {4, 10, 7, 11}};
  for (vtkIdType c = 0; c < 4; ++c) {
    EXPECT_EQ(grid->GetCellType(c), types[c]) << "cell " << c;
    EXPECT_EQ(cell_nodes(grid, c), nodes[static_cast<std::size_t>(c)]) << "cell " << c;
  }
  // CellType values are VTK's.
  EXPECT_EQ(static_cast<int>(CellType::tetra), VTK_TETRA);
  EXPECT_EQ(static_cast<int>(CellType::hexahedron), VTK_HEXAHEDRON);
  EXPECT_EQ(static_cast<int>(CellType::wedge), VTK_WEDGE);
  EXPECT_EQ(static_cast<int>(CellType::pyramid), VTK_PYRAMID);

  for (const auto& expected : mesh.point_data) {
    auto* array = grid->GetPointData()->GetArray(expected.name.c_str());
    ASSERT_NE(array, nullptr) << expected.name;
    EXPECT_EQ(array->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(array->GetNumberOfComponents(), expected.components) << expected.name;
    EXPECT_EQ(values(array), expected.values) << expected.name;
  }
  for (const auto& expected : mesh.cell_data) {
    auto* array = grid->GetCellData()->GetArray(expected.name.c_str());
    ASSERT_NE(array, nullptr) << expected.name;
    EXPECT_EQ(array->GetNumberOfComponents(), expected.components) << expected.name;
    EXPECT_EQ(values(array), expected.values) << expected.name;
  }
  auto* cell_type = grid->GetCellData()->GetArray("cell_type");
  ASSERT_NE(cell_type, nullptr);
  EXPECT_EQ(values(cell_type), (std::vector<double>{12, 13, 14, 10}));
  EXPECT_EQ(grid->GetCellData()->GetNumberOfArrays(), 4);
  EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), 2);

  auto* fields = grid->GetFieldData();
  EXPECT_EQ(byte_strings(fields->GetArray("face_tag_names")), mesh.face_tag_names);
  EXPECT_EQ(byte_strings(fields->GetArray("crs_name")), std::vector<std::string>{"Default"});
  EXPECT_EQ(byte_strings(fields->GetArray("crs_projection")), std::vector<std::string>{"UTM31"});
  EXPECT_EQ(byte_strings(fields->GetArray("crs_datum")), std::vector<std::string>{"WGS84"});
  EXPECT_EQ(byte_strings(fields->GetArray("crs_axis_names")), (std::vector<std::string>{"X", "Y", "Z"}));
  EXPECT_EQ(byte_strings(fields->GetArray("crs_axis_units")), (std::vector<std::string>{"m", "m", "ft"}));
  EXPECT_EQ(values(fields->GetArray("crs_z_was_depth")), std::vector<double>{1});
  EXPECT_EQ(values(fields->GetArray("crs_map_axes")), mesh.crs.map_axes);
  EXPECT_EQ(byte_strings(fields->GetArray("faces_file")), std::vector<std::string>{"mesh_faces.vtp"});
}

TEST_F(VtkWriters, VtuIsAppendedRawZlibFloat64) {
  const auto path = dir_ / "mesh.vtu";
  write_vtu(test::sample_volume_mesh(), path);
  const auto header = xml_header(path);
  EXPECT_NE(header.find("type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(header.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(header.find("format=\"ascii\""), std::string::npos);
  EXPECT_EQ(header.find("format=\"binary\""), std::string::npos);
  EXPECT_NE(header.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(contents(path).find("<AppendedData encoding=\"raw\">"), std::string::npos);
  // Points, then offsets as Int64.
  const auto points = header.find("<Points>");
  ASSERT_NE(points, std::string::npos);
  EXPECT_EQ(header.find("type=\"Float64\"", points), header.find("<DataArray", points) + 11);
  EXPECT_NE(header.find("type=\"Int64\" Name=\"offsets\""), std::string::npos);
}

TEST_F(VtkWriters, VtuFacesGoToACompanionPolyData) {
  const auto mesh = test::sample_volume_mesh();
  const auto path = dir_ / "mesh.vtu";
  write_vtu(mesh, path);
  EXPECT_EQ(faces_path(path), dir_ / "mesh_faces.vtp");
  auto faces = read_vtp(faces_path(path));

  ASSERT_EQ(faces->GetNumberOfPolys(), 3);
  ASSERT_EQ(faces->GetNumberOfCells(), 3);
  auto* ids = faces->GetPointData()->GetArray("mesh_point_id");
  ASSERT_NE(ids, nullptr);
  const std::vector<std::vector<std::int64_t>> expected{{0, 3, 2, 1}, {1, 2, 6, 5}, {4, 11, 7}};
  for (vtkIdType f = 0; f < 3; ++f) {
    std::vector<std::int64_t> mesh_nodes;
    for (auto local : cell_nodes(faces, f)) {
      const auto node = static_cast<std::int64_t>(ids->GetComponent(local, 0));
      mesh_nodes.push_back(node);
      double xyz[3];
      faces->GetPoint(local, xyz);
      for (int k = 0; k < 3; ++k)
        expect_same_bits(mesh.points[static_cast<std::size_t>(3 * node + k)], xyz[k], "face point");
    }
    EXPECT_EQ(mesh_nodes, expected[static_cast<std::size_t>(f)]) << "face " << f;
  }
  EXPECT_EQ(faces->GetNumberOfPoints(), 9);  // only the points the faces use
  EXPECT_EQ(values(faces->GetCellData()->GetArray("face_tag")), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(strings(faces->GetFieldData()->GetAbstractArray("face_tag_names")), mesh.face_tag_names);
  EXPECT_EQ(strings(faces->GetFieldData()->GetAbstractArray("crs_axis_units")),
            (std::vector<std::string>{"m", "m", "ft"}));
}

TEST_F(VtkWriters, MeshWithoutFacesWritesOnlyTheVtu) {
  auto mesh = test::sample_volume_mesh();
  mesh.face_offsets = {0};
  mesh.face_connectivity.clear();
  mesh.face_tag.clear();
  mesh.face_tag_names.clear();
  write_vtu(mesh, dir_ / "mesh.vtu");
  EXPECT_EQ(files(), std::set<std::string>{"mesh.vtu"});
  auto grid = read_vtu(dir_ / "mesh.vtu");
  EXPECT_EQ(grid->GetNumberOfCells(), 4);
  EXPECT_EQ(grid->GetFieldData()->GetArray("faces_file"), nullptr);
  EXPECT_EQ(grid->GetFieldData()->GetArray("face_tag_names"), nullptr);  // empty arrays are left out
}

TEST_F(VtkWriters, OutputIsByteIdenticalAcrossRuns) {
  const auto mesh = test::sample_volume_mesh();
  const auto model = test::sample_basin_model();
  for (const auto* run : {"1", "2"}) {
    fs::create_directories(dir_ / run);
    write_vtu(mesh, dir_ / run / "mesh.vtu");
    write_vtp(model, dir_ / run / "model.vtp");
  }
  for (const auto* name : {"mesh.vtu", "mesh_faces.vtp", "model.vtp"}) {
    const auto first = contents(dir_ / "1" / name);
    EXPECT_FALSE(first.empty()) << name;
    EXPECT_TRUE(first == contents(dir_ / "2" / name)) << name << " differs between runs";
  }
  // Rewriting a file in place gives the same bytes too.
  const auto before = contents(dir_ / "1" / "mesh.vtu");
  write_vtu(mesh, dir_ / "1" / "mesh.vtu");
  EXPECT_TRUE(contents(dir_ / "1" / "mesh.vtu") == before);
}

TEST_F(VtkWriters, NoTemporaryIsLeftAfterSuccess) {
  write_vtu(test::sample_volume_mesh(), dir_ / "mesh.vtu");
  write_vtp(test::sample_basin_model(), dir_ / "model.vtp");
  EXPECT_EQ(files(), (std::set<std::string>{"mesh.vtu", "mesh_faces.vtp", "model.vtp"}));
}

TEST_F(VtkWriters, UnwritableFolderThrowsNamingThePath) {
  std::ofstream(dir_ / "plain") << "a file, not a folder";
  const auto vtu = dir_ / "plain" / "mesh.vtu";
  const auto vtp = dir_ / "plain" / "model.vtp";
  const auto before = files();
  try {
    write_vtu(test::sample_volume_mesh(), vtu);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(vtu.string()), std::string::npos) << e.what();
  }
  try {
    write_vtp(test::sample_basin_model(), vtp);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(vtp.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(files(), before);  // nothing beside the file that was there
}

TEST_F(VtkWriters, FailedRenameLeavesNoFile) {
  // VTK writes the temporary, then the rename onto a non-empty folder fails.
  fs::create_directories(dir_ / "mesh.vtu" / "occupied");
  EXPECT_THROW(write_vtu(test::sample_volume_mesh(), dir_ / "mesh.vtu"), std::runtime_error);
  EXPECT_EQ(files(), std::set<std::string>{"mesh.vtu"});
  EXPECT_TRUE(fs::is_directory(dir_ / "mesh.vtu"));
}

TEST_F(VtkWriters, InconsistentMeshIsRejectedBeforeWriting) {
  const auto expect_rejected = [&](const VolumeMesh& mesh, const std::string& part) {
    try {
      write_vtu(mesh, dir_ / "bad.vtu");
      ADD_FAILURE() << "accepted a mesh that should fail with '" << part << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  auto mesh = test::sample_volume_mesh();
  mesh.connectivity[3] = 12;
  expect_rejected(mesh, "connectivity[3] = 12");
  mesh = test::sample_volume_mesh();
  mesh.cell_types[1] = static_cast<std::uint8_t>(CellType::hexahedron);
  expect_rejected(mesh, "cell 1 (hexahedron) has 6 nodes");
  mesh = test::sample_volume_mesh();
  mesh.cell_data[2].values.pop_back();
  expect_rejected(mesh, "'centroid' has 11 values");
  mesh = test::sample_volume_mesh();
  mesh.cell_data.push_back({"cell_type", 1, {0, 0, 0, 0}});
  expect_rejected(mesh, "reserved");
  mesh = test::sample_volume_mesh();
  mesh.face_tag[2] = 3;
  expect_rejected(mesh, "face 2 has the tag 3");
  EXPECT_TRUE(files().empty());
}

// ------------------------------------------------------------------------------------------- VTP

TEST_F(VtkWriters, VtpHoldsEverySurface) {
  const auto model = test::sample_basin_model();
  const auto path = dir_ / "model.vtp";
  write_vtp(model, path);
  auto data = read_vtp(path);

  // 4 + 3 points; 3 triangles; the square's 4 border edges and the triangle's 3, as lines first.
  ASSERT_EQ(data->GetNumberOfPoints(), 7);
  EXPECT_EQ(data->GetPoints()->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(data->GetNumberOfPolys(), 3);
  ASSERT_EQ(data->GetNumberOfLines(), 7);
  ASSERT_EQ(data->GetNumberOfCells(), 10);
  const auto& h = model.horizons[0].mesh;
  for (vtkIdType p = 0; p < 4; ++p) {
    double xyz[3];
    data->GetPoint(p, xyz);
    for (int k = 0; k < 3; ++k)
      expect_same_bits(h.point(OpenMesh::VertexHandle(static_cast<int>(p)))[k], xyz[k], "vertex");
  }
  EXPECT_EQ(cell_nodes(data, 7), (std::vector<vtkIdType>{0, 1, 2}));  // first triangle, after the 7 lines
  EXPECT_EQ(cell_nodes(data, 9), (std::vector<vtkIdType>{4, 5, 6}));

  auto* cells = data->GetCellData();
  EXPECT_EQ(values(cells->GetArray("surface")), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 0, 0, 1}));
  EXPECT_EQ(values(cells->GetArray("role")), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 0, 0, 1}));
  ASSERT_NE(cells->GetArray("part"), nullptr);
  ASSERT_NE(cells->GetArray("border_tag"), nullptr);
  // Lines on the horizon: their part is that of the triangle beside them.
  std::multiset<double> horizon_line_parts, horizon_line_tags;
  const auto parts = values(cells->GetArray("part"));
  const auto tags = values(cells->GetArray("border_tag"));
  for (vtkIdType c = 0; c < 4; ++c) {
    horizon_line_parts.insert(parts[static_cast<std::size_t>(c)]);
    horizon_line_tags.insert(tags[static_cast<std::size_t>(c)]);
    const auto ends = cell_nodes(data, c);
    const bool on_fault = std::set<vtkIdType>(ends.begin(), ends.end()) == std::set<vtkIdType>{1, 2};
    EXPECT_EQ(tags[static_cast<std::size_t>(c)], on_fault ? 1 : -1) << "line " << c;  // 1: F1 in surface_names
  }
  EXPECT_EQ(horizon_line_parts, (std::multiset<double>{0, 0, 1, 1}));
  EXPECT_EQ(horizon_line_tags, (std::multiset<double>{-1, -1, -1, 1}));
  for (vtkIdType c = 4; c < 7; ++c) {
    EXPECT_EQ(parts[static_cast<std::size_t>(c)], -1);
    EXPECT_EQ(tags[static_cast<std::size_t>(c)], -1);
  }
  EXPECT_EQ(std::vector<double>(parts.begin() + 7, parts.end()), (std::vector<double>{0, 1, -1}));
  EXPECT_EQ(std::vector<double>(tags.begin() + 7, tags.end()), (std::vector<double>{-2, -2, -2}));

  auto* throws = data->GetPointData()->GetArray("throw");
  ASSERT_NE(throws, nullptr);
  const auto t = values(throws);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(std::vector<double>(t.begin(), t.begin() + 4), (std::vector<double>{0.0, 0.5, 1.0, 1.5}));
  for (std::size_t i = 4; i < 7; ++i) EXPECT_TRUE(std::isnan(t[i])) << "fault vertex " << i;

  auto* fields = data->GetFieldData();
  EXPECT_EQ(strings(fields->GetAbstractArray("surface_names")), (std::vector<std::string>{"H1", "F1"}));
  EXPECT_EQ(strings(fields->GetAbstractArray("surface_geological_types")), (std::vector<std::string>{"top", "fault"}));
  EXPECT_EQ(strings(fields->GetAbstractArray("role_names")),
            (std::vector<std::string>{"horizon", "fault", "boundary"}));
  EXPECT_EQ(strings(fields->GetAbstractArray("model_name")), std::vector<std::string>{"two surfaces"});
  EXPECT_EQ(strings(fields->GetAbstractArray("crs_axis_names")), (std::vector<std::string>{"X", "Y", "Z"}));
  EXPECT_EQ(strings(fields->GetAbstractArray("crs_axis_units")), (std::vector<std::string>{"m", "m", "ft"}));
  EXPECT_EQ(values(fields->GetArray("crs_z_was_depth")), std::vector<double>{1});
}

TEST_F(VtkWriters, VtpRejectsATagOnAMissingSurface) {
  auto model = test::sample_basin_model();
  model.horizons[0].edge_tag[0] = {SurfaceRole::boundary, 0};  // the model has no boundary
  EXPECT_THROW(write_vtp(model, dir_ / "model.vtp"), std::invalid_argument);
  model = test::sample_basin_model();
  model.faults[0].vertex_arrays = {{"throw", 3, std::vector<double>(9, 0.0)}};  // 1 component on the horizon
  EXPECT_THROW(write_vtp(model, dir_ / "model.vtp"), std::invalid_argument);
  EXPECT_TRUE(files().empty());
}

// ------------------------------------------------------------------------------------------- stages
// The stages as users run them: loaded from the build's plugin folder, in a workflow.

class VtkWriterStages : public test::WorkflowWithTestingPluginsTest {};

TEST_F(VtkWriterStages, DescribeThemselves) {
  const auto& vtp = descriptor_of("writers.vtp");
  EXPECT_EQ(vtp.input("model")->type_name, BasinModel::kTypeName);
  EXPECT_TRUE(vtp.outputs().empty());
  EXPECT_EQ(vtp.param("path")->type, ParamType::path);
  EXPECT_EQ(vtp.format()->extensions, std::vector<std::string>{".vtp"});
  const auto& vtu = descriptor_of("writers.vtu");
  EXPECT_EQ(vtu.input("mesh")->type_name, VolumeMesh::kTypeName);
  EXPECT_EQ(vtu.format()->name, "VTK XML UnstructuredGrid");
  EXPECT_EQ(vtu.format()->extensions, std::vector<std::string>{".vtu"});
}

TEST_F(VtkWriterStages, WriteAndReportInAWorkflow) {
  const auto result =
      run("basinmesh: 1\nstages:\n"
          "  mesh: { type: testing.mesh, params: { cells: 3 } }\n"
          "  vtu: { type: writers.vtu, in: { mesh: mesh.mesh }, params: { path: mesh.vtu } }\n"
          "  model: { type: testing.source }\n"
          "  vtp: { type: writers.vtp, in: { model: model.model }, params: { path: model.vtp } }\n");
  ASSERT_EQ(result.status, StageStatus::ok) << result.error;
  ASSERT_EQ(result.stages[1].messages.size(), 1U);
  EXPECT_NE(result.stages[1].messages[0].find((dir_ / "mesh.vtu").string()), std::string::npos);
  EXPECT_NE(result.stages[1].messages[0].find("16 points, 3 cells (3 hexahedra"), std::string::npos)
      << result.stages[1].messages[0];
  EXPECT_NE(result.stages[3].messages[0].find("1 surfaces"), std::string::npos) << result.stages[3].messages[0];
  EXPECT_EQ(files(), (std::set<std::string>{"mesh.vtu", "model.vtp"}));
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((dir_ / "mesh.vtu").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 3);
}

}  // namespace
}  // namespace basinmesh
