// GocadFile -> BasinModel: surfaces as OpenMesh meshes, roles from the
// Model3d's TFACE types (or GEOLOGICAL_TYPE), the box's flat top and bottom
// made the first and last horizons, horizons ordered by elevation, borders tagged.
#include "gocad_reader.hpp"

#include "gocad_objects.hpp"
#include "manifold_builder.hpp"
#include "text_scanner.hpp"

#include <basinmesh/strings.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace basinmesh::gocad {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string thousands(std::size_t n) {
  const auto digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// A TSurf object, or some of its TFACE parts, as one surface of the model. Planned
// first (roles, box top and bottom, order), built once in place: OpenMesh meshes
// have no move constructor, so every move of a Surface would copy its mesh.
struct SurfacePlan {
  std::size_t object = 0;
  std::vector<bool> parts;        // the parts it takes; empty: all of them
  bool isolated_vertices = true;  // also the vertices no triangle uses
  std::string name, geological_type;
  SurfaceRole role = SurfaceRole::horizon;
};

bool takes(const SurfacePlan& plan, std::int32_t part) {
  return plan.parts.empty() ||
         (static_cast<std::size_t>(part) < plan.parts.size() && plan.parts[static_cast<std::size_t>(part)]);
}

// A triangle OpenMesh accepts: every corner on the border of what is built so far and no
// edge already used on that side.
bool attachable(const TriMesh& mesh, const std::array<TriMesh::VertexHandle, 3>& v) {
  for (auto h : v)
    if (!mesh.is_boundary(h)) return false;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto h = mesh.find_halfedge(v[k], v[(k + 1) % 3]);
    if (h.is_valid() && !mesh.is_boundary(h)) return false;
  }
  return true;
}

