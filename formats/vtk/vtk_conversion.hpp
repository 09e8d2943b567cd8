#pragma once
// BasinModel and VolumeMesh as VTK data sets, and their VTK XML files
// (binary appended, raw, zlib, Float64 points, Int64 ids, UInt64 headers).
// The layout of every array is described in formats/vtk/README.md.
#include <basinmesh/data/basin_model.hpp>
#include <basinmesh/data/triangle_mesh_2d.hpp>
#include <basinmesh/data/volume_mesh.hpp>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <cstdint>
#include <filesystem>

namespace basinmesh {

// Every surface of the model (horizons, faults, boundaries, in that order)
// in one polydata: triangles as polys, border and tagged edges as lines.
// Throws std::invalid_argument on inconsistent per-face/edge/vertex arrays.
[[nodiscard]] vtkSmartPointer<vtkPolyData> to_polydata(const BasinModel& model);

// The volume mesh with its point and cell arrays and a `cell_type` cell array.
// Throws std::invalid_argument on an inconsistent mesh (offsets, node counts,
// point indices, array sizes, names).
[[nodiscard]] vtkSmartPointer<vtkUnstructuredGrid> to_unstructured_grid(const VolumeMesh& mesh);

// The planar mesh's triangles (VTK type 5) at z = 0 with its point and cell arrays; its segments are
// not written (writers.poly keeps them). Throws std::invalid_argument on an inconsistent mesh.
[[nodiscard]] vtkSmartPointer<vtkUnstructuredGrid> to_unstructured_grid(const TriangleMesh2D& mesh);

// The tagged faces of a volume mesh as polygons (`face_tag` cell array),
// restricted to the points they use (`mesh_point_id` point array).
[[nodiscard]] vtkSmartPointer<vtkPolyData> to_face_polydata(const VolumeMesh& mesh);

// The companion file that write_vtu() writes the faces to: `<stem>_faces.vtp`.
[[nodiscard]] std::filesystem::path faces_path(const std::filesystem::path& vtu_path);

// How writers.vtu stores the arrays: appended raw binary, zlib-compressed (compressed) or
// not (appended), or as text inside the XML (ascii).
enum class VtuEncoding : std::uint8_t { compressed, appended, ascii };

// Both write a temporary beside the target and rename it; on failure they
// throw std::runtime_error naming the target and leave no file behind.
void write_vtp(const BasinModel& model, const std::filesystem::path& path);
// Also writes faces_path(path) when the mesh has tagged faces (committed
// before the VTU, so a VTU on disk always has its companion complete).
void write_vtu(const VolumeMesh& mesh, const std::filesystem::path& path,
               VtuEncoding encoding = VtuEncoding::compressed);
void write_vtu(const TriangleMesh2D& mesh, const std::filesystem::path& path,
               VtuEncoding encoding = VtuEncoding::compressed);

}  // namespace basinmesh
