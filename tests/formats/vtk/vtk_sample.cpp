#include "vtk_sample.hpp"

#include "mesh_samples.hpp"

namespace basinmesh::test {
namespace {
constexpr Vec3 kOrigin{459621.0512345678, 5934843.0123456789, -1685.5923};

CoordinateSystem sample_crs() {
  CoordinateSystem crs;
  crs.name = "Default";
  crs.projection = "UTM31";
  crs.datum = "WGS84";
  crs.axis_names = {"X", "Y", "Z"};
  crs.axis_units = {"m", "m", "ft"};
  crs.z_was_depth = true;
  crs.map_axes = {0.0, 1.0, 0.0, 0.0, 1.0, 0.0};
  return crs;
}
}  // namespace

VolumeMesh sample_volume_mesh() {
  // mixed_mesh's cells, points and arrays; its first three faces and their tag names.
  VolumeMesh mesh = mixed_mesh();
  mesh.crs = sample_crs();
  mesh.face_offsets.resize(4);
  mesh.face_connectivity.resize(static_cast<std::size_t>(mesh.face_offsets.back()));
  mesh.face_tag.resize(3);
  mesh.face_tag_names.resize(3);
  return mesh;
}

BasinModel sample_basin_model() {
  BasinModel model;
  model.name = "two surfaces";
  model.crs = sample_crs();

  Surface horizon;
  horizon.name = "H1";
  horizon.role = SurfaceRole::horizon;
  horizon.geological_type = "top";
  auto& h = horizon.mesh;
  const TriMesh::VertexHandle v[] = {h.add_vertex(TriMesh::Point(kOrigin[0], kOrigin[1], kOrigin[2])),
                                     h.add_vertex(TriMesh::Point(kOrigin[0] + 1, kOrigin[1], kOrigin[2])),
                                     h.add_vertex(TriMesh::Point(kOrigin[0] + 1, kOrigin[1] + 1, kOrigin[2] + 0.25)),
                                     h.add_vertex(TriMesh::Point(kOrigin[0], kOrigin[1] + 1, kOrigin[2]))};
  h.add_face(v[0], v[1], v[2]);
  h.add_face(v[0], v[2], v[3]);
  horizon.face_part = {0, 1};
  horizon.edge_tag.resize(h.n_edges());
  for (auto e : h.edges()) {
    auto a = h.from_vertex_handle(h.halfedge_handle(e, 0)), b = h.to_vertex_handle(h.halfedge_handle(e, 0));
    if ((a == v[1] && b == v[2]) || (a == v[2] && b == v[1]))  // the x = 1 side lies on the fault
      horizon.edge_tag[static_cast<std::size_t>(e.idx())] = {SurfaceRole::fault, 0};
  }
  horizon.vertex_arrays = {{"throw", 1, {0.0, 0.5, 1.0, 1.5}}};

  Surface fault;
  fault.name = "F1";
  fault.role = SurfaceRole::fault;
  fault.geological_type = "fault";
  auto& f = fault.mesh;
  // Vertices first: the order in which function arguments are evaluated is unspecified.
  const auto f0 = f.add_vertex(TriMesh::Point(kOrigin[0] + 1, kOrigin[1], kOrigin[2] - 1));
  const auto f1 = f.add_vertex(TriMesh::Point(kOrigin[0] + 1, kOrigin[1] + 1, kOrigin[2] - 1));
  const auto f2 = f.add_vertex(TriMesh::Point(kOrigin[0] + 1, kOrigin[1] + 0.5, kOrigin[2] + 1));
  f.add_face(f0, f1, f2);

  model.horizons.push_back(std::move(horizon));
  model.faults.push_back(std::move(fault));
  return model;
}

}  // namespace basinmesh::test
