// readers.surface core: OBJ/OFF/PLY/STL through OpenMesh IO, exact coordinates from the text.
#include "openmesh_capture.hpp"
#include "surface_files.hpp"

#include <basinmesh/strings.hpp>

#include <text_scanner.hpp>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace basinmesh {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& message) {
  throw std::runtime_error(path.string() + ": " + message);
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const auto start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Lines of the text, comments (from `#`) removed when `hash_comments`.
template <class F>
void for_lines(std::string_view text, bool hash_comments, F f) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    auto line = text.substr(pos, end - pos);
    pos = end + 1;
    if (hash_comments) line = line.substr(0, line.find('#'));
    if (!f(line)) return;
  }
}

using Points = std::vector<std::array<double, 3>>;

std::optional<std::array<double, 3>> three(const std::vector<std::string_view>& w, std::size_t i, std::size_t j,
                                           std::size_t k) {
  if (std::max({i, j, k}) >= w.size()) return std::nullopt;
  const auto x = to_real(w[i]), y = to_real(w[j]), z = to_real(w[k]);
  if (!x || !y || !z) return std::nullopt;
  return std::array<double, 3>{*x, *y, *z};
}

// The `v x y z` records of an OBJ file, in order.
std::optional<Points> obj_points(std::string_view text) {
  Points points;
  bool ok = true;
  for_lines(text, true, [&](std::string_view line) {
    const auto w = words(line);
    if (w.empty() || w[0] != "v") return true;
    auto p = three(w, 1, 2, 3);
    if (!p) return ok = false;
    points.push_back(*p);
    return true;
  });
  return ok ? std::optional(points) : std::nullopt;
}

// The vertex lines of an ASCII OFF file ([ST][C][N][4][n]OFF, counts, vertices).
std::optional<Points> off_points(std::string_view text) {
  Points points;
  std::vector<std::string_view> numbers;
  bool header = false, bad = false;
  std::size_t count = 0;
  for_lines(text, true, [&](std::string_view line) {
    auto w = words(line);
    if (w.empty()) return true;
    if (!header) {
      header = true;
      if (w[0].find("OFF") == std::string_view::npos || w[0].find('4') != std::string_view::npos ||
          (w.size() > 1 && w[1] == "BINARY"))
        return !(bad = true);
      w.erase(w.begin());
      if (w.empty()) return true;
    }
    if (count == 0 && points.empty() && numbers.empty()) {
      const auto n = to_integer(w[0]);
      if (!n || *n < 0) return !(bad = true);
      count = static_cast<std::size_t>(*n);
      numbers.push_back(w[0]);  // counts seen
      return count > 0;
    }
    auto p = three(w, 0, 1, 2);
    if (!p) return !(bad = true);
    points.push_back(*p);
    return points.size() < count;
  });
  if (bad || points.size() != count) return std::nullopt;
  return points;
}

// The vertex element of an ASCII PLY file: its x y z columns.
std::optional<Points> ply_points(std::string_view text) {
  struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<std::string> properties;
  };
  std::vector<Element> elements;
  bool ascii = false, in_header = true, bad = false;
  std::size_t element = 0, seen = 0;
  std::array<std::size_t, 3> column{SIZE_MAX, SIZE_MAX, SIZE_MAX};
  Points points;
  for_lines(text, false, [&](std::string_view line) {
    const auto w = words(line);
    if (in_header) {
      if (w.empty()) return true;
      if (w[0] == "format") ascii = w.size() > 1 && w[1] == "ascii";
      if (w[0] == "element" && w.size() == 3) {
        const auto n = to_integer(w[2]);
        if (!n || *n < 0) return !(bad = true);
        elements.push_back({std::string(w[1]), static_cast<std::size_t>(*n), {}});
      }
      if (w[0] == "property" && !elements.empty()) elements.back().properties.emplace_back(w.back());
      if (w[0] == "end_header") {
        in_header = false;
        if (!ascii) return !(bad = true);
        for (; element < elements.size() && elements[element].name != "vertex"; ++element) {
        }
        if (element == elements.size()) return !(bad = true);
        const auto& props = elements[element].properties;
        for (std::size_t a = 0; a < 3; ++a) {
          const auto it = std::find(props.begin(), props.end(), std::string(1, static_cast<char>('x' + a)));
          if (it == props.end()) return !(bad = true);
          column[a] = static_cast<std::size_t>(it - props.begin());
        }
        seen = 0;
        for (std::size_t e = 0; e < element; ++e) seen += elements[e].count;  // lines before the vertices
      }
      return true;
    }
    if (w.empty()) return true;
    if (seen > 0) {
      --seen;
      return true;
    }
    auto p = three(w, column[0], column[1], column[2]);
    if (!p) return !(bad = true);
    points.push_back(*p);
    return points.size() < elements[element].count;
  });
  if (bad || in_header || element >= elements.size() || points.size() != elements[element].count) return std::nullopt;
  return points;
}

