#include "vtk_conversion.hpp"

#include <basinmesh/atomic_file.hpp>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace basinmesh {
namespace {

constexpr std::array kRoles{SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary};
// border_tag on cells that are not edges, and on border edges that lie on nothing.
constexpr int kNotAnEdge = -2;
constexpr int kUntagged = -1;

// How text goes into field data. VTK and ParaView read string arrays, but
// meshio rejects a VTU holding one (it knows numeric arrays only), so the VTU
// stores text as UTF-8 bytes, every entry followed by a '\0'.
enum class TextArrays : std::uint8_t { strings, bytes };

[[noreturn]] void invalid(const std::string& what, const std::string& message) {
  throw std::invalid_argument(what + ": " + message);
}

std::string str(std::size_t n) { return std::to_string(n); }

// Empty arrays are left out: meshio cannot read a compressed array of no values.
void add_text(vtkFieldData* fields, const char* name, const std::vector<std::string>& values, TextArrays mode) {
  if (values.empty()) return;
  if (mode == TextArrays::strings) {
    vtkNew<vtkStringArray> array;
    array->SetName(name);
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
    fields->AddArray(array);
    return;
  }
  std::vector<unsigned char> bytes;
  for (const auto& v : values) {
    bytes.insert(bytes.end(), v.begin(), v.end());
    bytes.push_back(0);
  }
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), array->GetPointer(0));
  fields->AddArray(array);
}

void add_crs(vtkFieldData* fields, const CoordinateSystem& crs, TextArrays mode) {
  add_text(fields, "crs_name", {crs.name}, mode);
  add_text(fields, "crs_projection", {crs.projection}, mode);
  add_text(fields, "crs_datum", {crs.datum}, mode);
  add_text(fields, "crs_axis_names", {crs.axis_names.begin(), crs.axis_names.end()}, mode);
  add_text(fields, "crs_axis_units", {crs.axis_units.begin(), crs.axis_units.end()}, mode);
  vtkNew<vtkIntArray> depth;
  depth->SetName("crs_z_was_depth");
  depth->InsertNextValue(crs.z_was_depth ? 1 : 0);
  fields->AddArray(depth);
  if (!crs.map_axes.empty()) {
    vtkNew<vtkDoubleArray> axes;
    axes->SetName("crs_map_axes");
    axes->SetNumberOfValues(static_cast<vtkIdType>(crs.map_axes.size()));
    std::copy(crs.map_axes.begin(), crs.map_axes.end(), axes->GetPointer(0));
    fields->AddArray(axes);
  }
}

template <class Array, class T>
vtkSmartPointer<Array> make_array(const char* name, const std::vector<T>& values) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

template <class T>
vtkSmartPointer<vtkCellArray> make_cells(const std::vector<T>& offsets, const std::vector<T>& connectivity) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(make_array<vtkIdTypeArray>("offsets", offsets),
                 make_array<vtkIdTypeArray>("connectivity", connectivity));
  return cells;
}

vtkSmartPointer<vtkDoubleArray> make_points_array(const std::vector<double>& xyz) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
  std::copy(xyz.begin(), xyz.end(), array->GetPointer(0));
  return array;
}

vtkSmartPointer<vtkDoubleArray> make_named_array(const NamedArray& named) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(named.name.c_str());
  array->SetNumberOfComponents(named.components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(named.size()));
  std::copy(named.values.begin(), named.values.end(), array->GetPointer(0));
  return array;
}

// Names unique and non-empty, sizes matching the entity count; `reserved` is written by us.
void check_arrays(const std::vector<NamedArray>& arrays, std::size_t count, const std::string& what,
                  std::string_view reserved = {}) {
  std::set<std::string_view> names;
  for (const auto& a : arrays) {
    if (a.name.empty()) invalid(what, "an array has no name");
    if (a.name == reserved) invalid(what, "the array name '" + a.name + "' is reserved by the VTK writer");
    if (!names.insert(a.name).second) invalid(what, "two arrays are named '" + a.name + "'");
    if (a.components < 1) invalid(what, "array '" + a.name + "' has " + std::to_string(a.components) + " components");
    if (a.values.size() != count * static_cast<std::size_t>(a.components))
      invalid(what, "array '" + a.name + "' has " + str(a.values.size()) + " values, expected " + str(count) + " x " +
                        std::to_string(a.components));
  }
}