void build_surface(const TSurfObject& o, const SurfacePlan& plan, Surface& s, std::size_t& split_vertices) {
  s.name = plan.name;
  s.role = plan.role;
  s.geological_type = plan.geological_type;
  auto& mesh = s.mesh;
  const std::size_t n = o.positions.size();
  // Vertices kept, in file order; old index -> new index.
  std::vector<std::int32_t> index(n, -1);
  std::vector<std::size_t> source;  // per new vertex, the object's vertex it comes from
  if (plan.parts.empty()) {
    for (std::size_t v = 0; v < n; ++v) index[v] = static_cast<std::int32_t>(v);
  } else {
    std::vector<char> used(n, 0), referenced(n, 0);
    for (std::size_t t = 0; t < o.triangles.size(); ++t)
      for (auto v : o.triangles[t]) {
        referenced[static_cast<std::size_t>(v)] = 1;
        if (takes(plan, o.triangle_part[t])) used[static_cast<std::size_t>(v)] = 1;
      }
    std::int32_t next = 0;
    for (std::size_t v = 0; v < n; ++v)
      if (used[v] || (plan.isolated_vertices && !referenced[v])) index[v] = next++;
  }
  for (std::size_t v = 0; v < n; ++v)
    if (index[v] >= 0) source.push_back(v);
  mesh.reserve(source.size(), source.size() + o.triangles.size(), o.triangles.size());
  for (auto v : source) mesh.add_vertex(TriMesh::Point(o.positions[v][0], o.positions[v][1], o.positions[v][2]));
  // Parts renumbered in file order.
  std::vector<std::int32_t> part_index(static_cast<std::size_t>(std::max(o.part_count, 0)), -1);
  std::int32_t parts = 0;
  for (std::size_t p = 0; p < part_index.size(); ++p)
    if (takes(plan, static_cast<std::int32_t>(p))) part_index[p] = parts++;
  std::vector<std::array<std::int32_t, 3>> kept;
  kept.reserve(o.triangles.size());
  for (std::size_t t = 0; t < o.triangles.size(); ++t) {
    if (!takes(plan, o.triangle_part[t])) continue;
    std::array<std::int32_t, 3> v{};
    for (std::size_t k = 0; k < 3; ++k) v[k] = index[static_cast<std::size_t>(o.triangles[t][k])];
    kept.push_back(v);
    s.face_part.push_back(part_index[static_cast<std::size_t>(o.triangle_part[t])]);
  }
  if (!add_manifold_triangles(mesh, kept)) {
    // Not a manifold: triangle by triangle, each one OpenMesh cannot attach on vertices of its own.
    for (const auto& t : kept) {
      std::array<TriMesh::VertexHandle, 3> v;
      for (std::size_t k = 0; k < 3; ++k) v[k] = TriMesh::VertexHandle(t[k]);
      if (!attachable(mesh, v)) {
        for (auto& h : v) {
          source.push_back(source[static_cast<std::size_t>(h.idx())]);
          const TriMesh::Point p = mesh.point(h);  // a copy: add_vertex may move the points
          h = mesh.add_vertex(p);
          ++split_vertices;
        }
      }
      if (!mesh.add_face(v[0], v[1], v[2]).is_valid()) {
        // add_face can still refuse a fan it cannot re-link: the triangle goes on fresh corners.
        for (auto& h : v) {
          source.push_back(source[static_cast<std::size_t>(h.idx())]);
          const TriMesh::Point p = mesh.point(h);  // a copy: add_vertex may move the points
          h = mesh.add_vertex(p);
          ++split_vertices;
        }
        if (!mesh.add_face(v[0], v[1], v[2]).is_valid())
          throw std::logic_error("OpenMesh refused a triangle on fresh vertices");
      }
    }
  }
  const std::size_t components = o.property_components();
  std::size_t offset = 0;
  for (std::size_t p = 0; p < o.property_names.size(); ++p) {
    const auto size = static_cast<std::size_t>(o.property_sizes[p]);
    NamedArray a{o.property_names[p], static_cast<int>(size), {}};
    a.values.reserve(source.size() * size);
    for (auto v : source)
      for (std::size_t c = 0; c < size; ++c) a.values.push_back(o.property_values[v * components + offset + c]);
    offset += size;
    s.vertex_arrays.push_back(std::move(a));
  }
  s.edge_tag.assign(mesh.n_edges(), BorderTag{});
}

struct Bounds {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) {
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  [[nodiscard]] bool empty() const { return lo[0] > hi[0]; }
  [[nodiscard]] double diagonal() const {
    if (empty()) return 0;
    return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  }
};

bool near(const Vec3& a, const Vec3& b, double tol) {
  return std::abs(a[0] - b[0]) <= tol && std::abs(a[1] - b[1]) <= tol && std::abs(a[2] - b[2]) <= tol;
}

// The model TFACE's key triangle is one triangle of its part (its three corners, any order).
bool has_key_triangle(const TSurfObject& o, const ModelFace& f, double tol) {
  for (const auto& t : o.triangles) {
    int found = 0;
    for (const auto& k : f.key)
      for (auto v : t)
        if (near(k, o.positions[static_cast<std::size_t>(v)], tol)) {
          ++found;
          break;
        }
    if (found == 3) return true;
  }
  return false;
}

// The area-weighted mean z of the planned triangles: what orders the horizons.
double mean_elevation(const TSurfObject& o, const SurfacePlan& plan) {
  double area = 0, weighted = 0, z = 0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < o.triangles.size(); ++t) {
    if (!takes(plan, o.triangle_part[t])) continue;
    const auto& a = o.positions[static_cast<std::size_t>(o.triangles[t][0])];
    const auto& b = o.positions[static_cast<std::size_t>(o.triangles[t][1])];
    const auto& c = o.positions[static_cast<std::size_t>(o.triangles[t][2])];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]) / 2;
    area += x;
    weighted += x * (a[2] + b[2] + c[2]) / 3;
    z += a[2] + b[2] + c[2];
    count += 3;
  }
  if (area > 0) return weighted / area;
  if (count > 0) return z / static_cast<double>(count);
  for (const auto& p : o.positions) z += p[2];
  return o.positions.empty() ? 0 : z / static_cast<double>(o.positions.size());
}

