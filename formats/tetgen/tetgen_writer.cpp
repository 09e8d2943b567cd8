// writers.tetgen core: a tetrahedral VolumeMesh as TetGen .node/.ele/.face.
#include "mesh_check.hpp"
#include "tetgen.hpp"
#include "tetgen_files.hpp"
#include "text_output.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/strings.hpp>

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace basinmesh {

std::filesystem::path tetgen_stem(const std::filesystem::path& path) {
  const auto ext = lower_extension(path);
  if (ext == ".node" || ext == ".ele" || ext == ".face") return std::filesystem::path(path).replace_extension();
  return path;
}

std::filesystem::path tetgen_file(const std::filesystem::path& stem, std::string_view extension) {
  auto file = stem;
  file += std::string(extension);
  return file;
}

TetgenWriteSummary write_tetgen(const VolumeMesh& mesh, const std::filesystem::path& path,
                                const TetgenWriteOptions& options) {
  check_volume_mesh(mesh);
  TetgenWriteSummary summary;
  std::vector<std::size_t> tets;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    if (static_cast<CellType>(mesh.cell_types[c]) == CellType::tetra) {
      tets.push_back(c);
    } else if (!options.tets_only) {
      throw std::invalid_argument("VolumeMesh: TetGen .ele holds tetrahedra only, but cell " + std::to_string(c) +
                                  " is a " + std::string(to_string(static_cast<CellType>(mesh.cell_types[c]))) +
                                  " (write only the tetrahedra with tets_only)");
    }
  }
  summary.tetrahedra = tets.size();
  summary.skipped_cells = mesh.cell_count() - tets.size();
  std::vector<std::size_t> triangles;
  for (std::size_t f = 0; f < face_count(mesh); ++f) {
    const auto n = mesh.face_offsets[f + 1] - mesh.face_offsets[f];
    if (n == 3) {
      triangles.push_back(f);
    } else if (!options.tets_only) {
      throw std::invalid_argument("VolumeMesh: TetGen .face holds triangles only, but face " + std::to_string(f) +
                                  " has " + std::to_string(n) + " nodes (write only the triangles with tets_only)");
    }
  }
  summary.faces = triangles.size();
  summary.skipped_faces = face_count(mesh) - triangles.size();

  const auto stem = tetgen_stem(path);
  const auto node_path = tetgen_file(stem, ".node"), ele_path = tetgen_file(stem, ".ele"),
             face_path = tetgen_file(stem, ".face");
  AtomicFile node_file(node_path), ele_file(ele_path), face_file(face_path);

  {
    TextOutput out(node_file.temporary(), node_path);
    out.text("# basinmesh: ").integer(static_cast<std::int64_t>(mesh.point_count())).text(" points (TetGen .node)\n");
    tetgen::write_array_names(out, tetgen::kPointArray, mesh.point_data);
    tetgen::write_node_list(out, mesh.points, 3, nullptr, mesh.point_data);
    out.close();
    summary.bytes += out.written();
  }
  {
    TextOutput out(ele_file.temporary(), ele_path);
    out.text("# basinmesh: ").integer(static_cast<std::int64_t>(tets.size())).text(" tetrahedra (TetGen .ele)\n");
    tetgen::write_array_names(out, tetgen::kCellArray, mesh.cell_data);
    tetgen::write_element_list(out, mesh.connectivity, 4, &tets, &mesh.offsets, mesh.cell_data);
    out.close();
    summary.bytes += out.written();
  }
  {
    // Always written, even empty: a stale .face beside new .node/.ele would be read with them.
    TextOutput out(face_file.temporary(), face_path);
    out.text("# basinmesh: ").integer(static_cast<std::int64_t>(triangles.size())).text(" faces (TetGen .face)\n");
    for (std::size_t t = 0; t < mesh.face_tag_names.size(); ++t)
      out.text(tetgen::kFaceTag)
          .integer(static_cast<std::int64_t>(t + 1))
          .put(' ')
          .text(tetgen::one_line(mesh.face_tag_names[t]))
          .put('\n');
    out.integer(static_cast<std::int64_t>(triangles.size())).text(" 1\n");
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const auto f = triangles[i];
      const auto* n = &mesh.face_connectivity[static_cast<std::size_t>(mesh.face_offsets[f])];
      out.integer(static_cast<std::int64_t>(i + 1));
      for (int k = 0; k < 3; ++k) out.put(' ').integer(n[k] + 1);
      out.put(' ').integer(mesh.face_tag[f] + 1).put('\n');
    }
    out.close();
    summary.bytes += out.written();
  }

  // The .ele last: it is what readers open. If a rename fails, the files of this write already moved go again.
  std::vector<std::filesystem::path> committed;
  try {
    for (auto* file : {&node_file, &face_file, &ele_file}) {
      file->commit();
      committed.push_back(file->target());
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& p : committed) std::filesystem::remove(p, ignored);
    throw;
  }
  summary.files = {node_path, ele_path, face_path};
  return summary;
}

}  // namespace basinmesh
