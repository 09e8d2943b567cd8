#include "tetgen_fill.hpp"

#include "tetgen.hpp"
#include "text_scanner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace basinmesh::assembly {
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
                               " s (fill_time_limit)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw std::runtime_error("cannot run '" + program + "': is TetGen installed (Debian package tetgen)?");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("tetgen failed on the fault bands: " + last_lines(log) +
                             " (with BASINMESH_KEEP_FILL=1 in the environment its input stays in " + folder.string() +
                             ")");
}

}  // namespace

FillResult fill_with_tetgen(const VolumeMesh& mesh, const std::vector<BandFacet>& facets,
                            const FillSettings& settings) {
  FillResult result;
  if (facets.empty()) return result;
  // Only the points the facets use, in ascending id: TetGen keeps its input points first and in order.
  std::vector<std::int64_t> plc(mesh.point_count(), 0);
  for (const auto& f : facets)
    for (const auto v : f.polygon) plc[static_cast<std::size_t>(v)] = 1;
  std::vector<std::int64_t> ids;
  for (std::size_t p = 0; p < plc.size(); ++p)
    if (plc[p]) {
      plc[p] = static_cast<std::int64_t>(ids.size()) + 1;
      ids.push_back(static_cast<std::int64_t>(p));
    }

  const ScratchFolder folder;
  {
    std::FILE* out = std::fopen((folder.path() / "bands.poly").c_str(), "w");
    if (!out) throw std::runtime_error("cannot write the fault bands' PLC in " + folder.path().string());
    std::fprintf(out, "%zu 3 0 0\n", ids.size());
    for (std::size_t p = 0; p < ids.size(); ++p) {
      const double* x = &mesh.points[static_cast<std::size_t>(ids[p]) * 3];
      std::fprintf(out, "%zu %.17g %.17g %.17g\n", p + 1, x[0], x[1], x[2]);
    }
    std::fprintf(out, "%zu 1\n", facets.size());
    for (std::size_t f = 0; f < facets.size(); ++f) {  // marker: facet index + 1
      std::fprintf(out, "1 0 %zu\n%zu", f + 1, facets[f].polygon.size());
      for (const auto v : facets[f].polygon)
        std::fprintf(out, " %lld", static_cast<long long>(plc[static_cast<std::size_t>(v)]));
      std::fputc('\n', out);
    }
    std::fprintf(out, "0\n0\n");
    if (std::fclose(out) != 0) throw std::runtime_error("cannot write the fault bands' PLC");
  }
  std::string switches = "-pYAQ";
  if (settings.radius_edge > 0) {
    char q[32];
    std::snprintf(q, sizeof q, "q%.6g", settings.radius_edge);
    switches += q;
  }
  run(settings.tetgen, {switches, "bands.poly"}, folder.path(), folder.path() / "tetgen.log", settings.time_limit);

  const auto node_file = folder.path() / "bands.1.node";
  const TetgenNodes nodes = parse_tetgen_nodes(read_file(node_file), node_file);
  const auto ele_file = folder.path() / "bands.1.ele";
  const TetgenElements elements = parse_tetgen_elements(read_file(ele_file), ele_file, nodes);
  const auto face_file = folder.path() / "bands.1.face";
  const TetgenFaces faces = parse_tetgen_faces(read_file(face_file), face_file, nodes);

  const std::size_t count = nodes.points.size() / 3;
  if (count < ids.size())
    throw std::invalid_argument("tetgen dropped points of the fault bands' surface (coincident points?)");
  for (std::size_t p = 0; p < ids.size(); ++p)
    for (int d = 0; d < 3; ++d)
      if (nodes.points[3 * p + static_cast<std::size_t>(d)] !=
          mesh.points[static_cast<std::size_t>(ids[p]) * 3 + static_cast<std::size_t>(d)])
        throw std::invalid_argument("tetgen moved a point of the fault bands' surface");
  result.new_points.assign(nodes.points.begin() + static_cast<std::ptrdiff_t>(3 * ids.size()), nodes.points.end());
  auto mesh_id = [&](std::int64_t v) {  // v is 0-based in TetGen's numbering here
    return static_cast<std::size_t>(v) < ids.size()
               ? ids[static_cast<std::size_t>(v)]
               : static_cast<std::int64_t>(mesh.point_count()) + v - static_cast<std::int64_t>(ids.size());
  };
  for (const auto v : elements.connectivity) result.tetra.push_back(mesh_id(v));
  if (elements.cell_data.empty()) throw std::invalid_argument("tetgen gave the fault bands no region numbers");
  for (const double r : elements.cell_data.front().values) result.region.push_back(static_cast<std::int32_t>(r));
  for (std::size_t f = 0; f < faces.tag.size(); ++f) {
    if (faces.tag[f] < 0) continue;
    // The markers are named marker_<m> (no basinmesh names in the file): m - 1 is the facet.
    const std::string& name = faces.names[static_cast<std::size_t>(faces.tag[f])];
    const long marker = std::strtol(name.c_str() + name.find('_') + 1, nullptr, 10);
    if (marker < 1 || static_cast<std::size_t>(marker) > facets.size()) continue;
    for (int k = 0; k < 3; ++k)
      result.faces.push_back(mesh_id(faces.connectivity[3 * f + static_cast<std::size_t>(k)]));
    result.facet.push_back(static_cast<std::int32_t>(marker - 1));
  }
  return result;
}

}  // namespace basinmesh::assembly