std::string unique_name(const std::vector<SurfacePlan>& plans, const std::string& base) {
  auto taken = [&](const std::string& n) {
    return std::any_of(plans.begin(), plans.end(), [&](const SurfacePlan& p) { return p.name == n; });
  };
  auto name = base;
  for (int i = 2; taken(name); ++i) name = base + "_" + std::to_string(i);
  return name;
}

// The box's top and bottom: boundary parts lying flat at the model's highest (lowest)
// elevation whose union spans the model's xy extent. A whole surface of such parts
// (modelA1 "Top", modelA4 "voi_top_boundary") becomes a horizon; where they are parts of
// one box surface (modelA2, modelA5), they leave it as a horizon "<box>_top" / "<box>_bottom".
void plan_box_top_and_bottom(const GocadFile& file, const Bounds& box, std::vector<SurfacePlan>& plans,
                             std::vector<SurfacePlan>& tops, std::vector<SurfacePlan>& bottoms,
                             GocadReadReport& report) {
  const double diag = box.diagonal();
  const double tol = kCoincidenceTolerance * diag;
  const double span_tol = 1e-3 * diag;
  if (box.empty() || !(box.hi[2] - box.lo[2] > tol)) return;
  // Per plan (boundaries only) and level: which parts lie flat there.
  std::array<std::vector<std::vector<bool>>, 2> flat;
  for (std::size_t level = 0; level < 2; ++level) {
    const double z = level == 0 ? box.hi[2] : box.lo[2];
    Bounds extent;
    std::size_t found = 0;
    flat[level].resize(plans.size());
    for (std::size_t i = 0; i < plans.size(); ++i) {
      if (plans[i].role != SurfaceRole::boundary) continue;
      const auto& o = file.objects[plans[i].object];
      const auto parts = static_cast<std::size_t>(std::max(o.part_count, 0));
      std::vector<bool> at(parts, true), seen(parts, false);
      for (std::size_t t = 0; t < o.triangles.size(); ++t) {
        const auto p = static_cast<std::size_t>(o.triangle_part[t]);
        seen[p] = true;
        for (auto v : o.triangles[t])
          if (std::abs(o.positions[static_cast<std::size_t>(v)][2] - z) > tol) at[p] = false;
      }
      for (std::size_t p = 0; p < parts; ++p) at[p] = at[p] && seen[p];
      for (std::size_t t = 0; t < o.triangles.size(); ++t)
        if (at[static_cast<std::size_t>(o.triangle_part[t])])
          for (auto v : o.triangles[t]) extent.add(o.positions[static_cast<std::size_t>(v)]);
      found += static_cast<std::size_t>(std::count(at.begin(), at.end(), true));
      flat[level][i] = std::move(at);
    }
    if (found == 0) continue;
    const bool spans = std::abs(extent.lo[0] - box.lo[0]) <= span_tol &&
                       std::abs(extent.hi[0] - box.hi[0]) <= span_tol &&
                       std::abs(extent.lo[1] - box.lo[1]) <= span_tol && std::abs(extent.hi[1] - box.hi[1]) <= span_tol;
    if (!spans) {
      report.warnings.push_back(std::to_string(found) + " boundary part(s) lie flat at the model's " +
                                (level == 0 ? "top" : "bottom") + " but do not span it: left as boundaries");
      for (auto& f : flat[level]) f.clear();
    }
  }
  std::vector<SurfacePlan> kept;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    auto& plan = plans[i];
    const auto& top = flat[0][i];
    const auto& bottom = flat[1][i];
    const auto n_top = static_cast<std::size_t>(std::count(top.begin(), top.end(), true));
    const auto n_bottom = static_cast<std::size_t>(std::count(bottom.begin(), bottom.end(), true));
    if (n_top == 0 && n_bottom == 0) {
      kept.push_back(std::move(plan));
      continue;
    }
    const auto parts = std::max(top.size(), bottom.size());
    auto promote = [&](const std::vector<bool>& mask, std::size_t count, bool is_top) {
      if (count == 0) return;
      const std::string which = is_top ? "top" : "bottom";
      const std::string place = is_top ? "first horizon" : "last horizon";
      SurfacePlan p = plan;
      p.role = SurfaceRole::horizon;
      if (count == parts) {
        report.promoted.push_back(plan.name + " -> " + place + " (the whole boundary surface, flat at the model's " +
                                  which + ")");
      } else {
        p.parts = mask;
        p.isolated_vertices = false;
        p.name = unique_name(plans, plan.name + "_" + which);
        report.promoted.push_back(p.name + " -> " + place + " (" + std::to_string(count) + " flat part(s) of " +
                                  plan.name + ")");
      }
      (is_top ? tops : bottoms).push_back(std::move(p));
    };
    promote(top, n_top, true);
    promote(bottom, n_bottom, false);
    if (n_top + n_bottom < parts) {
      SurfacePlan rest = plan;
      rest.parts.assign(parts, true);
      for (std::size_t p = 0; p < parts; ++p)
        rest.parts[p] = !(p < top.size() && top[p]) && !(p < bottom.size() && bottom[p]);
      kept.push_back(std::move(rest));
    }
  }
  plans = std::move(kept);
}

