#include "mesh_samples.hpp"

#include <basinmesh/json_writer.hpp>

#include <array>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace basinmesh::test {
namespace {

constexpr Vec3 kOrigin{459621.0512345678, 5934843.0123456789, -1685.5923};

void add_face(VolumeMesh& mesh, std::initializer_list<std::int64_t> nodes, std::int32_t tag) {
  mesh.face_connectivity.insert(mesh.face_connectivity.end(), nodes.begin(), nodes.end());
  mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_connectivity.size()));
  mesh.face_tag.push_back(tag);
}

const double* point(const VolumeMesh& mesh, std::int64_t i) { return &mesh.points[static_cast<std::size_t>(i) * 3]; }

double tet_volume(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6.0;
}

// Tetrahedra of each VTK cell type with positive volume for a positive cell.
constexpr std::array<std::array<int, 4>, 6> kHexTets{
    {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};
constexpr std::array<std::array<int, 4>, 3> kWedgeTets{{{0, 2, 1, 3}, {1, 2, 5, 3}, {1, 5, 4, 3}}};
constexpr std::array<std::array<int, 4>, 2> kPyramidTets{{{0, 1, 2, 4}, {0, 2, 3, 4}}};

}  // namespace

VolumeMesh mixed_mesh() {
  VolumeMesh mesh;
  mesh.crs.name = "Default";
  mesh.crs.projection = "UTM31";
  const Vec3 local[] = {{0, 0, 0},
                        {1, 0, 0},
                        {1, 1, 0},
                        {0, 1, 0},
                        {0, 0, 1},
                        {1, 0, 1},
                        {1, 1, 1},
                        {0, 1, 1},
                        {2, 0, 0},
                        {2, 0, 1},
                        {0.5, 0.5, 1.5},          // 10 apex
                        {-0.5, 1.0 / 3.0, 1.0}};  // 11 tet tip
  for (const auto& p : local) mesh.add_point({kOrigin[0] + p[0], kOrigin[1] + p[1], kOrigin[2] + p[2]});
  mesh.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  mesh.add_cell(CellType::wedge, {1, 2, 8, 5, 6, 9});  // shares the hexahedron's face 1 2 6 5
  mesh.add_cell(CellType::pyramid, {4, 5, 6, 7, 10});  // on the hexahedron's top face
  mesh.add_cell(CellType::tetra, {4, 10, 7, 11});      // shares the pyramid's face 4 7 10
  NamedArray depth{"depth", 1, {}}, displacement{"displacement", 3, {}};
  for (std::size_t i = 0; i < mesh.point_count(); ++i) {
    depth.values.push_back(-mesh.points[3 * i + 2]);
    displacement.values.insert(displacement.values.end(), {0.1 * static_cast<double>(i), -0.2, 1e-300});
  }
  mesh.point_data = {depth, displacement};
  mesh.cell_data = {
      {"layer", 1, {1, 1, 2, 2}},
      {"quality", 1, {1.0, 0.7071067811865476, 0.5, -0.25}},
      {"centroid", 3, {0.5, 0.5, 0.5, 1.3333333333333333, 0.3333333333333333, 0.5, 0.5, 0.5, 1.2, 0, 0.5, 1}}};
  add_face(mesh, {0, 3, 2, 1}, 0);
  add_face(mesh, {1, 2, 6, 5}, 1);
  add_face(mesh, {4, 11, 7}, 2);
  add_face(mesh, {1, 8, 9}, -1);
  mesh.face_tag_names = {"H1", "F1", "boundary", "unused"};
  return mesh;
}

VolumeMesh hex_block(std::size_t nx, std::size_t ny, std::size_t nz, double origin_x) {
  VolumeMesh mesh;
  const auto id = [&](std::size_t i, std::size_t j, std::size_t k) {
    return static_cast<std::int64_t>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  mesh.points.reserve((nx + 1) * (ny + 1) * (nz + 1) * 3);
  for (std::size_t k = 0; k <= nz; ++k)
    for (std::size_t j = 0; j <= ny; ++j)
      for (std::size_t i = 0; i <= nx; ++i)
        mesh.add_point({origin_x + static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)});
  NamedArray layer{"layer", 1, {}};
  const std::size_t cells = nx * ny * nz;
  mesh.cell_types.reserve(cells);
  mesh.offsets.reserve(cells + 1);
  mesh.connectivity.reserve(cells * 8);
  layer.values.reserve(cells);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        mesh.add_cell(CellType::hexahedron,
                      {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                       id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
        layer.values.push_back(static_cast<double>(k + 1));
      }
  mesh.cell_data.push_back(std::move(layer));
  mesh.face_tag_names = {"top", "bottom", "sides"};
  // Outward-facing quads, in the order the hexahedra's faces would list them.
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      add_face(mesh, {id(i, j, nz), id(i + 1, j, nz), id(i + 1, j + 1, nz), id(i, j + 1, nz)}, 0);
      add_face(mesh, {id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)}, 1);
    }
  for (std::size_t k = 0; k < nz; ++k) {
    for (std::size_t i = 0; i < nx; ++i) {
      add_face(mesh, {id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1)}, 2);
      add_face(mesh, {id(i, ny, k), id(i, ny, k + 1), id(i + 1, ny, k + 1), id(i + 1, ny, k)}, 2);
    }
    for (std::size_t j = 0; j < ny; ++j) {
      add_face(mesh, {id(0, j, k), id(0, j, k + 1), id(0, j + 1, k + 1), id(0, j + 1, k)}, 2);
      add_face(mesh, {id(nx, j, k), id(nx, j + 1, k), id(nx, j + 1, k + 1), id(nx, j, k + 1)}, 2);
    }
  }
  return mesh;
}