// The exact value agrees with what OpenMesh read when both round to the same float, give or take
// one float step (text -> float and text -> double -> float may differ in the last bit).
bool agrees(double exact, double read) {
  volatile float f = static_cast<float>(read);  // volatile: GCC 12.2's SLP drops (double)(float) pairs at -O2
  const auto step = std::nextafter(f, std::numeric_limits<float>::infinity()) - f;
  volatile float e = static_cast<float>(exact);
  return std::abs(static_cast<double>(e) - static_cast<double>(f)) <= static_cast<double>(step);
}

struct Key {
  std::array<std::uint64_t, 3> bits;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const { return k.bits[0] * 31 + k.bits[1] * 17 + k.bits[2]; }
};
Key key_of(const TriMesh::Point& p) {
  Key k{};
  std::memcpy(k.bits.data(), p.data(), sizeof k.bits);
  return k;
}

// OpenMesh's OFF reader trusts its counts and knows no comments: a `#` line, or a count larger
// than the file, sends it through that many failed reads (minutes for a few bytes of garbage).
// So the header is checked here, and OpenMesh gets the text without comments.
std::string prepared_off(const std::filesystem::path& path, const std::string& text) {
  std::string clean;
  clean.reserve(text.size());
  for_lines(text, true, [&](std::string_view line) {
    clean.append(line).push_back('\n');
    return true;
  });
  std::vector<std::string_view> numbers;
  bool header = false;
  for_lines(clean, false, [&](std::string_view line) {
    auto w = words(line);
    if (w.empty()) return true;
    if (!header) {
      header = true;
      const auto h = w.front();
      if (h.size() < 3 || h.substr(h.size() - 3) != "OFF")
        fail(path, "expected an OFF header ([ST][C][N]OFF), found " + quote_token(h));
      if (h.find('4') != std::string_view::npos || h.find('n') != std::string_view::npos)
        fail(path, "4D and nOFF files are not supported: expected a 3D OFF");
      if (w.size() > 1 && w[1] == "BINARY") fail(path, "binary OFF is not supported: expected an ASCII OFF");
      w.erase(w.begin());
    }
    numbers.insert(numbers.end(), w.begin(), w.end());
    return numbers.size() < 2;
  });
  for (std::size_t i = 0; i < 2; ++i) {
    const auto n = i < numbers.size() ? to_integer(numbers[i]) : std::nullopt;
    if (!n || *n < 0 || static_cast<std::uint64_t>(*n) > text.size())
      fail(path, std::string("expected the number of ") + (i == 0 ? "vertices" : "faces") +
                     " after the OFF header, found " +
                     (i < numbers.size() ? quote_token(numbers[i]) : "the end of the file"));
  }
  return clean;
}

// The same for PLY: every element count must fit in the file, and the header must end.
void check_ply(const std::filesystem::path& path, const std::string& text) {
  if (!std::string_view(text).starts_with("ply")) fail(path, "expected 'ply' on the first line");
  bool ended = false;
  for_lines(text, false, [&](std::string_view line) {
    const auto w = words(line);
    if (!w.empty() && w[0] == "end_header") return !(ended = true);
    if (w.size() == 3 && w[0] == "element") {
      const auto n = to_integer(w[2]);
      if (!n || *n < 0 || static_cast<std::uint64_t>(*n) > text.size())
        fail(path, "expected a count of " + std::string(w[1]) + " elements that the file can hold, found " +
                       quote_token(w[2]));
    }
    return true;
  });
  if (!ended) fail(path, "expected end_header, found the end of the file");
}

}  // namespace