void check_units(const TSurfObject& o, const CoordinateSystem& crs, const std::filesystem::path& name) {
  if (!o.has_crs || o.crs.axis_units == crs.axis_units) return;
  const auto& u = o.crs.axis_units;
  const auto& m = crs.axis_units;
  throw ParseError(name, o.crs_line,
                   "expected AXIS_UNIT " + m[0] + " " + m[1] + " " + m[2] + " as in the rest of the model, found " +
                       u[0] + " " + u[1] + " " + u[2] + " (units are never converted)");
}

}  // namespace

SurfaceRole role_of_geological_type(std::string_view type) {
  const auto t = lower(type);
  if (t.find("fault") != std::string::npos) return SurfaceRole::fault;
  if (t.find("boundary") != std::string::npos) return SurfaceRole::boundary;
  return SurfaceRole::horizon;
}

BasinModel parse_gocad(std::string_view text, const std::filesystem::path& name, GocadReadReport* report_out,
                       double contact_tolerance) {
  const auto file = parse_gocad_objects(text, name);
  GocadReadReport report;
  report.model3d = file.model3d;
  report.objects = file.objects.size();
  report.model_faces = file.model.faces.size();
  report.regions = file.model.regions.size();
  report.layers = file.model.layers.size();

  BasinModel model;
  if (file.model3d) {
    model.name = file.model.name;
    if (file.model.has_crs) {
      model.crs = file.model.crs;
    } else if (!file.objects.empty()) {
      model.crs = file.objects.front().crs;
    }
  } else {
    model.crs = file.objects.front().crs;
    model.name = !file.objects.front().model_name.empty() ? file.objects.front().model_name
                 : file.objects.size() == 1               ? file.objects.front().name
                                                          : std::string();
  }
  if (model.name.empty()) model.name = name.stem().string();

  // Each surface's role: the Model3d's TFACE types first, then our own marker, then GEOLOGICAL_TYPE.
  std::map<std::string, const ModelFace*> first_face;
  for (const auto& f : file.model.faces) {
    auto [it, inserted] = first_face.emplace(f.surface, &f);
    if (!inserted && role_of_geological_type(it->second->type) != role_of_geological_type(f.type))
      report.warnings.push_back("TFACE " + std::to_string(f.id) + " of " + f.surface + " is '" + f.type +
                                "' but TFACE " + std::to_string(it->second->id) + " is '" + it->second->type +
                                "': the first decides the surface's role");
  }
  bool explicit_roles = !file.model3d;
  std::vector<SurfacePlan> plans;
  Bounds box;
  for (std::size_t i = 0; i < file.objects.size(); ++i) {
    const auto& o = file.objects[i];
    check_units(o, model.crs, name);
    SurfacePlan plan;
    plan.object = i;
    plan.name = o.name.empty() ? "TSurf at line " + std::to_string(o.line) : o.name;
    plan.geological_type = o.geological_type;
    const auto face = first_face.find(o.name);
    if (face != first_face.end()) {
      plan.role = role_of_geological_type(face->second->type);
      if (plan.geological_type.empty() && face->second->type != "none") plan.geological_type = face->second->type;
    } else if (!o.role.empty()) {
      plan.role = o.role == "fault"      ? SurfaceRole::fault
                  : o.role == "boundary" ? SurfaceRole::boundary
                                         : SurfaceRole::horizon;
    } else {
      plan.role = role_of_geological_type(o.geological_type);
    }
    explicit_roles = explicit_roles && !o.role.empty();
    report.atoms += o.atoms;
    report.parts += static_cast<std::size_t>(o.part_count);
    for (const auto& p : o.positions) box.add(p);
    plans.push_back(std::move(plan));
  }
  // The key triangles locate each model TFACE in its surface: a check that the body is the model's.
  const double tol = kCoincidenceTolerance * box.diagonal();
  for (const auto& f : file.model.faces) {
    const auto it = std::find_if(file.objects.begin(), file.objects.end(),
                                 [&](const TSurfObject& o) { return o.name == f.surface; });
    if (it != file.objects.end() && has_key_triangle(*it, f, tol)) ++report.key_triangles_found;
  }
  if (report.key_triangles_found != report.model_faces)
    report.warnings.push_back(std::to_string(report.model_faces - report.key_triangles_found) + " of " +
                              std::to_string(report.model_faces) +
                              " model TFACE key triangles match no triangle of their surface");

  std::vector<SurfacePlan> horizons;
  if (explicit_roles) {
    // Written by us (every object says its role): the file order is the model's.
    for (auto& p : plans)
      if (p.role == SurfaceRole::horizon) horizons.push_back(p);
  } else {
    // The box's top and bottom first and last, the other horizons by elevation, highest first.
    std::vector<SurfacePlan> tops, bottoms;
    plan_box_top_and_bottom(file, box, plans, tops, bottoms, report);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < plans.size(); ++i)
      if (plans[i].role == SurfaceRole::horizon)
        order.emplace_back(-mean_elevation(file.objects[plans[i].object], plans[i]), i);
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    horizons = std::move(tops);
    for (const auto& [z, i] : order) horizons.push_back(plans[i]);
    for (auto& p : bottoms) horizons.push_back(std::move(p));
  }
  std::vector<SurfacePlan> faults, boundaries;
  for (auto& p : plans) {
    if (p.role == SurfaceRole::fault) faults.push_back(p);
    if (p.role == SurfaceRole::boundary) boundaries.push_back(p);
  }
  for (const auto* list : {&horizons, &faults, &boundaries}) {
    if (list->empty()) continue;
    auto& out = model.surfaces(list->front().role);
    out.resize(list->size());
    for (std::size_t i = 0; i < list->size(); ++i) {
      const auto& plan = (*list)[i];
      build_surface(file.objects[plan.object], plan, out[i], report.split_vertices);
      report.vertices += out[i].mesh.n_vertices();
      report.triangles += out[i].mesh.n_faces();
    }
  }
  report.borders = tag_borders(model, kCoincidenceTolerance, contact_tolerance);
  if (report_out) *report_out = std::move(report);
  return model;
}

