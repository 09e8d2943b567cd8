// readers.vtu / readers.vtp core: VTK data sets and files -> VolumeMesh / BasinModel.
#include "vtk_readers.hpp"

#include "openmesh_capture.hpp"
#include "vtk_errors.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataReader.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace basinmesh {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& message) {
  throw std::runtime_error(name + ": " + message);
}

void note(VtkReadNotes* notes, std::string message) {
  if (notes) notes->messages.push_back(std::move(message));
}

std::string lower_extension(const std::filesystem::path& path) {
  auto ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Text in field data: a vtkStringArray, or UInt8 bytes with every entry ended by '\0' (what the VTU holds).
std::optional<std::vector<std::string>> texts(vtkFieldData* fields, const char* name) {
  if (!fields) return std::nullopt;
  auto* array = fields->GetAbstractArray(name);
  if (!array) return std::nullopt;
  std::vector<std::string> out;
  if (auto* strings = vtkStringArray::SafeDownCast(array)) {
    for (vtkIdType i = 0; i < strings->GetNumberOfValues(); ++i) out.push_back(strings->GetValue(i));
    return out;
  }
  if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(array)) {
    std::string current;
    for (vtkIdType i = 0; i < bytes->GetNumberOfValues(); ++i) {
      const auto c = static_cast<char>(bytes->GetValue(i));
      if (c == '\0') {
        out.push_back(current);
        current.clear();
      } else {
        current += c;
      }
    }
    return out;
  }
  return std::nullopt;
}

CoordinateSystem crs_from(vtkFieldData* fields) {
  CoordinateSystem crs;
  const auto one = [&](const char* name, std::string& target) {
    if (auto t = texts(fields, name); t && t->size() == 1) target = t->front();
  };
  one("crs_name", crs.name);
  one("crs_projection", crs.projection);
  one("crs_datum", crs.datum);
  if (auto t = texts(fields, "crs_axis_names"); t && t->size() == 3)
    std::copy(t->begin(), t->end(), crs.axis_names.begin());
  if (auto t = texts(fields, "crs_axis_units"); t && t->size() == 3)
    std::copy(t->begin(), t->end(), crs.axis_units.begin());
  if (auto* depth = fields ? fields->GetArray("crs_z_was_depth") : nullptr; depth && depth->GetNumberOfTuples() == 1)
    crs.z_was_depth = depth->GetTuple1(0) != 0;
  if (auto* axes = fields ? fields->GetArray("crs_map_axes") : nullptr)
    for (vtkIdType i = 0; i < axes->GetNumberOfTuples() * axes->GetNumberOfComponents(); ++i)
      crs.map_axes.push_back(
          axes->GetComponent(i / axes->GetNumberOfComponents(), static_cast<int>(i % axes->GetNumberOfComponents())));
  return crs;
}

std::vector<double> points_of(vtkPointSet* data, const std::string& name, VtkReadNotes* notes) {
  std::vector<double> xyz;
  auto* points = data->GetPoints();
  if (!points) return xyz;
  if (points->GetDataType() != VTK_DOUBLE)
    note(notes, name + ": points are stored as " + std::string(points->GetData()->GetDataTypeAsString()) +
                    ", not Float64: read at that precision");
  const auto n = points->GetNumberOfPoints();
  if (n > std::numeric_limits<MeshIndex>::max())
    fail(name, std::to_string(n) + " points: a mesh holds at most 2^31 - 1");
  xyz.resize(static_cast<std::size_t>(n) * 3);
  for (vtkIdType i = 0; i < n; ++i) points->GetPoint(i, &xyz[static_cast<std::size_t>(i) * 3]);
  for (std::size_t i = 0; i < xyz.size(); ++i)
    if (!std::isfinite(xyz[i]))
      fail(name,
           "point " + std::to_string(i / 3) + " has a coordinate that is not finite (" + std::to_string(xyz[i]) + ")");
  return xyz;
}