// ---------------------------------------------------------------------------------------------- BasinModel

struct SurfaceRef {
  const Surface* surface;
  SurfaceRole role;
};

struct VertexArrayColumn {
  std::string name;
  int components;
};

class PolyDataBuilder {
 public:
  explicit PolyDataBuilder(const BasinModel& model) : model_(model) {
    for (auto role : kRoles) {
      first_[static_cast<std::size_t>(role)] = surfaces_.size();
      for (const auto& s : model.surfaces(role)) surfaces_.push_back({&s, role});
    }
  }

  vtkSmartPointer<vtkPolyData> build() {
    for (std::size_t g = 0; g < surfaces_.size(); ++g) add_surface(g);
    auto data = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetData(make_points_array(xyz_));
    data->SetPoints(points);
    data->SetLines(make_cells(line_offsets_, line_connectivity_));
    data->SetPolys(make_cells(poly_offsets_, poly_connectivity_));
    // VTK numbers polydata cells verts, lines, polys: line values come first.
    auto cells = data->GetCellData();
    for (auto* column : {&surface_, &role_, &part_, &border_tag_}) {
      column->lines.insert(column->lines.end(), column->polys.begin(), column->polys.end());
      cells->AddArray(make_array<vtkIntArray>(column->name, column->lines));
    }
    add_point_arrays(data->GetPointData());
    add_fields(data->GetFieldData());
    return data;
  }

 private:
  struct Column {
    const char* name;
    std::vector<int> lines, polys;
  };

  static std::string describe(const Surface& s, SurfaceRole role) {
    return std::string(to_string(role)) + " '" + s.name + "'";
  }

  int surface_index(const BorderTag& tag, const std::string& what) const {
    const auto& list = model_.surfaces(tag.role);
    if (tag.index < 0 || static_cast<std::size_t>(tag.index) >= list.size())
      invalid(what, "an edge is tagged with " + std::string(to_string(tag.role)) + " " + std::to_string(tag.index) +
                        ", but the model has " + str(list.size()));
    return static_cast<int>(first_[static_cast<std::size_t>(tag.role)] + static_cast<std::size_t>(tag.index));
  }

