#include "tetgen_fill.hpp"

#include "planar_polygon.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include "tetgen.hpp"
#include "text_scanner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

namespace basinmesh::filling {
namespace {

namespace fs = std::filesystem;

// A private folder, removed with everything in it however the fill ends (kept, to look at
// TetGen's input, when BASINMESH_KEEP_FILL is set).
class ScratchFolder {
 public:
  ScratchFolder() {
    static std::atomic<unsigned> counter{0};
    path_ =
        fs::temp_directory_path() / ("basinmesh-fill-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    if (!std::getenv("BASINMESH_KEEP_FILL")) fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The least time TetGen's own triangulation of the polygons, the last fallback, is given.
constexpr double kFallbackSeconds = 60;

// TetGen ran and failed (an assertion in its boundary recovery, say): what a smaller input may avoid.
struct TetgenFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string last_lines(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs `program args...` in `folder`, output to `log`; kills it after `limit` seconds.
// posix_spawn, not fork: the stage runs beside other threads.
void run(const std::string& program, const std::vector<std::string>& args, const fs::path& folder, const fs::path& log,
         double limit) {
  std::vector<std::string> argv_text{program};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int failed = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0)
    throw std::runtime_error("cannot run '" + program + "': is TetGen installed (Debian package tetgen)? (" +
                             std::strerror(failed) + ")");
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw std::runtime_error("lost the tetgen process");
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      throw std::runtime_error("tetgen did not finish within " + std::to_string(static_cast<int>(limit)) +
                               " s (time_limit; the fallback on TetGen's own triangles has ten times the first "
                               "attempt's time, at least " +
                               std::to_string(static_cast<int>(kFallbackSeconds)) + " s)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw TetgenFailed("tetgen failed on the fault bands: " +
                       (WIFSIGNALED(status) ? std::string(strsignal(WTERMSIG(status))) : last_lines(log)) +
                       " (with BASINMESH_KEEP_FILL=1 in the environment its input stays in " + folder.string() + ")");
}

}  // namespace

namespace {

// The facets in groups that share no point, each a closed surface of its own, in the order of
// their first facets. TetGen meshes each alone: TetGen 1.5.0's boundary recovery can assert
// ("removeedgebyflips: n >= 3") on the union where it succeeds on every part, and the parts
// run side by side.
std::vector<std::vector<std::size_t>> components(const VolumeMesh& mesh, const std::vector<CavityFacet>& facets) {
  std::vector<std::int64_t> lead(mesh.point_count());
  for (std::size_t p = 0; p < lead.size(); ++p) lead[p] = static_cast<std::int64_t>(p);
  auto find = [&](std::int64_t v) {
    while (lead[static_cast<std::size_t>(v)] != v)
      v = lead[static_cast<std::size_t>(v)] = lead[static_cast<std::size_t>(lead[static_cast<std::size_t>(v)])];
    return v;
  };
  for (const auto& f : facets)
    for (const auto v : f.polygon) {
      const auto a = find(f.polygon.front()), b = find(v);
      if (a != b) lead[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  std::map<std::int64_t, std::size_t> group;
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto [it, fresh] = group.emplace(find(facets[f].polygon.front()), out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(f);
  }
  return out;
}

struct PartOutput {
  std::vector<std::size_t> facets;  // PLC facet k is (a piece of) facets[k]
  std::vector<std::int64_t> ids;    // PLC point k is mesh point ids[k]
  TetgenNodes nodes;
  TetgenElements elements;
  TetgenFaces faces;
  std::size_t tolerance = 0;  // the kCoplanarity TetGen took
  bool own_triangles = true;  // the polygons given as our triangles (else TetGen's)
};

// TetGen's coplanarity tolerances (-T), tried in turn where its default (1e-8) fails: horizons
// are nearly flat over kilometres, so neighbouring facets pass for coplanar, and TetGen 1.5.0
// then fails to recover the facets it merged. With the paper's placement on modelA2 a part at
// 150 x 150 needs 1e-12, one at 200 x 200 1e-16 (1e-10 to 1e-14 assert there).
constexpr std::array<const char*, 3> kCoplanarity{"", "T1e-12", "T1e-16"};
// A tetrahedron whose scaled Jacobian is below this is flat (the sliver TetGen leaves in modelA2's
// bands at 200 x 200 has 7e-6).
constexpr double kFlat = 1e-12;

// The facets' polygons (the box sides' pieces) as our triangles (planar_polygon.hpp), cut once
// for every attempt; a polygon that has none leaves its list empty and says why.
struct OwnTriangles {
  std::vector<std::vector<std::array<std::int64_t, 3>>> of;  // per facet of more than three points
  std::string refusal;
};

OwnTriangles own_triangles_of(const VolumeMesh& mesh, const std::vector<CavityFacet>& facets) {
  OwnTriangles out;
  out.of.resize(facets.size());
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets[f].polygon.size() == 3) continue;
    try {
      out.of[f] = triangulate_planar(facets[f].polygon, mesh);
    } catch (const std::invalid_argument& e) {
      out.refusal = e.what();
    }
  }
  return out;
}

// own: the polygons as our triangles, or nullptr: as given (TetGen cuts them).
PartOutput mesh_part(const VolumeMesh& mesh, const std::vector<CavityFacet>& facets,
                     const std::vector<std::size_t>& part, const FillSettings& settings, const fs::path& folder,
                     const std::string& stem, std::size_t tolerance, const OwnTriangles* own) {
  PartOutput out;
  out.tolerance = tolerance;
  out.own_triangles = own != nullptr;
  // The part as a surface of its own points (ascending mesh id: TetGen keeps its input points
  // first and in order), each facet numbered by its place in the part.
  std::map<std::int64_t, std::int64_t> local;
  for (const std::size_t f : part)
    for (const auto v : facets[f].polygon) local.emplace(v, 0);
  VolumeMesh surface;
  for (auto& [v, k] : local) {
    k = static_cast<std::int64_t>(out.ids.size());
    out.ids.push_back(v);
    surface.points.insert(surface.points.end(), mesh.points.begin() + 3 * v, mesh.points.begin() + 3 * v + 3);
  }
  auto add_facet = [&](std::size_t f, std::span<const std::int64_t> polygon) {
    for (const auto v : polygon) surface.face_connectivity.push_back(local.at(v));
    surface.face_offsets.push_back(static_cast<MeshIndex>(surface.face_connectivity.size()));
    surface.face_tag.push_back(-1);
    out.facets.push_back(f);
  };
  for (const std::size_t f : part) {
    const auto& polygon = facets[f].polygon;
    if (!own || polygon.size() == 3) {
      add_facet(f, polygon);
      continue;
    }
    if (own->of[f].empty()) throw TetgenFailed(own->refusal);
    for (const auto& t : own->of[f]) add_facet(f, t);
  }
  TetgenPlcOptions numbered;
  numbered.number_facets = true;
  write_tetgen_plc(surface, folder / (stem + ".poly"), numbered);
  std::string switches = "-pYAQ";
  switches += kCoplanarity[tolerance];
  if (settings.radius_edge > 0) {
    char q[32];
    std::snprintf(q, sizeof q, "q%.6g", settings.radius_edge);
    switches += q;
  }
  run(settings.tetgen, {switches, stem + ".poly"}, folder, folder / (stem + ".log"), settings.time_limit);
  const auto node_file = folder / (stem + ".1.node");
  out.nodes = parse_tetgen_nodes(read_file(node_file), node_file);
  const auto ele_file = folder / (stem + ".1.ele");
  out.elements = parse_tetgen_elements(read_file(ele_file), ele_file, out.nodes);
  const auto face_file = folder / (stem + ".1.face");
  out.faces = parse_tetgen_faces(read_file(face_file), face_file, out.nodes);
  if (out.nodes.points.size() / 3 < out.ids.size())
    throw TetgenFailed(  // a facet it could not recover let its removal of the outside into the domain
        "tetgen dropped points of the fault bands' surface (it removed part of the inside as outside)");
  for (std::size_t p = 0; p < out.ids.size(); ++p)
    for (std::size_t d = 0; d < 3; ++d)
      if (out.nodes.points[3 * p + d] != mesh.points[static_cast<std::size_t>(out.ids[p]) * 3 + d])
        throw TetgenFailed("tetgen moved a point of the fault bands' surface");
  if (out.elements.cell_data.empty()) throw std::invalid_argument("tetgen gave the fault bands no region numbers");
  // TetGen 1.5.0 can leave a flat tetrahedron where a facet's border has collinear points (on
  // modelA5 at 200 x 200 three nodes of box_bottom's northern row, the middle one left hanging).
  for (std::size_t t = 0; t < out.elements.connectivity.size(); t += 4) {
    std::array<Vec3, 4> corner{};
    for (std::size_t c = 0; c < 4; ++c)
      for (std::size_t d = 0; d < 3; ++d)
        corner[c][d] = out.nodes.points[static_cast<std::size_t>(out.elements.connectivity[t + c]) * 3 + d];
    if (!(scaled_jacobian(CellType::tetra, corner) > kFlat))
      throw TetgenFailed("tetgen left a flat tetrahedron in the fault bands");
  }
  // A facet shared with a cell must come back without a point of TetGen's on it: the cell's face would meet a
  // split one (a hanging node, an open seam). TetGen 1.5.0 did that despite -Y on modelA5 at 126 cells a side.
  const auto given = static_cast<MeshIndex>(out.ids.size());
  for (std::size_t t = 0; t < out.faces.marker.size(); ++t) {
    const std::int64_t marker = out.faces.marker[t];
    if (marker < 1 || static_cast<std::size_t>(marker) > out.facets.size()) continue;
    if (facets[out.facets[static_cast<std::size_t>(marker - 1)]].tag >= 0) continue;
    for (std::size_t c = 0; c < 3; ++c)
      if (out.faces.connectivity[3 * t + c] >= given)
        throw TetgenFailed("tetgen put a point of its own on a face the fault bands share with a cell");
  }
  return out;
}

// A part's facets layer by layer: the facets that name layer L bound layer L's bands alone.
std::vector<std::vector<std::size_t>> by_layer(const std::vector<CavityFacet>& facets,
                                               const std::vector<std::size_t>& part) {
  std::map<std::int32_t, std::vector<std::size_t>> layers;
  for (const std::size_t f : part)
    for (const std::int32_t l : facets[f].layers)
      if (l >= 0) layers[l].push_back(f);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [l, list] : layers) out.push_back(std::move(list));
  return out;
}

}  // namespace

FillResult fill_with_tetgen(const VolumeMesh& mesh, const std::vector<CavityFacet>& facets,
                            const FillSettings& settings, FillReport& report) {
  FillResult result;
  if (facets.empty()) return result;
  // Each part meshed alone, side by side; a part TetGen fails on is meshed again with tighter
  // coplanarity tolerances, and if those fail too, layer by layer (smaller surfaces that share
  // their horizon and fault facets, which -Y keeps as given, so the layers conform; each layer
  // with either tolerance): TetGen 1.5.0's boundary recovery can assert on a part and succeed on
  // every layer of it. Only a layer that fails with every tolerance stops the fill.
  const auto parts = components(mesh, facets);
  const ScratchFolder folder;
  std::vector<std::vector<PartOutput>> outputs(parts.size());
  std::vector<std::exception_ptr> errors(parts.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> retried{0}, tight{0}, polygons{0};
  const OwnTriangles ours = own_triangles_of(mesh, facets);
  // A surface meshed with TetGen's default tolerance, else with the tighter ones in turn; its
  // polygons (the box sides' pieces) as our triangles (planar_polygon.hpp) or as TetGen cuts them.
  auto mesh_either = [&](const std::vector<std::size_t>& facets_of, const std::string& stem, bool own,
                         const FillSettings& limits) {
    for (std::size_t t = 0;; ++t) {
      try {
        return mesh_part(mesh, facets, facets_of, limits, folder.path(),
                         stem + (own ? "" : "_polygons") + (t > 0 ? "_tight" + std::to_string(t) : ""), t,
                         own ? &ours : nullptr);
      } catch (const TetgenFailed&) {
        if (t + 1 == kCoplanarity.size()) throw;
      }
    }
  };
  // Our triangles first, whole then layer by layer; then TetGen's, whole then layer by layer. TetGen 1.5.0
  // fails on some of our triangles and hangs on some of its own: those get ten times what ours took, at least
  // kFallbackSeconds, within time_limit, so that a refusal comes in minutes (modelA5 at 130 a side).
  auto work = [&] {
    for (std::size_t p; (p = next++) < parts.size();) {
      const std::string stem = "bands" + std::to_string(p);
      const auto layers = by_layer(facets, parts[p]);
      const auto start = std::chrono::steady_clock::now();
      std::string first;  // why our triangles failed: the refusal says it, not only the fallback's end
      try {
        for (const bool own : {true, false}) {
          FillSettings limits = settings;
          if (!own) {
            const double taken = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            limits.time_limit = std::min(settings.time_limit, std::max(kFallbackSeconds, 10 * taken));
          }
          try {
            outputs[p] = {mesh_either(parts[p], stem, own, limits)};
            if (outputs[p].back().tolerance > 0) ++tight;
            if (!own) ++polygons;
            break;
          } catch (const TetgenFailed& e) {
            if (first.empty()) first = e.what();
            if (layers.size() < 2 && !own) throw;
          }
          if (layers.size() < 2) continue;
          try {
            outputs[p].clear();
            for (std::size_t l = 0; l < layers.size(); ++l)
              outputs[p].push_back(mesh_either(layers[l], stem + "_layer" + std::to_string(l), own, limits));
            ++retried;
            if (!own) ++polygons;
            break;
          } catch (const TetgenFailed&) {
            if (!own) throw;
          }
        }
      } catch (const std::exception& e) {
        const std::string what = e.what();
        errors[p] = first.empty() || what == first
                        ? std::current_exception()
                        : std::make_exception_ptr(std::runtime_error(what + "; before that, " + first));
      } catch (...) {
        errors[p] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> workers;
    const std::size_t n = std::min<std::size_t>(parts.size(), std::max(1U, std::thread::hardware_concurrency()));
    for (std::size_t w = 0; w < n; ++w) workers.emplace_back(work);
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  report.parts = parts.size();
  report.parts_by_layer = retried;
  report.parts_tightened = tight;
  report.parts_as_polygons = polygons;

  // The parts in order: their new points after the mesh's, their regions numbered apart.
  std::int64_t first_new = static_cast<std::int64_t>(mesh.point_count());
  std::int32_t first_region = 0;
  std::vector<std::uint8_t> written(facets.size(), 0);  // a facet two layers share comes back from both
  std::vector<const PartOutput*> in_order;              // the parts of every run of layers, one after another
  for (const auto& run : outputs)
    for (const PartOutput& part : run) in_order.push_back(&part);
  for (const PartOutput* each : in_order) {
    const PartOutput& part = *each;
    const std::size_t given = part.ids.size();
    result.new_points.insert(result.new_points.end(),
                             part.nodes.points.begin() + static_cast<std::ptrdiff_t>(3 * given),
                             part.nodes.points.end());
    auto mesh_id = [&](std::int64_t v) {  // v is 0-based in TetGen's numbering here
      return static_cast<std::size_t>(v) < given ? part.ids[static_cast<std::size_t>(v)]
                                                 : first_new + v - static_cast<std::int64_t>(given);
    };
    for (const auto v : part.elements.connectivity) result.tetra.push_back(mesh_id(v));
    std::int32_t last = 0;
    for (const double r : part.elements.cell_data.front().values) {
      // Region 0 is TetGen's "in no region": it stays 0 (the caller labels those tetrahedra apart).
      const auto region = static_cast<std::int32_t>(r);
      result.region.push_back(region == 0 ? 0 : first_region + region);
      last = std::max(last, region);
    }
    first_region += last;
    for (std::size_t f = 0; f < part.faces.marker.size(); ++f) {
      const std::int64_t marker = part.faces.marker[f];  // the facet's place in its part, from 1
      if (marker < 1 || static_cast<std::size_t>(marker) > part.facets.size()) continue;
      const std::size_t facet = part.facets[static_cast<std::size_t>(marker - 1)];
      if (written[facet]) continue;
      for (std::size_t k = 0; k < 3; ++k) result.faces.push_back(mesh_id(part.faces.connectivity[3 * f + k]));
      result.facet.push_back(static_cast<std::int32_t>(facet));
    }
    for (const std::size_t f : part.facets) written[f] = 1;
    first_new += static_cast<std::int64_t>(part.nodes.points.size() / 3 - given);
  }
  return result;
}

}  // namespace basinmesh::filling