// Numeric arrays of `data`, for the entities listed in `keep` (all when empty); text arrays are skipped.
std::vector<NamedArray> arrays_of(vtkFieldData* data, vtkIdType count, const std::vector<vtkIdType>* keep,
                                  const std::string& what, VtkReadNotes* notes, std::string_view reserved = {}) {
  std::vector<NamedArray> arrays;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    auto* abstract = data->GetAbstractArray(i);
    const std::string name = abstract && abstract->GetName() ? abstract->GetName() : "array_" + std::to_string(i);
    auto* array = vtkDataArray::SafeDownCast(abstract);
    if (!array) {
      note(notes, what + " array '" + name + "' is not numeric: skipped");
      continue;
    }
    if (name == reserved) continue;
    if (array->GetNumberOfTuples() != count) {
      note(notes, what + " array '" + name + "' has " + std::to_string(array->GetNumberOfTuples()) + " tuples for " +
                      std::to_string(count) + " entities: skipped");
      continue;
    }
    NamedArray a{name, array->GetNumberOfComponents(), {}};
    const auto k = static_cast<std::size_t>(a.components);
    const auto put = [&](vtkIdType t) {
      for (std::size_t c = 0; c < k; ++c) a.values.push_back(array->GetComponent(t, static_cast<int>(c)));
    };
    a.values.reserve((keep ? keep->size() : static_cast<std::size_t>(count)) * k);
    if (keep)
      for (auto t : *keep) put(t);
    else
      for (vtkIdType t = 0; t < count; ++t) put(t);
    arrays.push_back(std::move(a));
  }
  return arrays;
}

std::optional<CellType> volume_type(int vtk) {
  switch (vtk) {
    case VTK_TETRA:
      return CellType::tetra;
    case VTK_HEXAHEDRON:
      return CellType::hexahedron;
    case VTK_WEDGE:
      return CellType::wedge;
    case VTK_PYRAMID:
      return CellType::pyramid;
    default:
      return std::nullopt;
  }
}