  void add_surface(std::size_t g) {
    const Surface& s = *surfaces_[g].surface;
    const auto role = static_cast<int>(surfaces_[g].role);
    const auto& mesh = s.mesh;
    const std::string what = describe(s, surfaces_[g].role);
    if (!s.face_part.empty() && s.face_part.size() != mesh.n_faces())
      invalid(what, "face_part has " + str(s.face_part.size()) + " values for " + str(mesh.n_faces()) + " faces");
    if (!s.edge_tag.empty() && s.edge_tag.size() != mesh.n_edges())
      invalid(what, "edge_tag has " + str(s.edge_tag.size()) + " values for " + str(mesh.n_edges()) + " edges");
    check_arrays(s.vertex_arrays, mesh.n_vertices(), what);

    const auto base = static_cast<vtkIdType>(xyz_.size() / 3);
    first_point_.push_back(base);
    for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
      const auto& p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
      xyz_.insert(xyz_.end(), {p[0], p[1], p[2]});
    }
    const auto part_of = [&](OpenMesh::FaceHandle f) {
      return f.is_valid() && !s.face_part.empty() ? s.face_part[static_cast<std::size_t>(f.idx())] : -1;
    };
    for (auto f : mesh.faces()) {
      for (auto v : mesh.fv_range(f)) poly_connectivity_.push_back(base + v.idx());
      poly_offsets_.push_back(static_cast<vtkIdType>(poly_connectivity_.size()));
      surface_.polys.push_back(static_cast<int>(g));
      role_.polys.push_back(role);
      part_.polys.push_back(part_of(f));
      border_tag_.polys.push_back(kNotAnEdge);
    }
    for (auto e : mesh.edges()) {
      const bool tagged = !s.edge_tag.empty() && s.edge_tag[static_cast<std::size_t>(e.idx())].tagged();
      if (!tagged && !mesh.is_boundary(e)) continue;
      // Run along the edge's face, so a line follows that triangle's orientation and takes its part.
      auto h = mesh.halfedge_handle(e, 0);
      if (mesh.is_boundary(h)) h = mesh.opposite_halfedge_handle(h);
      line_connectivity_.push_back(base + mesh.from_vertex_handle(h).idx());
      line_connectivity_.push_back(base + mesh.to_vertex_handle(h).idx());
      line_offsets_.push_back(static_cast<vtkIdType>(line_connectivity_.size()));
      surface_.lines.push_back(static_cast<int>(g));
      role_.lines.push_back(role);
      part_.lines.push_back(part_of(mesh.face_handle(h)));
      border_tag_.lines.push_back(tagged ? surface_index(s.edge_tag[static_cast<std::size_t>(e.idx())], what)
                                         : kUntagged);
    }
    for (const auto& a : s.vertex_arrays) {
      auto known = std::find_if(columns_.begin(), columns_.end(), [&](const auto& c) { return c.name == a.name; });
      if (known == columns_.end())
        columns_.push_back({a.name, a.components});
      else if (known->components != a.components)
        invalid(what, "vertex array '" + a.name + "' has " + std::to_string(a.components) +
                          " components, another surface's has " + std::to_string(known->components));
    }
  }

  // One point array per vertex-array name, in order of first appearance; NaN where a surface lacks it.
  void add_point_arrays(vtkPointData* points) const {
    const auto count = static_cast<vtkIdType>(xyz_.size() / 3);
    for (const auto& column : columns_) {
      vtkNew<vtkDoubleArray> array;
      array->SetName(column.name.c_str());
      array->SetNumberOfComponents(column.components);
      array->SetNumberOfTuples(count);
      double* values = array->GetPointer(0);
      std::fill_n(values, count * column.components, std::numeric_limits<double>::quiet_NaN());
      for (std::size_t g = 0; g < surfaces_.size(); ++g)
        for (const auto& a : surfaces_[g].surface->vertex_arrays)
          if (a.name == column.name)
            std::copy(a.values.begin(), a.values.end(), values + first_point_[g] * column.components);
      points->AddArray(array);
    }
  }

  void add_fields(vtkFieldData* fields) const {
    std::vector<std::string> names, types, role_names;
    for (const auto& ref : surfaces_) {
      names.push_back(ref.surface->name);
      types.push_back(ref.surface->geological_type);
    }
    for (auto role : kRoles) role_names.emplace_back(to_string(role));
    add_text(fields, "model_name", {model_.name}, TextArrays::strings);
    add_text(fields, "surface_names", names, TextArrays::strings);
    add_text(fields, "surface_geological_types", types, TextArrays::strings);
    add_text(fields, "role_names", role_names, TextArrays::strings);
    add_crs(fields, model_.crs, TextArrays::strings);
  }

  const BasinModel& model_;
  std::vector<SurfaceRef> surfaces_;
  std::array<std::size_t, kRoles.size()> first_{};  // index in surfaces_ of each role's first surface
  std::vector<vtkIdType> first_point_;              // per surface: index of its first point
  std::vector<double> xyz_;
  std::vector<vtkIdType> line_offsets_{0}, line_connectivity_, poly_offsets_{0}, poly_connectivity_;
  Column surface_{"surface", {}, {}}, role_{"role", {}, {}}, part_{"part", {}, {}}, border_tag_{"border_tag", {}, {}};
  std::vector<VertexArrayColumn> columns_;
};

// ---------------------------------------------------------------------------------------------- VolumeMesh

bool has_faces(const VolumeMesh& mesh) { return mesh.face_offsets.size() > 1; }

