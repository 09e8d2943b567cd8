// writers.msh core: a VolumeMesh as Gmsh MSH 4.1, ASCII or binary.
#include "mesh_check.hpp"
#include "msh.hpp"
#include "msh_elements.hpp"
#include "text_output.hpp"

#include <basinmesh/atomic_file.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

[[noreturn]] void invalid(const std::string& message) { throw std::invalid_argument("VolumeMesh: " + message); }

// A value's bytes as binary MSH holds them: int for entity, type and data tags, size_t (8 bytes) for
// counts, node and element tags, double for reals.
template <class T>
void binary(TextOutput& out, T v) {
  out.bytes(&v, sizeof v);
}
void size(TextOutput& out, std::size_t v) { binary(out, static_cast<std::uint64_t>(v)); }
void small(TextOutput& out, std::int64_t v) { binary(out, static_cast<std::int32_t>(v)); }

std::string shortest(double v) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, v).ptr};
}

// Gmsh reads a physical name between double quotes, on one line.
std::string quoted(const std::string& name, const std::string& what) {
  if (name.find_first_of("\"\n\r") != std::string::npos)
    invalid(what + " '" + name + "' contains a double quote or a line break, which MSH names cannot hold");
  return "\"" + name + "\"";
}

struct Box {
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  void add(const double* p) {
    for (int k = 0; k < 3; ++k) {
      lo[static_cast<std::size_t>(k)] = std::min(lo[static_cast<std::size_t>(k)], p[k]);
      hi[static_cast<std::size_t>(k)] = std::max(hi[static_cast<std::size_t>(k)], p[k]);
    }
  }
  void write(TextOutput& out, bool in_binary) const {
    const bool empty = lo[0] > hi[0];
    for (const auto& side : {lo, hi})
      for (double v : side)
        if (in_binary)
          binary(out, empty ? 0.0 : v);
        else
          out.put(' ').real(empty ? 0.0 : v);
  }
};

// One element block: entity (dimension, tag), Gmsh type, and the cells or faces in it.
struct Block {
  int dim, entity, type;
  std::vector<std::int64_t> members;
};

// Elements grouped by entity, then by type in Gmsh type order, each group in mesh order.
template <class KeyOf>
std::vector<Block> group(std::size_t count, std::size_t keys, int dim, KeyOf key_of) {
  std::vector<std::size_t> sizes(keys, 0);
  std::vector<std::pair<int, int>> meaning(keys, {0, 0});
  std::vector<std::uint32_t> key(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto [k, entity, type] = key_of(i);
    key[i] = static_cast<std::uint32_t>(k);
    ++sizes[k];
    meaning[k] = {entity, type};
  }
  std::vector<Block> blocks;
  std::vector<std::size_t> slot(keys, 0);
  for (std::size_t k = 0; k < keys; ++k) {
    if (sizes[k] == 0) continue;
    slot[k] = blocks.size();
    blocks.push_back({dim, meaning[k].first, meaning[k].second, {}});
    blocks.back().members.reserve(sizes[k]);
  }
  for (std::size_t i = 0; i < count; ++i) blocks[slot[key[i]]].members.push_back(static_cast<std::int64_t>(i));
  return blocks;
}

int type_rank(int gmsh) { return gmsh - msh::kTetrahedron; }  // 4 5 6 7 -> 0 1 2 3