// Reads one file with a VTK reader, every message caught; throws naming the file.
template <class Reader>
void run_reader(Reader* reader, const std::filesystem::path& path, bool xml, VtkReadNotes* notes) {
  if (!std::filesystem::exists(path)) fail(path.string(), "no such file");
  if (std::filesystem::file_size(path) == 0) fail(path.string(), "the file is empty");
  VtkErrors errors;
  if constexpr (std::is_base_of_v<vtkXMLReader, Reader>) {
    if (xml) errors.watch_xml(reader);
  } else {
    errors.watch(reader);
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  if (!errors.errors().empty()) fail(path.string(), errors.errors().front());
  if constexpr (std::is_base_of_v<vtkXMLReader, Reader>) {
    if (reader->GetErrorCode() != 0) fail(path.string(), "VTK error code " + std::to_string(reader->GetErrorCode()));
  }
  for (const auto& w : errors.warnings()) note(notes, path.string() + ": VTK: " + w);
}

// The DATASET of a legacy file ("UNSTRUCTURED_GRID", "POLYDATA"), empty when the head is not one.
std::string legacy_dataset(std::string_view head) {
  if (!head.starts_with("# vtk DataFile Version")) return {};
  std::size_t pos = 0;
  for (int line = 0; line < 6 && pos < head.size(); ++line) {
    auto end = head.find('\n', pos);
    if (end == std::string_view::npos) end = head.size();
    auto text = head.substr(pos, end - pos);
    pos = end + 1;
    if (text.starts_with("DATASET ")) {
      std::string kind(text.substr(8));
      while (!kind.empty() && std::isspace(static_cast<unsigned char>(kind.back()))) kind.pop_back();
      std::transform(kind.begin(), kind.end(), kind.begin(),
                     [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      return kind;
    }
  }
  return "?";
}

std::string file_head(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

Identification identify_vtk(const std::filesystem::path& path, std::string_view head, std::string_view xml_type,
                            std::string_view legacy, std::string_view extension, bool claim_unknown_legacy) {
  const auto ext = lower_extension(path);
  if (head.find("<VTKFile") != std::string_view::npos) {
    const auto type = head.find("type=\"");
    if (type == std::string_view::npos) return ext == extension ? Identification::unknown : Identification::no;
    return head.substr(type + 6).starts_with(std::string(xml_type) + "\"") ? Identification::yes : Identification::no;
  }
  const auto dataset = legacy_dataset(head);
  if (!dataset.empty())
    return dataset == legacy ? Identification::yes
                             : (dataset == "?" && claim_unknown_legacy ? Identification::unknown : Identification::no);
  if (ext == extension || (ext == ".vtk" && claim_unknown_legacy)) return Identification::unknown;
  return Identification::no;
}

}  // namespace

// ------------------------------------------------------------------------------------------- VolumeMesh

VolumeMesh volume_mesh_from(vtkUnstructuredGrid* grid, const std::string& name, const VtuReadOptions& options,
                            VtkReadNotes* notes) {
  VolumeMesh mesh;
  mesh.points = points_of(grid, name, notes);
  const auto points = static_cast<vtkIdType>(mesh.point_count());
  const auto cells = grid->GetNumberOfCells();
  std::vector<vtkIdType> kept;
  std::map<int, std::size_t> skipped;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c) {
    const int vtk = grid->GetCellType(c);
    const auto type = volume_type(vtk);
    if (!type) {
      if (!options.skip_other_cells)
        fail(name, "cell " + std::to_string(c) + " has VTK type " + std::to_string(vtk) +
                       "; a VolumeMesh holds tetra (10), hexahedron (12), wedge (13) and pyramid (14) (set "
                       "skip_other_cells to drop the others)");
      ++skipped[vtk];
      continue;
    }
    grid->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != node_count(*type))
      fail(name, "cell " + std::to_string(c) + " (" + std::string(to_string(*type)) + ") has " +
                     std::to_string(ids->GetNumberOfIds()) + " points");
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
      const auto p = ids->GetId(i);
      if (p < 0 || p >= points)
        fail(name, "cell " + std::to_string(c) + " names point " + std::to_string(p) + ", but there are " +
                       std::to_string(points) + " points");
      mesh.connectivity.push_back(static_cast<MeshIndex>(p));
    }
    mesh.cell_types.push_back(static_cast<std::uint8_t>(*type));
    mesh.offsets.push_back(static_cast<MeshIndex>(mesh.connectivity.size()));
    kept.push_back(c);
  }
  for (auto [vtk, n] : skipped)
    note(notes, name + ": skipped " + std::to_string(n) + " cells of VTK type " + std::to_string(vtk));
  mesh.point_data = arrays_of(grid->GetPointData(), points, nullptr, name + ": point", notes);
  // `cell_type` is the writer's copy of the types: not data of the mesh.
  mesh.cell_data =
      arrays_of(grid->GetCellData(), cells, skipped.empty() ? nullptr : &kept, name + ": cell", notes, "cell_type");
  mesh.crs = crs_from(grid->GetFieldData());
  if (auto t = texts(grid->GetFieldData(), "face_tag_names")) mesh.face_tag_names = *t;
  return mesh;
}

