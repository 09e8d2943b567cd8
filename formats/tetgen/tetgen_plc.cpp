// writers.tetgen_plc core: a closed surface as the .poly/.smesh input of `tetgen -p`.
#include "mesh_check.hpp"
#include "tetgen.hpp"
#include "tetgen_files.hpp"
#include "text_output.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/strings.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace basinmesh {

std::vector<std::int64_t> plc_points(const VolumeMesh& surface) {
  std::vector<char> used(surface.point_count(), 0);
  for (auto n : surface.face_connectivity) used[static_cast<std::size_t>(n)] = 1;
  std::vector<std::int64_t> ids;
  for (std::size_t p = 0; p < used.size(); ++p)
    if (used[p]) ids.push_back(static_cast<std::int64_t>(p));
  return ids;
}

TetgenPlcSummary write_tetgen_plc(const VolumeMesh& surface, const std::filesystem::path& path,
                                  const TetgenPlcOptions& options) {
  check_volume_mesh(surface);
  const auto ext = lower_extension(path);
  if (ext != ".poly" && ext != ".smesh")
    throw std::invalid_argument("a TetGen PLC is a .poly or a .smesh file, not '" + path.filename().string() + "'");
  const bool poly = ext == ".poly";
  const std::size_t faces = face_count(surface);
  if (faces == 0) throw std::invalid_argument("VolumeMesh: no faces to write as a TetGen PLC");
  const auto finite = [](const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); };
  for (const auto& h : options.holes)
    if (!finite(h)) throw std::invalid_argument("a TetGen hole point is not finite");
  for (const auto& r : options.regions)
    if (!finite(r.point) || !std::isfinite(r.attribute) || !std::isfinite(r.max_volume))
      throw std::invalid_argument("a TetGen region is not finite");

  // Mesh point -> PLC index (1-based), only the points the faces use: TetGen inserts every listed point.
  const auto ids = plc_points(surface);
  std::vector<std::int64_t> index(surface.point_count(), 0);
  for (std::size_t i = 0; i < ids.size(); ++i)
    index[static_cast<std::size_t>(ids[i])] = static_cast<std::int64_t>(i + 1);

  std::size_t facets = 0;
  for (std::size_t f = 0; f < faces; ++f)
    facets += options.split_quads && surface.face_offsets[f + 1] - surface.face_offsets[f] == 4 ? 2 : 1;

  AtomicFile file(path);
  TextOutput out(file.temporary(), path);
  out.text("# basinmesh: a closed surface for tetgen -p (").text(poly ? "poly" : "smesh").text("), ");
  out.integer(static_cast<std::int64_t>(ids.size())).text(" points, ").integer(static_cast<std::int64_t>(facets));
  out.text(" facets, boundary marker = face tag + 1\n");
  for (std::size_t t = 0; t < surface.face_tag_names.size(); ++t)
    out.text(tetgen::kFaceTag)
        .integer(static_cast<std::int64_t>(t + 1))
        .put(' ')
        .text(tetgen::one_line(surface.face_tag_names[t]))
        .put('\n');
  out.text("# part 1: points\n");
  tetgen::write_node_list(out, surface.points, 3, &ids, {});
  out.text("# part 2: facets\n").integer(static_cast<std::int64_t>(facets)).text(" 1\n");
  const auto polygon = [&](const MeshIndex* n, std::size_t count, std::int32_t tag) {
    if (poly) out.text("1 0 ").integer(tag + 1).put('\n');  // one polygon, no hole, marker
    out.integer(static_cast<std::int64_t>(count));
    for (std::size_t k = 0; k < count; ++k) out.put(' ').integer(index[static_cast<std::size_t>(n[k])]);
    if (!poly) out.put(' ').integer(tag + 1);
    out.put('\n');
  };
  for (std::size_t f = 0; f < faces; ++f) {
    const auto* n = &surface.face_connectivity[static_cast<std::size_t>(surface.face_offsets[f])];
    const auto count = static_cast<std::size_t>(surface.face_offsets[f + 1] - surface.face_offsets[f]);
    const std::int32_t tag = options.number_facets ? static_cast<std::int32_t>(f) : surface.face_tag[f];
    if (options.split_quads && count == 4) {
      const MeshIndex first[] = {n[0], n[1], n[2]}, second[] = {n[0], n[2], n[3]};
      polygon(first, 3, tag);
      polygon(second, 3, tag);
    } else {
      polygon(n, count, tag);
    }
  }
  out.text("# part 3: holes\n").integer(static_cast<std::int64_t>(options.holes.size())).put('\n');
  for (std::size_t h = 0; h < options.holes.size(); ++h) {
    out.integer(static_cast<std::int64_t>(h + 1));
    for (double v : options.holes[h]) out.put(' ').real(v);
    out.put('\n');
  }
  out.text("# part 4: regions (point, attribute, volume constraint)\n");
  out.integer(static_cast<std::int64_t>(options.regions.size())).put('\n');
  for (std::size_t r = 0; r < options.regions.size(); ++r) {
    out.integer(static_cast<std::int64_t>(r + 1));
    for (double v : options.regions[r].point) out.put(' ').real(v);
    out.put(' ').real(options.regions[r].attribute).put(' ').real(options.regions[r].max_volume).put('\n');
  }
  out.close();
  TetgenPlcSummary summary{ids.size(), facets, out.written()};
  file.commit();
  return summary;
}

}  // namespace basinmesh