BasinModel read_surface(const std::filesystem::path& path, SurfaceReadNotes* notes) {
  const auto ext = lower_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl")
    fail(path, "expected an .obj, .off, .ply or .stl surface");
  const std::string text = read_file(path);  // also: a clear error when it cannot be opened
  if (text.empty()) fail(path, "the file is empty");
  Surface surface;
  surface.name = path.stem().string();
  surface.role = SurfaceRole::horizon;
  std::string said, off;
  if (ext == ".off") off = prepared_off(path, text);
  if (ext == ".ply") check_ply(path, text);
  {
    OpenMeshCapture capture;
    OpenMesh::IO::Options options;
    bool ok = false;
    if (ext == ".off") {
      std::istringstream in(off);
      ok = OpenMesh::IO::read_mesh(surface.mesh, in, ".off", options);
    } else {
      ok = OpenMesh::IO::read_mesh(surface.mesh, path.string(), options);
    }
    said = capture.text();
    if (!ok) fail(path, "OpenMesh cannot read it" + (said.empty() ? std::string() : ": " + said));
  }
  if (surface.mesh.n_faces() == 0)
    fail(path, "expected triangles, found none" + (said.empty() ? std::string() : " (OpenMesh: " + said + ")"));
  if (!said.empty() && notes) notes->messages.push_back("OpenMesh: " + said);

  std::optional<Points> exact;
  if (ext == ".obj")
    exact = obj_points(text);
  else if (ext == ".off")
    exact = off_points(off);
  else if (ext == ".ply")
    exact = ply_points(text);
  auto& mesh = surface.mesh;
  const auto n = mesh.n_vertices();
  if (exact && exact->size() <= n) {
    bool match = true;
    for (std::size_t i = 0; i < exact->size() && match; ++i) {
      const auto& p = mesh.point(TriMesh::VertexHandle(static_cast<int>(i)));
      for (int k = 0; k < 3; ++k) match = match && agrees((*exact)[i][static_cast<std::size_t>(k)], p[k]);
    }
    if (match) {
      // OpenMesh appends copies of vertices where a face would be non-manifold: find their originals.
      std::unordered_map<Key, std::size_t, KeyHash> first;
      for (std::size_t i = 0; i < exact->size(); ++i)
        first.emplace(key_of(mesh.point(TriMesh::VertexHandle(static_cast<int>(i)))), i);
      std::size_t copies = 0;
      for (std::size_t i = exact->size(); i < n; ++i) {
        const TriMesh::VertexHandle v(static_cast<int>(i));
        auto it = first.find(key_of(mesh.point(v)));
        if (it == first.end()) continue;
        const auto& e = (*exact)[it->second];
        mesh.set_point(v, TriMesh::Point(e[0], e[1], e[2]));
        ++copies;
      }
      for (std::size_t i = 0; i < exact->size(); ++i) {
        const auto& e = (*exact)[i];
        mesh.set_point(TriMesh::VertexHandle(static_cast<int>(i)), TriMesh::Point(e[0], e[1], e[2]));
      }
      if (notes) {
        notes->exact = true;
        if (copies > 0)
          notes->messages.push_back(std::to_string(copies) +
                                    " vertices duplicated by OpenMesh where faces were non-manifold");
      }
    } else if (notes) {
      notes->messages.push_back(
          "the vertex records do not match what OpenMesh read: coordinates kept in single precision");
    }
  } else if (notes) {
    notes->messages.push_back(ext == ".stl" ? "STL holds single-precision coordinates"
                                            : "binary file: coordinates as OpenMesh read them (single precision)");
  }
  BasinModel model;
  model.name = surface.name;
  model.horizons.push_back(std::move(surface));
  return model;
}

Identification identify_surface(const std::filesystem::path& path, std::string_view head) {
  const auto ext = lower_extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl") return Identification::no;
  if (ext == ".ply") return head.starts_with("ply") ? Identification::yes : Identification::unknown;
  if (ext == ".off") {
    const auto first = head.substr(0, head.find_first_of(" \t\r\n"));
    return first.find("OFF") != std::string_view::npos ? Identification::yes : Identification::unknown;
  }
  if (ext == ".stl") {
    if (head.starts_with("solid")) return Identification::yes;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && head.size() >= 84) {
      std::uint32_t triangles = 0;
      std::memcpy(&triangles, head.data() + 80, 4);
      if (size == 84 + 50 * static_cast<std::uint64_t>(triangles)) return Identification::yes;
    }
    return Identification::unknown;
  }
  bool vertex = false;
  for_lines(head, true, [&](std::string_view line) {
    const auto w = words(line);
    vertex = !w.empty() && w[0] == "v";
    return !vertex;
  });
  return vertex ? Identification::yes : Identification::unknown;
}

}  // namespace basinmesh