VolumeMesh read_vtu(const std::filesystem::path& path, const VtuReadOptions& options, VtkReadNotes* notes) {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  const auto head = file_head(path);
  if (!legacy_dataset(head).empty()) {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->ReadAllScalarsOn();
    reader->ReadAllVectorsOn();
    reader->ReadAllFieldsOn();
    run_reader(reader.Get(), path, false, notes);
    if (!reader->IsFileUnstructuredGrid()) fail(path.string(), "the legacy VTK file is not an UNSTRUCTURED_GRID");
    grid = reader->GetOutput();
  } else {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    run_reader(reader.Get(), path, true, notes);
    grid = reader->GetOutput();
  }
  auto mesh = volume_mesh_from(grid, path.string(), options, notes);
  const auto companion = texts(grid->GetFieldData(), "faces_file");
  if (!companion || companion->size() != 1 || !options.faces) return mesh;
  // The tagged faces: polygons over the companion's points, mesh_point_id leads back to ours.
  const auto faces_path = path.parent_path() / companion->front();
  if (!std::filesystem::exists(faces_path))
    fail(path.string(),
         "its faces are in " + faces_path.string() + ", which is missing (read with faces off to ignore them)");
  vtkNew<vtkXMLPolyDataReader> reader;
  run_reader(reader.Get(), faces_path, true, notes);
  auto* faces = reader->GetOutput();
  auto* ids = vtkDataArray::SafeDownCast(faces->GetPointData()->GetAbstractArray("mesh_point_id"));
  auto* tags = vtkDataArray::SafeDownCast(faces->GetCellData()->GetAbstractArray("face_tag"));
  if (!ids || ids->GetNumberOfTuples() != faces->GetNumberOfPoints())
    fail(faces_path.string(), "expected a point array mesh_point_id with one value per point");
  if (!tags || tags->GetNumberOfTuples() != faces->GetNumberOfCells())
    fail(faces_path.string(), "expected a cell array face_tag with one value per polygon");
  if (faces->GetNumberOfCells() != faces->GetNumberOfPolys()) fail(faces_path.string(), "expected polygons only");
  vtkNew<vtkIdList> cell;
  for (vtkIdType f = 0; f < faces->GetNumberOfCells(); ++f) {
    faces->GetCellPoints(f, cell);
    for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i) {
      const auto local = cell->GetId(i);
      const auto p = static_cast<std::int64_t>(ids->GetTuple1(local));
      if (local < 0 || local >= ids->GetNumberOfTuples() || p < 0 || p >= static_cast<std::int64_t>(mesh.point_count()))
        fail(faces_path.string(), "polygon " + std::to_string(f) + " names a point that is not one of the mesh's");
      mesh.face_connectivity.push_back(p);
    }
    mesh.face_offsets.push_back(static_cast<MeshIndex>(mesh.face_connectivity.size()));
    const auto tag = static_cast<std::int64_t>(tags->GetTuple1(f));
    if (tag < -1 || tag >= static_cast<std::int64_t>(mesh.face_tag_names.size()))
      fail(faces_path.string(), "polygon " + std::to_string(f) + " has the face tag " + std::to_string(tag) +
                                    ", but there are " + std::to_string(mesh.face_tag_names.size()) +
                                    " face tag names");
    mesh.face_tag.push_back(static_cast<std::int32_t>(tag));
  }
  return mesh;
}

// ------------------------------------------------------------------------------------------- BasinModel