VolumeMesh tetrahedralize(const VolumeMesh& hexes) {
  VolumeMesh mesh;
  mesh.crs = hexes.crs;
  mesh.points = hexes.points;
  mesh.point_data = hexes.point_data;
  mesh.cell_types.reserve(hexes.cell_count() * 6);
  mesh.offsets.reserve(hexes.cell_count() * 6 + 1);
  mesh.connectivity.reserve(hexes.cell_count() * 24);
  for (const auto& a : hexes.cell_data) mesh.cell_data.push_back({a.name, a.components, {}});
  for (std::size_t c = 0; c < hexes.cell_count(); ++c) {
    if (static_cast<CellType>(hexes.cell_types[c]) != CellType::hexahedron)
      throw std::invalid_argument("tetrahedralize: cell is not a hexahedron");
    const auto* n = &hexes.connectivity[static_cast<std::size_t>(hexes.offsets[c])];
    for (const auto& t : kHexTets) {
      mesh.add_cell(CellType::tetra, {n[t[0]], n[t[1]], n[t[2]], n[t[3]]});
      for (std::size_t a = 0; a < hexes.cell_data.size(); ++a) {
        const auto& src = hexes.cell_data[a];
        const auto k = static_cast<std::size_t>(src.components);
        mesh.cell_data[a].values.insert(mesh.cell_data[a].values.end(), src.values.begin() + static_cast<long>(c * k),
                                        src.values.begin() + static_cast<long>((c + 1) * k));
      }
    }
  }
  // The tetrahedra cut a hexahedron face along its diagonal through node 0 or node 6, which on a
  // grid are the face's lowest and highest point indices: opposite corners, so one diagonal.
  mesh.face_tag_names = hexes.face_tag_names;
  for (std::size_t f = 0; f + 1 < hexes.face_offsets.size(); ++f) {
    const auto* q = &hexes.face_connectivity[static_cast<std::size_t>(hexes.face_offsets[f])];
    std::size_t lo = 0;
    for (std::size_t i = 1; i < 4; ++i)
      if (q[i] < q[lo]) lo = i;
    const std::int64_t a = q[lo], b = q[(lo + 1) % 4], c = q[(lo + 2) % 4], d = q[(lo + 3) % 4];
    add_face(mesh, {a, b, c}, hexes.face_tag[f]);
    add_face(mesh, {a, c, d}, hexes.face_tag[f]);
  }
  return mesh;
}

double cell_volume(const VolumeMesh& mesh, std::size_t c) {
  const auto* n = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c])];
  const auto sum = [&](const auto& tets) {
    double v = 0;
    for (const auto& t : tets)
      v += tet_volume(point(mesh, n[t[0]]), point(mesh, n[t[1]]), point(mesh, n[t[2]]), point(mesh, n[t[3]]));
    return v;
  };
  switch (static_cast<CellType>(mesh.cell_types[c])) {
    case CellType::tetra:
      return tet_volume(point(mesh, n[0]), point(mesh, n[1]), point(mesh, n[2]), point(mesh, n[3]));
    case CellType::hexahedron:
      return sum(kHexTets);
    case CellType::wedge:
      return sum(kWedgeTets);
    case CellType::pyramid:
      return sum(kPyramidTets);
  }
  return 0;
}

void write_arrays(JsonWriter& json, std::string_view key, const std::vector<NamedArray>& arrays) {
  json.key(key).begin_array();
  for (const auto& a : arrays) {
    json.begin_object().key("name").value(a.name).key("components").value(a.components);
    write_list(json, "values", a.values);
    json.end_object();
  }
  json.end_array();
}

void write_mesh_fields(JsonWriter& json, const VolumeMesh& mesh) {
  write_list(json, "points", mesh.points);
  write_list(json, "cell_types", mesh.cell_types);
  write_list(json, "offsets", mesh.offsets);
  write_list(json, "connectivity", mesh.connectivity);
  write_arrays(json, "point_data", mesh.point_data);
  write_arrays(json, "cell_data", mesh.cell_data);
  write_list(json, "face_offsets", mesh.face_offsets);
  write_list(json, "face_connectivity", mesh.face_connectivity);
  write_list(json, "face_tag", mesh.face_tag);
  write_list(json, "face_tag_names", mesh.face_tag_names);
}

int run_sample_writer(int argc, char** argv, const char* program, const char* usage, int min_args, int max_args,
                      const std::function<void(const std::vector<std::string>& args)>& write) {
  if (argc - 1 < min_args || argc - 1 > max_args) {
    std::cerr << "usage: " << program << " " << usage << "\n";
    return 2;
  }
  try {
    write(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 1;
  }
  return 0;
}

std::string to_json(const VolumeMesh& mesh) {
  JsonWriter json(0);
  json.begin_object();
  write_mesh_fields(json, mesh);
  json.end_object();
  return json.str();
}

}  // namespace basinmesh::test