// `count` entries from the array, then `padding` entries of NaN (face elements: meshio wants every
// element to have a value).
void write_data(TextOutput& out, bool in_binary, int threads, const char* section, const NamedArray& a,
                std::size_t count, std::size_t padding = 0) {
  out.text("$").text(section).text("\n1\n").text(quoted(a.name, "array name")).text("\n1\n0\n3\n0\n");
  out.integer(a.components).put('\n').integer(static_cast<std::int64_t>(count + padding)).put('\n');
  const auto n = static_cast<std::size_t>(a.components);
  if (in_binary) {  // int tag, then the values
    for (std::size_t i = 0; i < count + padding; ++i) {
      small(out, static_cast<std::int64_t>(i + 1));
      for (std::size_t k = 0; k < n; ++k)
        binary(out, i < count ? a.values[i * n + k] : std::numeric_limits<double>::quiet_NaN());
    }
    out.text("\n$End").text(section).put('\n');
    return;
  }
  out.items(count + padding, threads, [&](TextBuffer& o, std::size_t i) {
    o.integer(static_cast<std::int64_t>(i + 1));
    for (std::size_t k = 0; k < n; ++k)
      if (i < count)
        o.put(' ').real(a.values[i * n + k]);
      else
        o.text(" nan");
    o.put('\n');
  });
  out.text("$End").text(section).put('\n');
}

// Where every cell, face and node goes in the file: the entities, their groups and boxes, the blocks.
struct Layout {
  const NamedArray* layer = nullptr;  // the cell array that names the volume entities
  std::vector<double> layers;         // its distinct values, ascending
  std::vector<std::string> volume_names;
  std::size_t volumes = 0, tags = 0, surfaces = 0, groups = 0;
  std::vector<char> used;  // per face tag, then the untagged faces: has faces
  std::vector<Box> volume_box, surface_box;
  std::vector<Block> blocks;  // volume blocks, then surface blocks

  [[nodiscard]] std::size_t cell_entity(std::size_t c) const {
    if (!layer) return 0;
    return static_cast<std::size_t>(std::lower_bound(layers.begin(), layers.end(), layer->values[c]) - layers.begin());
  }
  [[nodiscard]] std::size_t face_entity(const VolumeMesh& mesh, std::size_t f) const {
    return mesh.face_tag[f] < 0 ? tags : static_cast<std::size_t>(mesh.face_tag[f]);
  }
};

// Volume entities: one per distinct layer value (ascending), or one for all cells.
void plan_volumes(const VolumeMesh& mesh, Layout& l) {
  const std::size_t cells = mesh.cell_count();
  l.layer = mesh.find_cell_data("layer");
  if (l.layer && l.layer->components != 1)
    invalid("cell array 'layer' has " + std::to_string(l.layer->components) + " components");
  if (l.layer) {
    // Every value finite; the distinct ones, ascending: a few, in long runs of cells (not a sort of every cell's).
    double last = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t c = 0; c < cells; ++c) {
      const double v = l.layer->values[c];
      if (!std::isfinite(v)) invalid("cell " + std::to_string(c) + " has the layer " + shortest(v));
      if (v == last) continue;
      last = v;
      const auto at = std::lower_bound(l.layers.begin(), l.layers.end(), v);
      if (at == l.layers.end() || *at != v) l.layers.insert(at, v);
    }
  }
  l.volumes = cells == 0 ? 0 : (l.layer ? l.layers.size() : 1);
  for (double v : l.layers) l.volume_names.push_back("layer_" + shortest(v));
  if (cells > 0 && !l.layer) l.volume_names.emplace_back("volume");
}

// Surface entities: tag t is entity t + 1; untagged faces go to one entity without a group.
void plan_surfaces(const VolumeMesh& mesh, Layout& l) {
  l.tags = mesh.face_tag_names.size();
  l.used.assign(l.tags + 1, 0);
  for (std::size_t f = 0, faces = face_count(mesh); f < faces; ++f) {
    const auto n = mesh.face_offsets[f + 1] - mesh.face_offsets[f];
    if (n != 3 && n != 4)
      invalid("face " + std::to_string(f) + " has " + std::to_string(n) +
              " nodes; MSH surfaces hold triangles and quadrangles");
    l.used[l.face_entity(mesh, f)] = 1;
  }
  for (const auto& name : mesh.face_tag_names) {
    (void)quoted(name, "face tag name");
    if (name == kUntaggedFaces && l.used[l.tags])
      invalid("the face tag name '" + name + "' is what MSH files call the faces without a tag");
  }
  for (char u : l.used) l.surfaces += u != 0 ? 1 : 0;
  l.groups = l.volume_names.size() + l.tags + (l.used[l.tags] ? 1 : 0);
}

