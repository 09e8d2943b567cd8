// writers.surface core: one surface of a BasinModel as OBJ, OFF, PLY (ASCII, double) or STL (binary).
#include "surface_files.hpp"
#include "text_output.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/strings.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace basinmesh {
namespace {

const Surface& pick(const BasinModel& model, const std::string& name) {
  std::vector<const Surface*> all;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model.surfaces(role))
      if (name.empty() || s.name == name) all.push_back(&s);
  if (all.empty())
    throw std::invalid_argument(name.empty() ? "the model has no surface to write"
                                             : "the model has no surface named '" + name + "'");
  if (all.size() > 1)
    throw std::invalid_argument(std::to_string(all.size()) + " surfaces" +
                                (name.empty() ? "" : " are named '" + name + "'") +
                                ": name the one to write (a surface file holds one)");
  return *all.front();
}

std::array<int, 3> corners(const TriMesh& mesh, TriMesh::FaceHandle f) {
  std::array<int, 3> v{};
  std::size_t i = 0;
  for (auto vh : mesh.fv_range(f)) {
    if (i == 3) throw std::invalid_argument("a face has more than 3 vertices");
    v[i++] = vh.idx();
  }
  return v;
}

void put_le(std::string& out, const void* data, std::size_t size) { out.append(static_cast<const char*>(data), size); }

// v as float32 holds it. Through a volatile: GCC 12.2's SLP vectorizer drops a (double)(float)
// round trip done on two neighbouring array elements at -O2 (reproduced on Debian 12).
bool fits_float(double v) {
  volatile float f = static_cast<float>(v);
  return static_cast<double>(f) == v;
}

}  // namespace

SurfaceWriteSummary write_surface(const BasinModel& model, const std::filesystem::path& path, const std::string& name) {
  const auto ext = lower_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    throw std::invalid_argument("a surface file is .obj, .off, .ply or .stl, not '" + path.filename().string() + "'");
  const auto& s = pick(model, name);
  std::string label = s.name;  // on one line of a comment
  std::replace_if(
      label.begin(), label.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  const auto& mesh = s.mesh;
  SurfaceWriteSummary summary{mesh.n_vertices(), mesh.n_faces(), 0, 0};
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::invalid_argument("surface '" + s.name + "': vertex " + std::to_string(v.idx()) + " is not finite");
  }
  AtomicFile file(path);
  TextOutput out(file.temporary(), path);
  const auto point = [&](TriMesh::VertexHandle v) {
    const auto& p = mesh.point(v);
    out.real(p[0]).put(' ').real(p[1]).put(' ').real(p[2]);
  };
  // OFF's and PLY's body: a line per vertex, then "3 a b c" per triangle (0-based).
  const auto points_then_triangles = [&] {
    for (auto v : mesh.vertices()) {
      point(v);
      out.put('\n');
    }
    for (auto f : mesh.faces()) {
      const auto c = corners(mesh, f);
      out.text("3 ").integer(c[0]).put(' ').integer(c[1]).put(' ').integer(c[2]).put('\n');
    }
  };
  if (ext == ".obj") {
    out.text("# basinmesh: surface ").text(label).put('\n');
    for (auto v : mesh.vertices()) {
      out.text("v ");
      point(v);
      out.put('\n');
    }
    for (auto f : mesh.faces()) {
      const auto c = corners(mesh, f);
      out.text("f ").integer(c[0] + 1).put(' ').integer(c[1] + 1).put(' ').integer(c[2] + 1).put('\n');
    }
  } else if (ext == ".off") {
    out.text("OFF\n");  // no comment line: OpenMesh's OFF reader does not skip them
    out.integer(static_cast<std::int64_t>(mesh.n_vertices()))
        .put(' ')
        .integer(static_cast<std::int64_t>(mesh.n_faces()))
        .text(" 0\n");
    points_then_triangles();
  } else if (ext == ".ply") {
    out.text("ply\nformat ascii 1.0\ncomment basinmesh: surface ").text(label).text("\nelement vertex ");
    out.integer(static_cast<std::int64_t>(mesh.n_vertices()));
    out.text("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
    out.integer(static_cast<std::int64_t>(mesh.n_faces()))
        .text("\nproperty list uchar int vertex_indices\nend_header\n");
    points_then_triangles();
  } else {
    // Binary STL: an 80-byte header, the triangle count, then per triangle a normal, three corners and 2 bytes.
    std::string header = "basinmesh: surface " + label;
    header.resize(80, ' ');
    out.text(header);
    const auto count = static_cast<std::uint32_t>(mesh.n_faces());
    std::string record;
    put_le(record, &count, 4);
    out.text(record);
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      if (!fits_float(p[0]) || !fits_float(p[1]) || !fits_float(p[2])) ++summary.rounded;
    }
    for (auto f : mesh.faces()) {
      const auto c = corners(mesh, f);
      const auto& a = mesh.point(TriMesh::VertexHandle(c[0]));
      const auto& b = mesh.point(TriMesh::VertexHandle(c[1]));
      const auto& d = mesh.point(TriMesh::VertexHandle(c[2]));
      auto n = (b - a) % (d - a);
      const double length = n.norm();
      if (length > 0) n /= length;
      record.clear();
      for (int k = 0; k < 3; ++k) {
        const auto v = static_cast<float>(n[k]);
        put_le(record, &v, 4);
      }
      for (const auto* p : {&a, &b, &d})
        for (int k = 0; k < 3; ++k) {
          const auto v = static_cast<float>((*p)[k]);
          put_le(record, &v, 4);
        }
      record.append(2, '\0');
      out.text(record);
    }
  }
  out.close();
  summary.bytes = out.written();
  file.commit();
  return summary;
}

}  // namespace basinmesh