BasinModel basin_model_from(vtkPolyData* data, const std::string& name, VtkReadNotes* notes) {
  BasinModel model;
  const auto xyz = points_of(data, name, notes);
  const auto points = static_cast<vtkIdType>(xyz.size() / 3);
  if (data->GetNumberOfStrips() > 0) fail(name, "triangle strips are not supported: expected triangles");
  if (data->GetNumberOfVerts() > 0)
    note(notes, name + ": " + std::to_string(data->GetNumberOfVerts()) + " vertex cells skipped");
  auto* cell_data = data->GetCellData();
  const auto int_array = [&](const char* array_name) -> vtkDataArray* {
    auto* a = vtkDataArray::SafeDownCast(cell_data->GetAbstractArray(array_name));
    if (a && (a->GetNumberOfTuples() != data->GetNumberOfCells() || a->GetNumberOfComponents() != 1))
      fail(name, std::string("cell array ") + array_name + " has the wrong size");
    return a;
  };
  auto* surface_of = int_array("surface");
  auto* role_of = int_array("role");
  auto* part_of = int_array("part");
  auto* border_of = int_array("border_tag");
  const auto fields = data->GetFieldData();
  auto names = texts(fields, "surface_names").value_or(std::vector<std::string>{});
  auto types = texts(fields, "surface_geological_types").value_or(std::vector<std::string>{});
  if (auto n = texts(fields, "model_name"); n && n->size() == 1) model.name = n->front();
  model.crs = crs_from(fields);

  // Cells are numbered verts, lines, polys.
  const vtkIdType first_line = data->GetNumberOfVerts(), first_poly = first_line + data->GetNumberOfLines();
  const vtkIdType cells = first_poly + data->GetNumberOfPolys();
  if (!surface_of) note(notes, name + ": no `surface` cell array: every triangle is one horizon");
  std::size_t surfaces = surface_of ? names.size() : 1;
  const auto surface_index = [&](vtkIdType c) -> std::size_t {
    if (!surface_of) return 0;
    const auto v = surface_of->GetTuple1(c);
    if (!(v >= 0) || v > 1e6 || v != std::floor(v))
      fail(name, "cell " + std::to_string(c) + " has the surface " + std::to_string(v));
    const auto g = static_cast<std::size_t>(v);
    surfaces = std::max(surfaces, g + 1);
    return g;
  };
  std::vector<std::vector<vtkIdType>> triangles, lines;
  std::vector<int> role(surfaces, -1);
  const auto grow = [&](std::size_t g) {
    if (triangles.size() <= g) {
      triangles.resize(g + 1);
      lines.resize(g + 1);
      role.resize(std::max(role.size(), g + 1), -1);
    }
  };
  for (vtkIdType c = first_line; c < cells; ++c) {
    const auto g = surface_index(c);
    grow(g);
    (c < first_poly ? lines : triangles)[g].push_back(c);
    const int r = role_of ? static_cast<int>(role_of->GetTuple1(c)) : 0;
    if (r < 0 || r > 2)
      fail(name,
           "cell " + std::to_string(c) + " has the role " + std::to_string(r) + " (0 horizon, 1 fault, 2 boundary)");
    if (role[g] >= 0 && role[g] != r)
      fail(name, "surface " + std::to_string(g) + " has cells of two roles (" + std::to_string(role[g]) + " and " +
                     std::to_string(r) + ")");
    role[g] = r;
  }
  if (data->GetNumberOfPolys() == 0) fail(name, "expected triangles, found none");
  grow(surfaces - 1);
  // Index of each surface within its role's list: the order write_vtp wrote them in.
  std::vector<std::int32_t> index_in_role(surfaces, 0);
  std::array<std::int32_t, 3> per_role{};
  for (std::size_t g = 0; g < surfaces; ++g) {
    if (role[g] < 0) role[g] = 0;
    index_in_role[g] = per_role[static_cast<std::size_t>(role[g])]++;
  }

  OpenMeshCapture capture;
  vtkNew<vtkIdList> ids;
  auto* point_data = data->GetPointData();
  for (std::size_t g = 0; g < surfaces; ++g) {
    Surface s;
    s.role = static_cast<SurfaceRole>(role[g]);
    s.name = g < names.size()
                 ? names[g]
                 : (surface_of ? "surface_" + std::to_string(g) : std::filesystem::path(name).stem().string());
    if (g < types.size()) s.geological_type = types[g];
    const std::string what = name + ": surface '" + s.name + "'";
    // Its vertices: the points its triangles and lines use, ascending (write_vtp lays them out so).
    std::vector<vtkIdType> used;
    for (const auto* list : {&triangles[g], &lines[g]})
      for (auto c : *list) {
        data->GetCellPoints(c, ids);
        for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) used.push_back(ids->GetId(i));
      }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    if (!used.empty() && (used.front() < 0 || used.back() >= points))
      fail(name, what + " names a point that the file does not have");
    const auto local = [&](vtkIdType p) {
      return TriMesh::VertexHandle(static_cast<int>(std::lower_bound(used.begin(), used.end(), p) - used.begin()));
    };
    for (auto p : used)
      s.mesh.add_vertex(TriMesh::Point(xyz[3 * static_cast<std::size_t>(p)], xyz[3 * static_cast<std::size_t>(p) + 1],
                                       xyz[3 * static_cast<std::size_t>(p) + 2]));
    std::vector<std::int32_t> parts;
    for (auto c : triangles[g]) {
      data->GetCellPoints(c, ids);
      if (ids->GetNumberOfIds() != 3)
        fail(name, "cell " + std::to_string(c) + " is a polygon of " + std::to_string(ids->GetNumberOfIds()) +
                       " points; a BasinModel surface holds triangles");
      const auto f = s.mesh.add_face(local(ids->GetId(0)), local(ids->GetId(1)), local(ids->GetId(2)));
      if (!f.is_valid())
        fail(name, what + ": triangle " + std::to_string(c) + " (" + std::to_string(ids->GetId(0)) + " " +
                       std::to_string(ids->GetId(1)) + " " + std::to_string(ids->GetId(2)) +
                       ") makes the surface non-manifold (OpenMesh: " + capture.text() + ")");
      parts.push_back(part_of ? static_cast<std::int32_t>(part_of->GetTuple1(c)) : -1);
    }
    if (std::any_of(parts.begin(), parts.end(), [](auto p) { return p != -1; })) s.face_part = std::move(parts);
    bool tagged = false;
    std::vector<BorderTag> edge_tag(s.mesh.n_edges());
    for (auto c : lines[g]) {
      data->GetCellPoints(c, ids);
      if (ids->GetNumberOfIds() != 2)
        fail(name,
             "line " + std::to_string(c) + " has " + std::to_string(ids->GetNumberOfIds()) + " points; expected 2");
      const auto h = s.mesh.find_halfedge(local(ids->GetId(0)), local(ids->GetId(1)));
      if (!h.is_valid())
        fail(name, what + ": line " + std::to_string(c) + " joins points " + std::to_string(ids->GetId(0)) + " and " +
                       std::to_string(ids->GetId(1)) + ", which are not an edge of its triangles");
      const auto tag = border_of ? static_cast<std::int64_t>(border_of->GetTuple1(c)) : -1;
      if (tag < 0) continue;
      if (static_cast<std::size_t>(tag) >= surfaces)
        fail(name, what + ": line " + std::to_string(c) + " has the border_tag " + std::to_string(tag) +
                       ", but there are " + std::to_string(surfaces) + " surfaces");
      edge_tag[static_cast<std::size_t>(s.mesh.edge_handle(h).idx())] = BorderTag{
          static_cast<SurfaceRole>(role[static_cast<std::size_t>(tag)]), index_in_role[static_cast<std::size_t>(tag)]};
      tagged = true;
    }
    if (tagged) s.edge_tag = std::move(edge_tag);
    // A point array belongs to the surfaces where it is not all NaN (write_vtp fills NaN elsewhere).
    for (int i = 0; i < point_data->GetNumberOfArrays(); ++i) {
      auto* array = point_data->GetArray(i);
      if (!array || !array->GetName() || array->GetNumberOfTuples() != points) continue;
      NamedArray a{array->GetName(), array->GetNumberOfComponents(), {}};
      bool any = false;
      for (auto p : used)
        for (int k = 0; k < a.components; ++k) {
          a.values.push_back(array->GetComponent(p, k));
          any = any || !std::isnan(a.values.back());
        }
      if (any) s.vertex_arrays.push_back(std::move(a));
    }
    model.surfaces(s.role).push_back(std::move(s));
  }
  return model;
}