// The entities' boxes and the element blocks.
void plan_blocks(const VolumeMesh& mesh, Layout& l) {
  const std::size_t points = mesh.point_count(), cells = mesh.cell_count(), faces = face_count(mesh);
  const bool no_entity = l.volumes == 0 && l.surfaces == 0;
  if (no_entity && points > 0) l.volumes = 1;  // nodes need an entity to live in
  l.volume_box.assign(l.volumes, Box{});
  l.surface_box.assign(l.tags + 1, Box{});
  for (std::size_t c = 0; c < cells; ++c) {
    auto& box = l.volume_box[l.cell_entity(c)];
    for (auto i = mesh.offsets[c]; i < mesh.offsets[c + 1]; ++i)
      box.add(&mesh.points[static_cast<std::size_t>(mesh.connectivity[static_cast<std::size_t>(i)]) * 3]);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    auto& box = l.surface_box[l.face_entity(mesh, f)];
    for (auto i = mesh.face_offsets[f]; i < mesh.face_offsets[f + 1]; ++i)
      box.add(&mesh.points[static_cast<std::size_t>(mesh.face_connectivity[static_cast<std::size_t>(i)]) * 3]);
  }
  if (no_entity && points > 0)
    for (std::size_t p = 0; p < points; ++p) l.volume_box[0].add(&mesh.points[p * 3]);
  l.blocks = group(cells, std::max<std::size_t>(l.volumes, 1) * 4, 3, [&](std::size_t c) {
    const int type = msh::gmsh_type(static_cast<CellType>(mesh.cell_types[c]));
    const std::size_t entity = l.cell_entity(c);
    return std::tuple{entity * 4 + static_cast<std::size_t>(type_rank(type)), static_cast<int>(entity + 1), type};
  });
  auto surface_blocks = group(faces, (l.tags + 1) * 2, 2, [&](std::size_t f) {
    const std::size_t entity = l.face_entity(mesh, f);
    const bool quad = mesh.face_offsets[f + 1] - mesh.face_offsets[f] == 4;
    return std::tuple{entity * 2 + (quad ? 1 : 0), static_cast<int>(entity + 1),
                      quad ? msh::kQuadrangle : msh::kTriangle};
  });
  l.blocks.insert(l.blocks.end(), std::make_move_iterator(surface_blocks.begin()),
                  std::make_move_iterator(surface_blocks.end()));
}

Layout plan(const VolumeMesh& mesh) {
  Layout l;
  plan_volumes(mesh, l);
  plan_surfaces(mesh, l);
  for (const auto& a : mesh.point_data) (void)quoted(a.name, "array name");
  for (const auto& a : mesh.cell_data) (void)quoted(a.name, "array name");
  plan_blocks(mesh, l);
  return l;
}

// The sections of one file, in order, ASCII or binary.
class MshSections {
 public:
  MshSections(TextOutput& out, const VolumeMesh& mesh, const Layout& layout, bool binary, int threads)
      : out_(out), mesh_(mesh), l_(layout), bin_(binary), threads_(threads) {}

  void header() {
    if (bin_) {
      out_.text("$MeshFormat\n4.1 1 8\n");
      small(out_, 1);
      out_.text("\n$EndMeshFormat\n");
    } else {
      out_.text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
    }
  }

  void physical_names() {
    if (l_.groups == 0) return;
    out_.text("$PhysicalNames\n").integer(static_cast<std::int64_t>(l_.groups)).put('\n');
    for (std::size_t v = 0; v < l_.volume_names.size(); ++v)
      out_.text("3 ").integer(static_cast<std::int64_t>(v + 1)).put(' ').text(quoted(l_.volume_names[v], "")).put('\n');
    for (std::size_t t = 0; t < l_.tags; ++t)
      out_.text("2 ")
          .integer(static_cast<std::int64_t>(t + 1))
          .put(' ')
          .text(quoted(mesh_.face_tag_names[t], ""))
          .put('\n');
    if (l_.used[l_.tags])
      out_.text("2 ").integer(static_cast<std::int64_t>(l_.tags + 1)).text(" \"").text(kUntaggedFaces).text("\"\n");
    out_.text("$EndPhysicalNames\n");
  }

