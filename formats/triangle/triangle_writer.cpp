// writers.poly core: a TriangleMesh2D as Triangle .node, .poly and .ele files.
#include "tetgen.hpp"
#include "tetgen_files.hpp"
#include "text_output.hpp"
#include "triangle_files.hpp"

#include <basinmesh/atomic_file.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

namespace basinmesh {
namespace {

[[noreturn]] void invalid(const std::string& message) { throw std::invalid_argument("TriangleMesh2D: " + message); }

// Every `per` ids one entry (a triangle, a segment), each id one of the mesh's points.
void check_point_ids(const std::vector<std::int32_t>& ids, std::size_t per, std::size_t points, const char* entry) {
  if (ids.size() % per != 0)
    invalid(std::to_string(ids.size()) + " " + entry + " ids is not " + std::to_string(per) + " per " + entry);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] < 0 || static_cast<std::size_t>(ids[i]) >= points)
      invalid(std::string(entry) + " " + std::to_string(i / per) + " names point " + std::to_string(ids[i]) +
              ", but the mesh has " + std::to_string(points) + " points");
}

void check_values_per(const std::vector<NamedArray>& arrays, std::size_t count, const char* entity) {
  for (const auto& a : arrays)
    if (a.components < 1 || a.values.size() != count * static_cast<std::size_t>(a.components))
      invalid(std::string(entity) + " array '" + a.name + "' has " + std::to_string(a.values.size()) +
              " values, expected " + std::to_string(count) + " x " + std::to_string(a.components));
}

void check_finite(const std::vector<double>& xy, const char* what) {
  for (std::size_t i = 0; i < xy.size(); ++i)
    if (!std::isfinite(xy[i])) invalid(std::string(what) + " " + std::to_string(i / 2) + " is not finite");
}

// What the files need to be read back as they were written.
void check_mesh(const TriangleMesh2D& mesh) {
  if (mesh.points.size() % 2 != 0) invalid(std::to_string(mesh.points.size()) + " coordinates is not x y per point");
  if (mesh.holes.size() % 2 != 0) invalid(std::to_string(mesh.holes.size()) + " coordinates is not x y per hole");
  check_finite(mesh.points, "point");
  check_finite(mesh.holes, "hole");
  check_point_ids(mesh.triangles, 3, mesh.point_count(), "triangle");
  check_point_ids(mesh.segments, 2, mesh.point_count(), "segment");
  if (!mesh.segment_labels.empty() && mesh.segment_labels.size() != mesh.segment_count())
    invalid(std::to_string(mesh.segment_labels.size()) + " segment labels for " + std::to_string(mesh.segment_count()) +
            " segments");
  check_values_per(mesh.point_data, mesh.point_count(), "point");
  check_values_per(mesh.cell_data, mesh.triangle_count(), "cell");
}

using FileBody = void (*)(TextOutput&, const TriangleMesh2D&);

// One of the files into its temporary: `# basinmesh: ` and the body, its bytes counted.
void write_file(const AtomicFile& file, const TriangleMesh2D& mesh, FileBody body, TriangleWriteSummary& summary) {
  TextOutput out(file.temporary(), file.target());
  out.text("# basinmesh: ");
  body(out, mesh);
  out.close();
  summary.bytes += out.written();
}

void write_node_file(TextOutput& out, const TriangleMesh2D& mesh) {
  out.integer(static_cast<std::int64_t>(mesh.point_count())).text(" points (Triangle .node)\n");
  tetgen::write_array_names(out, tetgen::kPointArray, mesh.point_data);
  tetgen::write_node_list(out, mesh.points, 2, nullptr, mesh.point_data);
}

void write_poly_file(TextOutput& out, const TriangleMesh2D& mesh) {
  const auto segments = static_cast<std::int64_t>(mesh.segment_count());
  const auto holes = static_cast<std::int64_t>(mesh.holes.size() / 2);
  out.text("a planar straight-line graph (Triangle .poly), ").integer(segments).text(" segments, ");
  out.integer(holes).text(" holes\n# part 1: vertices: none here, the ");
  out.integer(static_cast<std::int64_t>(mesh.point_count()));
  out.text(" points are in the .node file of the same stem\n0 2 0 0\n");
  out.text("# part 2: segments, boundary marker = segment label\n").integer(segments).text(" 1\n");
  for (std::size_t s = 0; s < mesh.segment_count(); ++s) {
    out.integer(static_cast<std::int64_t>(s + 1)).put(' ').integer(mesh.segments[2 * s] + 1).put(' ');
    out.integer(mesh.segments[2 * s + 1] + 1).put(' ');
    out.integer(mesh.segment_labels.empty() ? 0 : mesh.segment_labels[s]).put('\n');
  }
  out.text("# part 3: holes\n").integer(holes).put('\n');
  for (std::size_t h = 0; 2 * h < mesh.holes.size(); ++h) {
    out.integer(static_cast<std::int64_t>(h + 1)).put(' ').real(mesh.holes[2 * h]).put(' ');
    out.real(mesh.holes[2 * h + 1]).put('\n');
  }
}

void write_ele_file(TextOutput& out, const TriangleMesh2D& mesh) {
  out.integer(static_cast<std::int64_t>(mesh.triangle_count())).text(" triangles (Triangle .ele)\n");
  tetgen::write_array_names(out, tetgen::kCellArray, mesh.cell_data);
  tetgen::write_element_list(out, mesh.triangles, 3, nullptr, nullptr, mesh.cell_data);
}

// An .ele of the same stem, from an earlier mesh, would be read with the new graph's files.
bool remove_stale(const std::filesystem::path& ele) {
  std::error_code ec;
  const bool removed = std::filesystem::remove(ele, ec);
  if (ec)
    throw std::runtime_error("cannot remove " + ele.string() +
                             ", which would be read with the new files: " + ec.message());
  return removed;
}

}  // namespace

TriangleWriteSummary write_triangle(const TriangleMesh2D& mesh, const std::filesystem::path& path) {
  check_mesh(mesh);
  TriangleWriteSummary summary;
  summary.points = mesh.point_count();
  summary.segments = mesh.segment_count();
  summary.holes = mesh.holes.size() / 2;
  summary.triangles = mesh.triangle_count();

  const auto stem = triangle_stem(path);
  const auto node_path = tetgen_file(stem, ".node"), poly_path = tetgen_file(stem, ".poly"),
             ele_path = tetgen_file(stem, ".ele");
  AtomicFile node_file(node_path), poly_file(poly_path);
  std::optional<AtomicFile> ele_file;
  write_file(node_file, mesh, write_node_file, summary);
  write_file(poly_file, mesh, write_poly_file, summary);
  if (summary.triangles > 0) {
    ele_file.emplace(ele_path);
    write_file(*ele_file, mesh, write_ele_file, summary);
  }

  // The .poly last: it is what readers open, and the .node and .ele are read with it. If a rename
  // fails, the files of this write already moved go again.
  std::vector<std::filesystem::path> committed;
  const auto commit = [&committed](AtomicFile& file) {
    file.commit();
    committed.push_back(file.target());
  };
  try {
    commit(node_file);
    if (ele_file)
      commit(*ele_file);
    else
      summary.removed_stale_ele = remove_stale(ele_path);
    commit(poly_file);
  } catch (...) {
    std::error_code ignored;
    for (const auto& p : committed) std::filesystem::remove(p, ignored);
    throw;
  }
  summary.files = {node_path, poly_path};
  if (ele_file) summary.files.push_back(ele_path);
  return summary;
}

}  // namespace basinmesh
