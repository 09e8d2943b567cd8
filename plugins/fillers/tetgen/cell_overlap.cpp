#include "cell_overlap.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace basinmesh::filling {

void check_cells_do_not_overlap(const VolumeMesh& mesh) {
  struct Face {
    std::array<std::int64_t, 4> key;  // sorted node ids, -1 after a triangle's three
    int turn;                         // +1 or -1: the way the cell goes round it
    std::size_t cell;
  };
  std::vector<Face> faces;
  faces.reserve(mesh.cell_count() * 5);
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    const auto* v = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c])];
    for (const auto& corners : cell_faces(type)) {
      const std::size_t k = corners.size();
      std::array<std::int64_t, 4> ids{-1, -1, -1, -1};
      for (std::size_t i = 0; i < k; ++i) ids[i] = v[corners[i]];
      const auto first = static_cast<std::size_t>(
          std::min_element(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k)) - ids.begin());
      const int turn = ids[(first + 1) % k] < ids[(first + k - 1) % k] ? 1 : -1;
      std::sort(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k));
      faces.push_back({ids, turn, c});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key; });
  for (std::size_t f = 0; f + 1 < faces.size(); ++f) {
    if (faces[f].key != faces[f + 1].key || faces[f].turn != faces[f + 1].turn) continue;
    const Vec3 p = mesh.point(faces[f].key[0]);
    char corner[96];
    std::snprintf(corner, sizeof corner, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
    const auto name = [&](std::size_t c) { return std::string(to_string(static_cast<CellType>(mesh.cell_types[c]))); };
    throw std::invalid_argument("a " + name(faces[f].cell) + " and a " + name(faces[f + 1].cell) +
                                " overlap: both lie on one side of the face they share, at " + corner +
                                "; nothing was written");
  }
}

}  // namespace basinmesh::filling