  void entities() {
    out_.text("$Entities\n");
    if (bin_) {
      for (std::size_t c : {std::size_t{0}, std::size_t{0}, l_.surfaces, l_.volumes}) size(out_, c);
    } else {
      out_.text("0 0 ").integer(static_cast<std::int64_t>(l_.surfaces)).put(' ');
      out_.integer(static_cast<std::int64_t>(l_.volumes)).put('\n');
    }
    for (std::size_t t = 0; t <= l_.tags; ++t)
      if (l_.used[t]) entity(t + 1, l_.surface_box[t], t + 1);
    for (std::size_t v = 0; v < l_.volumes; ++v)
      entity(v + 1, l_.volume_box[v], v < l_.volume_names.size() ? v + 1 : 0);
    out_.text(bin_ ? "\n$EndEntities\n" : "$EndEntities\n");
  }

  // Every node in one block of the first entity; node tag = point index + 1.
  void nodes() {
    const std::size_t points = mesh_.point_count();
    out_.text("$Nodes\n");
    const int node_dim = l_.volumes > 0 ? 3 : 2;
    const auto node_entity = l_.volumes > 0 ? 1 : std::find(l_.used.begin(), l_.used.end(), 1) - l_.used.begin() + 1;
    if (bin_) {
      const std::size_t first = points > 0 ? 1 : 0;
      for (std::size_t c : {first, points, first, points}) size(out_, c);
      if (points > 0) {
        small(out_, node_dim);
        small(out_, node_entity);
        small(out_, 0);
        size(out_, points);
        for (std::size_t p = 1; p <= points; ++p) size(out_, p);
        out_.bytes(mesh_.points.data(), mesh_.points.size() * sizeof(double));
      }
      out_.put('\n');
    } else if (points == 0) {
      out_.text("0 0 0 0\n");
    } else {
      const auto n = static_cast<std::int64_t>(points);
      out_.text("1 ").integer(n).text(" 1 ").integer(n).put('\n');
      out_.integer(node_dim).put(' ').integer(node_entity).text(" 0 ").integer(n).put('\n');
      out_.items(points, threads_,
                 [](TextBuffer& o, std::size_t p) { o.integer(static_cast<std::int64_t>(p) + 1).put('\n'); });
      const double* xyz = mesh_.points.data();
      out_.items(points, threads_, [xyz](TextBuffer& o, std::size_t p) {
        o.real(xyz[3 * p]).put(' ').real(xyz[3 * p + 1]).put(' ').real(xyz[3 * p + 2]).put('\n');
      });
    }
    out_.text("$EndNodes\n");
  }

  // Element tag = cell index + 1, then cells + face index + 1: reading sorts by tag back into mesh order.
  void elements() {
    const std::size_t cells = mesh_.cell_count();
    out_.text("$Elements\n");
    const auto total = static_cast<std::int64_t>(cells + face_count(mesh_));
    if (bin_) {
      for (std::int64_t c :
           {static_cast<std::int64_t>(l_.blocks.size()), total, std::int64_t{total > 0 ? 1 : 0}, total})
        size(out_, static_cast<std::size_t>(c));
    } else {
      out_.integer(static_cast<std::int64_t>(l_.blocks.size())).put(' ').integer(total).put(' ');
      out_.integer(total > 0 ? 1 : 0).put(' ').integer(total).put('\n');
    }
    for (const auto& b : l_.blocks) block(b);
    if (bin_) out_.put('\n');
    out_.text("$EndElements\n");
  }