void check_offsets(const std::vector<MeshIndex>& offsets, std::size_t count, std::size_t connectivity,
                   const std::string& what) {
  if (offsets.size() != count + 1)
    invalid("VolumeMesh", what + " offsets have " + str(offsets.size()) + " values for " + str(count) + " entries");
  if (offsets.front() != 0) invalid("VolumeMesh", what + " offsets do not start at 0");
  if (!std::is_sorted(offsets.begin(), offsets.end())) invalid("VolumeMesh", what + " offsets decrease");
  if (static_cast<std::size_t>(offsets.back()) != connectivity)
    invalid("VolumeMesh", what + " offsets end at " + std::to_string(offsets.back()) + ", connectivity has " +
                              str(connectivity) + " values");
}

void check_nodes(const std::vector<MeshIndex>& nodes, std::size_t point_count, const std::string& what) {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i] < 0 || static_cast<std::size_t>(nodes[i]) >= point_count)
      invalid("VolumeMesh", what + " connectivity[" + str(i) + "] = " + std::to_string(nodes[i]) +
                                " is not one of the " + str(point_count) + " points");
}

void check(const VolumeMesh& mesh) {
  if (mesh.points.size() % 3 != 0)
    invalid("VolumeMesh", str(mesh.points.size()) + " coordinates is not x y z per point");
  check_offsets(mesh.offsets, mesh.cell_count(), mesh.connectivity.size(), "cell");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const int nodes = node_count(static_cast<CellType>(mesh.cell_types[c]));
    if (nodes == 0)
      invalid("VolumeMesh", "cell " + str(c) + " has the unknown type " + std::to_string(mesh.cell_types[c]));
    if (mesh.offsets[c + 1] - mesh.offsets[c] != nodes)
      invalid("VolumeMesh", "cell " + str(c) + " (" +
                                std::string(to_string(static_cast<CellType>(mesh.cell_types[c]))) + ") has " +
                                std::to_string(mesh.offsets[c + 1] - mesh.offsets[c]) + " nodes");
  }
  check_nodes(mesh.connectivity, mesh.point_count(), "cell");
  check_arrays(mesh.point_data, mesh.point_count(), "VolumeMesh point data");
  check_arrays(mesh.cell_data, mesh.cell_count(), "VolumeMesh cell data", "cell_type");

  const std::size_t faces = mesh.face_offsets.size() - (mesh.face_offsets.empty() ? 0 : 1);
  check_offsets(mesh.face_offsets, faces, mesh.face_connectivity.size(), "face");
  for (std::size_t f = 0; f < faces; ++f)
    if (mesh.face_offsets[f + 1] - mesh.face_offsets[f] < 3)
      invalid("VolumeMesh", "face " + str(f) + " has fewer than 3 nodes");
  check_nodes(mesh.face_connectivity, mesh.point_count(), "face");
  if (mesh.face_tag.size() != faces)
    invalid("VolumeMesh", str(mesh.face_tag.size()) + " face tags for " + str(faces) + " faces");
  for (std::size_t f = 0; f < faces; ++f)
    if (mesh.face_tag[f] < -1 || mesh.face_tag[f] >= static_cast<std::int64_t>(mesh.face_tag_names.size()))
      invalid("VolumeMesh", "face " + str(f) + " has the tag " + std::to_string(mesh.face_tag[f]) + ", but there are " +
                                str(mesh.face_tag_names.size()) + " face tag names");
}

// ---------------------------------------------------------------------------------------------- TriangleMesh2D

void check(const TriangleMesh2D& mesh) {
  if (mesh.points.size() % 2 != 0)
    invalid("TriangleMesh2D", str(mesh.points.size()) + " coordinates is not x y per point");
  if (mesh.triangles.size() % 3 != 0)
    invalid("TriangleMesh2D", str(mesh.triangles.size()) + " point ids is not 3 per triangle");
  check_nodes(mesh.triangles, mesh.point_count(), "triangle");
  check_arrays(mesh.point_data, mesh.point_count(), "TriangleMesh2D point data");
  check_arrays(mesh.cell_data, mesh.triangle_count(), "TriangleMesh2D cell data");
}