BasinModel read_gocad(const std::filesystem::path& path, GocadReadReport* report, double contact_tolerance) {
  const auto text = read_file(path);
  return parse_gocad(text, path, report, contact_tolerance);
}

void check_contacts(const BasinModel& model, const GocadReadReport& report, const std::filesystem::path& path,
                    double contact_tolerance) {
  if (model.boundaries.empty() || !report.borders.first_untagged_horizon_edge) return;
  throw std::runtime_error(path.string() + ": " +
                           describe_untagged(model, *report.borders.first_untagged_horizon_edge, contact_tolerance) +
                           (report.borders.untagged[0] > 1
                                ? "; " + thousands(report.borders.untagged[0]) + " such horizon border edges in all"
                                : std::string()));
}

std::string describe_read(const BasinModel& model, const GocadReadReport& r) {
  auto names = [](const std::vector<Surface>& list) {
    return list.empty() ? std::string()
                        : " (" + join(list, ", ", [](const Surface& s) -> const std::string& { return s.name; }) + ")";
  };
  std::string m = std::string("GOCAD ") + (r.model3d ? "Model3d" : "TSurf") + " '" + model.name + "', " +
                  std::to_string(r.objects) + " TSurf objects, " + thousands(r.vertices) + " vertices (" +
                  thousands(r.atoms) + " atoms), " + thousands(r.triangles) + " triangles in " +
                  std::to_string(r.parts) + " parts; " + std::to_string(model.horizons.size()) +
                  " horizons top to bottom" + names(model.horizons) + ", " + std::to_string(model.faults.size()) +
                  " faults" + names(model.faults) + ", " + std::to_string(model.boundaries.size()) + " boundaries" +
                  names(model.boundaries);
  for (const auto& p : r.promoted) m += "; box " + p;
  const char* role_names[] = {"horizons", "faults", "boundaries"};
  m += "; border edges:";
  for (std::size_t k = 0; k < 3; ++k)
    m += std::string(k ? "," : "") + " " + role_names[k] + " " + thousands(r.borders.tagged[k]) + " tagged / " +
         thousands(r.borders.untagged[k]) + " untagged";
  if (r.borders.ambiguous) m += " (" + thousands(r.borders.ambiguous) + " on two surfaces)";
  if (r.borders.vertex_only) m += " (" + thousands(r.borders.vertex_only) + " by end points only)";
  if (r.borders.by_distance) {
    std::ostringstream gap;
    gap.precision(3);
    gap << " (" << thousands(r.borders.by_distance) << " by distance, horizons' up to " << r.borders.largest_horizon_gap
        << " off";
    if (r.borders.sealed_vertices)
      gap << "; " << thousands(r.borders.sealed_vertices) << " horizon vertices moved onto their contact, up to "
          << r.borders.largest_gap_closed;
    m += gap.str() + ")";
  }
  if (r.model3d)
    m += "; " + std::to_string(r.model_faces) + " model TFACEs (" + std::to_string(r.key_triangles_found) +
         " key triangles found), " + std::to_string(r.regions) + " regions, " + std::to_string(r.layers) + " layers";
  if (r.split_vertices) m += "; " + thousands(r.split_vertices) + " vertices copied to keep non-manifold triangles";
  const auto& c = model.crs;
  m += "; CRS '" + c.name + "'";
  if (!c.projection.empty()) m += " projection " + c.projection;
  if (!c.datum.empty()) m += " datum " + c.datum;
  m += ", axes " + c.axis_names[0] + " " + c.axis_names[1] + " " + c.axis_names[2] + " in " + c.axis_units[0] + " " +
       c.axis_units[1] + " " + c.axis_units[2] + ", " +
       (c.z_was_depth ? "ZPOSITIVE Depth: z negated to elevation" : "ZPOSITIVE Elevation");
  return m;
}

Identification identify_gocad(const std::filesystem::path&, std::string_view head) {
  switch (gocad_kind(head)) {
    case GocadKind::tsurf:
    case GocadKind::model3d:
      return Identification::yes;
    case GocadKind::other_gocad:
      return Identification::no;
    case GocadKind::none:
      break;
  }
  return Identification::unknown;
}

}  // namespace basinmesh::gocad