  void data() {
    const std::size_t points = mesh_.point_count(), cells = mesh_.cell_count();
    if (points > 0)
      for (const auto& a : mesh_.point_data) write_data(out_, bin_, threads_, "NodeData", a, points);
    for (const auto& a : mesh_.cell_data)
      if (&a != l_.layer && cells > 0) write_data(out_, bin_, threads_, "ElementData", a, cells, face_count(mesh_));
  }

 private:
  // An entity: tag, bounding box, its physical group (tag `group`, none when 0), no bounding entities.
  void entity(std::size_t tag, const Box& box, std::size_t group) {
    if (bin_) {
      small(out_, static_cast<std::int64_t>(tag));
      box.write(out_, true);
      size(out_, group > 0 ? 1 : 0);
      if (group > 0) small(out_, static_cast<std::int64_t>(group));
      size(out_, 0);
      return;
    }
    out_.integer(static_cast<std::int64_t>(tag));
    box.write(out_, false);
    if (group > 0)
      out_.text(" 1 ").integer(static_cast<std::int64_t>(group)).text(" 0\n");
    else
      out_.text(" 0 0\n");
  }

  // One element block: its header, then per element its tag and its node tags (Gmsh's order).
  void block(const Block& b) {
    const std::size_t cells = mesh_.cell_count();
    if (bin_) {
      small(out_, b.dim);
      small(out_, b.entity);
      small(out_, b.type);
      size(out_, b.members.size());
    } else {
      out_.integer(b.dim).put(' ').integer(b.entity).put(' ').integer(b.type).put(' ');
      out_.integer(static_cast<std::int64_t>(b.members.size())).put('\n');
    }
    // Member m's tag and its node tags in Gmsh's order.
    auto with_element = [&](std::size_t m, const auto& write) {
      const auto i = static_cast<std::size_t>(b.members[m]);
      if (b.dim == 3) {
        const auto type = static_cast<CellType>(mesh_.cell_types[i]);
        const auto* nodes = &mesh_.connectivity[static_cast<std::size_t>(mesh_.offsets[i])];
        write(i + 1, basinmesh::node_count(type), [&](int k) { return nodes[msh::vtk_node(type, k)]; });
      } else {
        const auto* nodes = &mesh_.face_connectivity[static_cast<std::size_t>(mesh_.face_offsets[i])];
        write(cells + i + 1, static_cast<int>(mesh_.face_offsets[i + 1] - mesh_.face_offsets[i]),
              [&](int k) { return nodes[k]; });
      }
    };
    if (bin_) {
      for (std::size_t m = 0; m < b.members.size(); ++m)
        with_element(m, [&](std::size_t tag, int count, const auto& node) {
          size(out_, tag);
          for (int k = 0; k < count; ++k) size(out_, static_cast<std::size_t>(node(k) + 1));
        });
      return;
    }
    out_.items(b.members.size(), threads_, [&](TextBuffer& o, std::size_t m) {
      with_element(m, [&](std::size_t tag, int count, const auto& node) {
        o.integer(static_cast<std::int64_t>(tag));
        for (int k = 0; k < count; ++k) o.put(' ').integer(node(k) + 1);
        o.put('\n');
      });
    });
  }

  TextOutput& out_;
  const VolumeMesh& mesh_;
  const Layout& l_;
  bool bin_;
  int threads_;
};

}  // namespace

MshWriteSummary write_msh(const VolumeMesh& mesh, const std::filesystem::path& path, const MshWriteOptions& options) {
  check_volume_mesh(mesh);
  const Layout layout = plan(mesh);
  AtomicFile file(path);
  TextOutput out(file.temporary(), path);
  MshSections sections(out, mesh, layout, options.binary, options.threads);
  sections.header();
  sections.physical_names();
  sections.entities();
  sections.nodes();
  sections.elements();
  if (options.data) sections.data();
  out.close();
  MshWriteSummary summary{layout.volumes, layout.surfaces, layout.groups, out.written()};
  file.commit();
  return summary;
}

}  // namespace basinmesh