// ---------------------------------------------------------------------------------------------- files

// "ERROR: In ./IO/XML/vtkXMLWriter.cxx, line 649\nvtkXMLPolyDataWriter (0x55d0c...): Error opening ..."
// -> "Error opening ...": the reader wants the reason, not VTK's source line and object address.
std::string clean_vtk_message(std::string message) {
  if (message.starts_with("ERROR: In ")) message.erase(0, std::min(message.size(), message.find('\n') + 1));
  if (auto colon = message.find("): "); colon != std::string::npos && message.starts_with("vtk"))
    message.erase(0, colon + 3);
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  return message;
}

void keep_first_error(vtkObject*, unsigned long, void* client, void* call) {
  auto& message = *static_cast<std::string*>(client);
  if (message.empty() && call != nullptr) message = clean_vtk_message(static_cast<const char*>(call));
}

// By default binary appended, raw, zlib, 64-bit ids and block headers: compact, exact, and big-mesh safe.
void write_xml(vtkXMLWriter* writer, vtkDataObject* data, const AtomicFile& file,
               VtuEncoding encoding = VtuEncoding::compressed) {
  writer->SetInputData(data);
  writer->SetFileName(file.temporary().c_str());
  if (encoding == VtuEncoding::ascii) {
    writer->SetDataModeToAscii();
  } else {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
  }
  if (encoding == VtuEncoding::compressed)
    writer->SetCompressorTypeToZLib();
  else
    writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  writer->SetIdTypeToInt64();
  // Observers on the writer and its executive keep VTK's message for the
  // exception; with an observer, VTK prints nothing to stderr.
  std::string error;
  vtkNew<vtkCallbackCommand> on_error;
  on_error->SetCallback(keep_first_error);
  on_error->SetClientData(&error);
  const auto writer_tag = writer->AddObserver(vtkCommand::ErrorEvent, on_error);
  const auto executive_tag = writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, on_error);
  const int written = writer->Write();
  writer->GetExecutive()->RemoveObserver(executive_tag);
  writer->RemoveObserver(writer_tag);
  if (written != 1 || writer->GetErrorCode() != 0 || !error.empty()) {
    if (error.empty()) error = "VTK error code " + std::to_string(writer->GetErrorCode());
    throw std::runtime_error("cannot write " + file.target().string() + ": " + error);
  }
}

}  // namespace

vtkSmartPointer<vtkPolyData> to_polydata(const BasinModel& model) { return PolyDataBuilder(model).build(); }

