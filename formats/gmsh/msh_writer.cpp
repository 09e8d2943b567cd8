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
void write_data(TextOutput& out, bool in_binary, const char* section, const NamedArray& a, std::size_t count,
                std::size_t padding = 0) {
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
  for (std::size_t i = 0; i < count; ++i) {
    out.integer(static_cast<std::int64_t>(i + 1));
    for (std::size_t k = 0; k < n; ++k) out.put(' ').real(a.values[i * n + k]);
    out.put('\n');
  }
  for (std::size_t i = count; i < count + padding; ++i) {
    out.integer(static_cast<std::int64_t>(i + 1));
    for (std::size_t k = 0; k < n; ++k) out.text(" nan");
    out.put('\n');
  }
  out.text("$End").text(section).put('\n');
}

}  // namespace

MshWriteSummary write_msh(const VolumeMesh& mesh, const std::filesystem::path& path, const MshWriteOptions& options) {
  check_volume_mesh(mesh);
  const std::size_t points = mesh.point_count(), cells = mesh.cell_count(), faces = face_count(mesh);

  // Volume entities: one per distinct layer value (ascending), or one for all cells.
  const NamedArray* layer = mesh.find_cell_data("layer");
  if (layer && layer->components != 1)
    invalid("cell array 'layer' has " + std::to_string(layer->components) + " components");
  std::vector<double> layers;
  if (layer) {
    for (std::size_t c = 0; c < cells; ++c)
      if (!std::isfinite(layer->values[c]))
        invalid("cell " + std::to_string(c) + " has the layer " + shortest(layer->values[c]));
    layers = layer->values;
    std::sort(layers.begin(), layers.end());
    layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
  }
  std::size_t volumes = cells == 0 ? 0 : (layer ? layers.size() : 1);
  std::vector<std::string> volume_names;
  for (double v : layers) volume_names.push_back("layer_" + shortest(v));
  if (cells > 0 && !layer) volume_names.emplace_back("volume");

  // Surface entities: tag t is entity t + 1; untagged faces go to one entity without a group.
  const std::size_t tags = mesh.face_tag_names.size();
  std::vector<char> used(tags + 1, 0);
  for (std::size_t f = 0; f < faces; ++f) {
    const auto n = mesh.face_offsets[f + 1] - mesh.face_offsets[f];
    if (n != 3 && n != 4)
      invalid("face " + std::to_string(f) + " has " + std::to_string(n) +
              " nodes; MSH surfaces hold triangles and quadrangles");
    used[mesh.face_tag[f] < 0 ? tags : static_cast<std::size_t>(mesh.face_tag[f])] = 1;
  }
  for (const auto& name : mesh.face_tag_names) {
    (void)quoted(name, "face tag name");
    if (name == kUntaggedFaces && used[tags])
      invalid("the face tag name '" + name + "' is what MSH files call the faces without a tag");
  }
  for (const auto& a : mesh.point_data) (void)quoted(a.name, "array name");
  for (const auto& a : mesh.cell_data) (void)quoted(a.name, "array name");
  const bool no_entity = volumes == 0 && std::find(used.begin(), used.end(), 1) == used.end();
  if (no_entity && points > 0) volumes = 1;  // nodes need an entity to live in

  const auto cell_entity = [&](std::size_t c) -> std::size_t {
    if (!layer) return 0;
    return static_cast<std::size_t>(std::lower_bound(layers.begin(), layers.end(), layer->values[c]) - layers.begin());
  };
  std::vector<Box> volume_box(volumes), surface_box(tags + 1);
  for (std::size_t c = 0; c < cells; ++c) {
    auto& box = volume_box[cell_entity(c)];
    for (auto i = mesh.offsets[c]; i < mesh.offsets[c + 1]; ++i)
      box.add(&mesh.points[static_cast<std::size_t>(mesh.connectivity[static_cast<std::size_t>(i)]) * 3]);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    auto& box = surface_box[mesh.face_tag[f] < 0 ? tags : static_cast<std::size_t>(mesh.face_tag[f])];
    for (auto i = mesh.face_offsets[f]; i < mesh.face_offsets[f + 1]; ++i)
      box.add(&mesh.points[static_cast<std::size_t>(mesh.face_connectivity[static_cast<std::size_t>(i)]) * 3]);
  }
  if (no_entity && points > 0)
    for (std::size_t p = 0; p < points; ++p) volume_box[0].add(&mesh.points[p * 3]);

  auto blocks = group(cells, std::max<std::size_t>(volumes, 1) * 4, 3, [&](std::size_t c) {
    const int type = msh::gmsh_type(static_cast<CellType>(mesh.cell_types[c]));
    const std::size_t entity = cell_entity(c);
    return std::tuple{entity * 4 + static_cast<std::size_t>(type_rank(type)), static_cast<int>(entity + 1), type};
  });
  auto surface_blocks = group(faces, (tags + 1) * 2, 2, [&](std::size_t f) {
    const std::size_t entity = mesh.face_tag[f] < 0 ? tags : static_cast<std::size_t>(mesh.face_tag[f]);
    const bool quad = mesh.face_offsets[f + 1] - mesh.face_offsets[f] == 4;
    return std::tuple{entity * 2 + (quad ? 1 : 0), static_cast<int>(entity + 1),
                      quad ? msh::kQuadrangle : msh::kTriangle};
  });
  blocks.insert(blocks.end(), std::make_move_iterator(surface_blocks.begin()),
                std::make_move_iterator(surface_blocks.end()));

  AtomicFile file(path);
  TextOutput out(file.temporary(), path);
  const bool bin = options.binary;
  if (bin) {
    out.text("$MeshFormat\n4.1 1 8\n");
    small(out, 1);
    out.text("\n$EndMeshFormat\n");
  } else {
    out.text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  }

  const std::size_t groups = volume_names.size() + tags + (used[tags] ? 1 : 0);
  if (groups > 0) {
    out.text("$PhysicalNames\n").integer(static_cast<std::int64_t>(groups)).put('\n');
    for (std::size_t v = 0; v < volume_names.size(); ++v)
      out.text("3 ").integer(static_cast<std::int64_t>(v + 1)).put(' ').text(quoted(volume_names[v], "")).put('\n');
    for (std::size_t t = 0; t < tags; ++t)
      out.text("2 ")
          .integer(static_cast<std::int64_t>(t + 1))
          .put(' ')
          .text(quoted(mesh.face_tag_names[t], ""))
          .put('\n');
    if (used[tags])
      out.text("2 ").integer(static_cast<std::int64_t>(tags + 1)).text(" \"").text(kUntaggedFaces).text("\"\n");
    out.text("$EndPhysicalNames\n");
  }

  std::size_t surfaces = 0;
  for (char u : used) surfaces += u != 0 ? 1 : 0;
  // An entity: tag, bounding box, its physical group (tag `group`, none when 0), no bounding entities.
  const auto entity = [&](std::size_t tag, const Box& box, std::size_t group) {
    if (bin) {
      small(out, static_cast<std::int64_t>(tag));
      box.write(out, true);
      size(out, group > 0 ? 1 : 0);
      if (group > 0) small(out, static_cast<std::int64_t>(group));
      size(out, 0);
      return;
    }
    out.integer(static_cast<std::int64_t>(tag));
    box.write(out, false);
    if (group > 0)
      out.text(" 1 ").integer(static_cast<std::int64_t>(group)).text(" 0\n");
    else
      out.text(" 0 0\n");
  };
  out.text("$Entities\n");
  if (bin) {
    for (std::size_t c : {std::size_t{0}, std::size_t{0}, surfaces, volumes}) size(out, c);
  } else {
    out.text("0 0 ").integer(static_cast<std::int64_t>(surfaces)).put(' ');
    out.integer(static_cast<std::int64_t>(volumes)).put('\n');
  }
  for (std::size_t t = 0; t <= tags; ++t)
    if (used[t]) entity(t + 1, surface_box[t], t + 1);
  for (std::size_t v = 0; v < volumes; ++v) entity(v + 1, volume_box[v], v < volume_names.size() ? v + 1 : 0);
  out.text(bin ? "\n$EndEntities\n" : "$EndEntities\n");

  // Every node in one block of the first entity; node tag = point index + 1.
  out.text("$Nodes\n");
  const int node_dim = volumes > 0 ? 3 : 2;
  const auto node_entity = volumes > 0 ? 1 : std::find(used.begin(), used.end(), 1) - used.begin() + 1;
  if (bin) {
    const std::size_t first = points > 0 ? 1 : 0;
    for (std::size_t c : {first, points, first, points}) size(out, c);
    if (points > 0) {
      small(out, node_dim);
      small(out, node_entity);
      small(out, 0);
      size(out, points);
      for (std::size_t p = 1; p <= points; ++p) size(out, p);
      out.bytes(mesh.points.data(), mesh.points.size() * sizeof(double));
    }
    out.put('\n');
  } else if (points == 0) {
    out.text("0 0 0 0\n");
  } else {
    const auto n = static_cast<std::int64_t>(points);
    out.text("1 ").integer(n).text(" 1 ").integer(n).put('\n');
    out.integer(node_dim).put(' ').integer(node_entity).text(" 0 ").integer(n).put('\n');
    for (std::int64_t p = 1; p <= n; ++p) out.integer(p).put('\n');
    for (std::size_t p = 0; p < points; ++p)
      out.real(mesh.points[3 * p])
          .put(' ')
          .real(mesh.points[3 * p + 1])
          .put(' ')
          .real(mesh.points[3 * p + 2])
          .put('\n');
  }
  out.text("$EndNodes\n");

  // Element tag = cell index + 1, then cells + face index + 1: reading sorts by tag back into mesh order.
  out.text("$Elements\n");
  const auto total = static_cast<std::int64_t>(cells + faces);
  if (bin) {
    for (std::int64_t c : {static_cast<std::int64_t>(blocks.size()), total, std::int64_t{total > 0 ? 1 : 0}, total})
      size(out, static_cast<std::size_t>(c));
    for (const auto& b : blocks) {
      small(out, b.dim);
      small(out, b.entity);
      small(out, b.type);
      size(out, b.members.size());
      for (auto m : b.members) {
        if (b.dim == 3) {
          const auto c = static_cast<std::size_t>(m);
          const auto type = static_cast<CellType>(mesh.cell_types[c]);
          const auto* nodes = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c])];
          size(out, c + 1);
          for (int i = 0, n = basinmesh::node_count(type); i < n; ++i)
            size(out, static_cast<std::size_t>(nodes[msh::vtk_node(type, i)] + 1));
        } else {
          const auto f = static_cast<std::size_t>(m);
          size(out, cells + f + 1);
          for (auto i = mesh.face_offsets[f]; i < mesh.face_offsets[f + 1]; ++i)
            size(out, static_cast<std::size_t>(mesh.face_connectivity[static_cast<std::size_t>(i)] + 1));
        }
      }
    }
    out.put('\n');
  } else {
    out.integer(static_cast<std::int64_t>(blocks.size())).put(' ').integer(total).put(' ');
    out.integer(total > 0 ? 1 : 0).put(' ').integer(total).put('\n');
  }
  for (const auto& b : std::span<const Block>(blocks.data(), bin ? 0 : blocks.size())) {
    out.integer(b.dim).put(' ').integer(b.entity).put(' ').integer(b.type).put(' ');
    out.integer(static_cast<std::int64_t>(b.members.size())).put('\n');
    if (b.dim == 3) {
      for (auto c : b.members) {
        const auto type = static_cast<CellType>(mesh.cell_types[static_cast<std::size_t>(c)]);
        const auto* nodes = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[static_cast<std::size_t>(c)])];
        out.integer(c + 1);
        for (int i = 0, n = basinmesh::node_count(type); i < n; ++i)
          out.put(' ').integer(nodes[msh::vtk_node(type, i)] + 1);
        out.put('\n');
      }
    } else {
      for (auto f : b.members) {
        out.integer(static_cast<std::int64_t>(cells) + f + 1);
        for (auto i = mesh.face_offsets[static_cast<std::size_t>(f)];
             i < mesh.face_offsets[static_cast<std::size_t>(f) + 1]; ++i)
          out.put(' ').integer(mesh.face_connectivity[static_cast<std::size_t>(i)] + 1);
        out.put('\n');
      }
    }
  }
  out.text("$EndElements\n");

  if (options.data) {
    if (points > 0)
      for (const auto& a : mesh.point_data) write_data(out, bin, "NodeData", a, points);
    for (const auto& a : mesh.cell_data)
      if (&a != layer && cells > 0) write_data(out, bin, "ElementData", a, cells, faces);
  }
  out.close();
  MshWriteSummary summary{volumes, surfaces, groups, out.written()};
  file.commit();
  return summary;
}

}  // namespace basinmesh