BasinModel read_vtp(const std::filesystem::path& path, VtkReadNotes* notes) {
  vtkSmartPointer<vtkPolyData> data;
  if (!legacy_dataset(file_head(path)).empty()) {
    vtkNew<vtkPolyDataReader> reader;
    reader->ReadAllScalarsOn();
    reader->ReadAllVectorsOn();
    reader->ReadAllFieldsOn();
    run_reader(reader.Get(), path, false, notes);
    if (!reader->IsFilePolyData()) fail(path.string(), "the legacy VTK file is not POLYDATA");
    data = reader->GetOutput();
  } else {
    vtkNew<vtkXMLPolyDataReader> reader;
    run_reader(reader.Get(), path, true, notes);
    data = reader->GetOutput();
  }
  auto model = basin_model_from(data, path.string(), notes);
  if (model.name.empty()) model.name = path.stem().string();
  return model;
}

Identification identify_vtu(const std::filesystem::path& path, std::string_view head) {
  return identify_vtk(path, head, "UnstructuredGrid", "UNSTRUCTURED_GRID", ".vtu", true);
}

Identification identify_vtp(const std::filesystem::path& path, std::string_view head) {
  return identify_vtk(path, head, "PolyData", "POLYDATA", ".vtp", false);
}

}  // namespace basinmesh