vtkSmartPointer<vtkUnstructuredGrid> to_unstructured_grid(const VolumeMesh& mesh) {
  check(mesh);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetData(make_points_array(mesh.points));
  grid->SetPoints(points);
  grid->SetCells(make_array<vtkUnsignedCharArray>("types", mesh.cell_types),
                 make_cells(mesh.offsets, mesh.connectivity));
  for (const auto& a : mesh.point_data) grid->GetPointData()->AddArray(make_named_array(a));
  for (const auto& a : mesh.cell_data) grid->GetCellData()->AddArray(make_named_array(a));
  grid->GetCellData()->AddArray(make_array<vtkUnsignedCharArray>("cell_type", mesh.cell_types));
  add_crs(grid->GetFieldData(), mesh.crs, TextArrays::bytes);
  add_text(grid->GetFieldData(), "face_tag_names", mesh.face_tag_names, TextArrays::bytes);
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> to_unstructured_grid(const TriangleMesh2D& mesh) {
  check(mesh);
  std::vector<double> xyz(mesh.point_count() * 3, 0.0);
  for (std::size_t i = 0; i < mesh.point_count(); ++i) {
    xyz[3 * i] = mesh.points[2 * i];
    xyz[3 * i + 1] = mesh.points[2 * i + 1];
  }
  std::vector<vtkIdType> offsets(mesh.triangle_count() + 1);
  for (std::size_t t = 0; t < offsets.size(); ++t) offsets[t] = static_cast<vtkIdType>(3 * t);
  const std::vector<vtkIdType> connectivity(mesh.triangles.begin(), mesh.triangles.end());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetData(make_points_array(xyz));
  grid->SetPoints(points);
  grid->SetCells(
      make_array<vtkUnsignedCharArray>("types", std::vector<std::uint8_t>(mesh.triangle_count(), VTK_TRIANGLE)),
      make_cells(offsets, connectivity));
  for (const auto& a : mesh.point_data) grid->GetPointData()->AddArray(make_named_array(a));
  for (const auto& a : mesh.cell_data) grid->GetCellData()->AddArray(make_named_array(a));
  add_crs(grid->GetFieldData(), mesh.crs, TextArrays::bytes);
  return grid;
}

vtkSmartPointer<vtkPolyData> to_face_polydata(const VolumeMesh& mesh) {
  check(mesh);
  // Only the points the faces use, in order of first use; mesh_point_id leads back to the VTU.
  std::vector<vtkIdType> local(mesh.point_count(), -1);
  std::vector<vtkIdType> mesh_ids, connectivity;
  std::vector<double> xyz;
  connectivity.reserve(mesh.face_connectivity.size());
  for (auto node : mesh.face_connectivity) {
    auto& id = local[static_cast<std::size_t>(node)];
    if (id < 0) {
      id = static_cast<vtkIdType>(mesh_ids.size());
      mesh_ids.push_back(node);
      const auto* p = &mesh.points[static_cast<std::size_t>(node) * 3];
      xyz.insert(xyz.end(), p, p + 3);
    }
    connectivity.push_back(id);
  }
  const std::vector<vtkIdType> offsets(mesh.face_offsets.begin(), mesh.face_offsets.end());
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetData(make_points_array(xyz));
  data->SetPoints(points);
  data->SetPolys(make_cells(offsets, connectivity));
  data->GetPointData()->AddArray(make_array<vtkIdTypeArray>("mesh_point_id", mesh_ids));
  data->GetCellData()->AddArray(make_array<vtkIntArray>("face_tag", mesh.face_tag));
  add_text(data->GetFieldData(), "face_tag_names", mesh.face_tag_names, TextArrays::strings);
  add_crs(data->GetFieldData(), mesh.crs, TextArrays::strings);
  return data;
}

std::filesystem::path faces_path(const std::filesystem::path& vtu_path) {
  return vtu_path.parent_path() / (vtu_path.stem().string() + "_faces.vtp");
}

void write_vtp(const BasinModel& model, const std::filesystem::path& path) {
  auto data = to_polydata(model);
  AtomicFile file(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  write_xml(writer, data, file);
  file.commit();
}

void write_vtu(const TriangleMesh2D& mesh, const std::filesystem::path& path, VtuEncoding encoding) {
  auto grid = to_unstructured_grid(mesh);
  AtomicFile file(path);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  write_xml(writer, grid, file, encoding);
  file.commit();
}

void write_vtu(const VolumeMesh& mesh, const std::filesystem::path& path, VtuEncoding encoding) {
  auto grid = to_unstructured_grid(mesh);
  AtomicFile file(path);
  std::optional<AtomicFile> faces;
  if (has_faces(mesh)) {
    faces.emplace(faces_path(path));
    add_text(grid->GetFieldData(), "faces_file", {faces->target().filename().string()}, TextArrays::bytes);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  write_xml(writer, grid, file, encoding);
  if (!faces) {
    file.commit();
    return;
  }
  vtkNew<vtkXMLPolyDataWriter> faces_writer;
  write_xml(faces_writer, to_face_polydata(mesh), *faces, encoding);
  // The companion first, so that a VTU on disk always has its faces complete;
  // if the VTU then fails, the companion of this failed write goes too.
  faces->commit();
  try {
    file.commit();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(faces->target(), ignored);
    throw;
  }
}

}  // namespace basinmesh
