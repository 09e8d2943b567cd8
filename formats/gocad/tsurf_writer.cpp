#include "tsurf_writer.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/strings.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <map>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace basinmesh::gocad {

namespace {

void append(std::string& out, double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back bit-exact
  out.append(buf, ec == std::errc() ? end : buf);
}

void append(std::string& out, std::size_t v) {
  char buf[24];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? end : buf);
}

void check_text(const std::string& text, const std::string& what) {
  if (text.find_first_of("\r\n}") != std::string::npos)
    throw std::invalid_argument(what + " '" + text + "' cannot be written in a GOCAD file (a line break or '}')");
}

std::string quoted(const std::string& s) {
  if (s.find('"') != std::string::npos) throw std::invalid_argument("'" + s + "' cannot be written in GOCAD (a quote)");
  return "\"" + s + "\"";
}

void write_surface(std::string& out, const BasinModel& model, const Surface& s) {
  const auto& mesh = s.mesh;
  const auto n = mesh.n_vertices();
  check_text(s.name, "surface name");
  check_text(s.geological_type, "geological type of " + s.name);
  std::size_t components = 0;
  for (const auto& a : s.vertex_arrays) {
    if (a.components < 1 || a.values.size() != n * static_cast<std::size_t>(a.components))
      throw std::invalid_argument("vertex array '" + a.name + "' of " + s.name + " has " +
                                  std::to_string(a.values.size()) + " values for " + std::to_string(n) +
                                  " vertices of " + std::to_string(a.components) + " components");
    components += static_cast<std::size_t>(a.components);
  }
  if (!s.face_part.empty() && s.face_part.size() != mesh.n_faces())
    throw std::invalid_argument("face_part of " + s.name + " has " + std::to_string(s.face_part.size()) +
                                " entries for " + std::to_string(mesh.n_faces()) + " faces");
  const auto& crs = model.crs;
  out += "GOCAD TSurf 1\nHEADER {\nname:" + s.name + "\nbasinmesh_role:" + std::string(to_string(s.role)) + "\n";
  if (!model.name.empty()) {
    check_text(model.name, "model name");
    out += "basinmesh_model:" + model.name + "\n";
  }
  out += "}\nGOCAD_ORIGINAL_COORDINATE_SYSTEM\n";
  const std::array<std::pair<const char*, const std::string*>, 3> fields{
      {{"NAME", &crs.name}, {"PROJECTION", &crs.projection}, {"DATUM", &crs.datum}}};
  for (const auto& [key, value] : fields)
    if (!value->empty()) {
      check_text(*value, key);
      out += std::string(key) + " " + *value + "\n";
    }
  out += "AXIS_NAME " + quoted(crs.axis_names[0]) + " " + quoted(crs.axis_names[1]) + " " + quoted(crs.axis_names[2]) +
         "\nAXIS_UNIT " + quoted(crs.axis_units[0]) + " " + quoted(crs.axis_units[1]) + " " +
         quoted(crs.axis_units[2]) + "\nZPOSITIVE " + (crs.z_was_depth ? "Depth" : "Elevation") +
         "\nEND_ORIGINAL_COORDINATE_SYSTEM\n";
  if (!s.geological_type.empty()) out += "GEOLOGICAL_TYPE " + s.geological_type + "\n";
  if (!s.vertex_arrays.empty()) {
    out += "PROPERTIES";
    for (const auto& a : s.vertex_arrays)
      out += " " + (a.name.find(' ') != std::string::npos ? quoted(a.name) : a.name);
    out += "\nESIZES";
    for (const auto& a : s.vertex_arrays) out += " " + std::to_string(a.components);
    out += "\n";
  }
  // Vertices in index order, each written just before the first triangle that needs it, so
  // that reading back numbers them the same; triangles part by part (TFACE), in face order.
  std::map<std::int32_t, std::vector<int>> parts;
  for (auto f : mesh.faces())
    parts[s.face_part.empty() ? 0 : s.face_part[static_cast<std::size_t>(f.idx())]].push_back(f.idx());
  if (parts.empty()) parts[0];
  std::size_t written = 0;
  auto vertices_up_to = [&](std::size_t last) {
    for (; written <= last && written < n; ++written) {
      const auto& p = mesh.point(TriMesh::VertexHandle(static_cast<int>(written)));
      out += components ? "PVRTX " : "VRTX ";
      append(out, written + 1);
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append(out, k == 2 && crs.z_was_depth ? -p[k] : p[k]);
      }
      for (const auto& a : s.vertex_arrays)
        for (std::size_t c = 0; c < static_cast<std::size_t>(a.components); ++c) {
          out += ' ';
          append(out, a.values[written * static_cast<std::size_t>(a.components) + c]);
        }
      out += '\n';
    }
  };
  for (const auto& [part, faces] : parts) {
    out += "TFACE\n";
    for (int f : faces) {
      std::size_t last = 0;
      for (auto v : mesh.fv_range(TriMesh::FaceHandle(f))) last = std::max(last, static_cast<std::size_t>(v.idx()));
      vertices_up_to(last);
      out += "TRGL";
      for (auto v : mesh.fv_range(TriMesh::FaceHandle(f))) {
        out += ' ';
        append(out, static_cast<std::size_t>(v.idx()) + 1);
      }
      out += '\n';
    }
  }
  if (n > 0) vertices_up_to(n - 1);
  out += "END\n";
}

std::vector<const Surface*> selected(const BasinModel& model, std::string_view name) {
  std::vector<const Surface*> list;
  std::vector<std::string> names;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model.surfaces(role)) {
      if (name.empty() || s.name == name) list.push_back(&s);
      names.push_back(s.name);
    }
  if (!name.empty() && list.empty())
    throw std::invalid_argument("the model has no surface '" + std::string(name) + "' (it has: " + join(names, ", ") +
                                ")");
  return list;
}

}  // namespace

std::string format_tsurf(const BasinModel& model, std::string_view surface) {
  std::string out;
  for (const auto* s : selected(model, surface)) write_surface(out, model, *s);
  return out;
}

void write_tsurf(const BasinModel& model, const std::filesystem::path& path, std::string_view surface) {
  const auto text = format_tsurf(model, surface);  // throws before any file exists
  AtomicFile::write(path, text);
}

}  // namespace basinmesh::gocad
