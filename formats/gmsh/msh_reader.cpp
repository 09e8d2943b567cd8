// readers.msh core: Gmsh MSH 4.1, ASCII or binary -> VolumeMesh.
#include "mapped_file.hpp"
#include "msh.hpp"
#include "msh_elements.hpp"

#include <basinmesh/strings.hpp>

#include <text_scanner.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>
#include <utility>

namespace basinmesh {
namespace {

// Node and element tags are size_t in Gmsh; entity and physical tags int.
constexpr std::int64_t kMaxTag = std::numeric_limits<std::int32_t>::max() * std::int64_t{64};
constexpr std::int64_t kMaxSmallTag = std::numeric_limits<std::int32_t>::max();

// Elements of one dimension as read, in file order.
struct ElementList {
  std::vector<std::int64_t> tag;
  std::vector<std::uint8_t> type;  // CellType for volumes, node count for faces
  std::vector<std::int32_t> physical;
  std::vector<MeshIndex> offsets{0};
  std::vector<MeshIndex> nodes;  // point indices, VTK order
  [[nodiscard]] std::size_t size() const { return tag.size(); }
  void reserve(std::size_t n) {
    tag.reserve(n);
    type.reserve(n);
    physical.reserve(n);
    offsets.reserve(n + 1);
    nodes.reserve(n * 4);
  }
};

struct DataArray {
  std::string name;
  int components = 1;
  std::vector<std::int64_t> tags;
  std::vector<double> values;
};

// node or element tag -> index, dense when the tags are (nearly) contiguous.
class TagMap {
 public:
  void reset(std::int64_t min, std::int64_t max, std::size_t count) {
    dense_.clear();
    sparse_.clear();
    min_ = min;
    use_dense_ = max >= min && static_cast<std::uint64_t>(max - min) <= 2 * static_cast<std::uint64_t>(count) + 1024;
    if (use_dense_) dense_.assign(static_cast<std::size_t>(max - min + 1), -1);
  }
  [[nodiscard]] bool dense() const { return use_dense_; }
  // false when the tag is already there
  bool insert(std::int64_t tag, std::int64_t value) {
    if (use_dense_) {
      if (tag < min_ || static_cast<std::uint64_t>(tag - min_) >= dense_.size()) return insert_sparse(tag, value);
      auto& slot = dense_[static_cast<std::size_t>(tag - min_)];
      if (slot >= 0) return false;
      slot = value;
      return true;
    }
    return insert_sparse(tag, value);
  }
  [[nodiscard]] std::int64_t find(std::int64_t tag) const {
    if (use_dense_ && tag >= min_ && static_cast<std::uint64_t>(tag - min_) < dense_.size())
      return dense_[static_cast<std::size_t>(tag - min_)];
    auto it = sparse_.find(tag);
    return it == sparse_.end() ? -1 : it->second;
  }
  // Visits (tag, value) in ascending tag order.
  template <class F>
  void in_order(F f) const {
    if (sparse_.empty()) {
      for (std::size_t i = 0; i < dense_.size(); ++i)
        if (dense_[i] >= 0) f(min_ + static_cast<std::int64_t>(i), dense_[i]);
      return;
    }
    std::vector<std::pair<std::int64_t, std::int64_t>> all(sparse_.begin(), sparse_.end());
    for (std::size_t i = 0; i < dense_.size(); ++i)
      if (dense_[i] >= 0) all.emplace_back(min_ + static_cast<std::int64_t>(i), dense_[i]);
    std::sort(all.begin(), all.end());
    for (auto [t, v] : all) f(t, v);
  }
  void set(std::int64_t tag, std::int64_t value) {
    if (use_dense_ && tag >= min_ && static_cast<std::uint64_t>(tag - min_) < dense_.size())
      dense_[static_cast<std::size_t>(tag - min_)] = value;
    else
      sparse_[tag] = value;
  }

 private:
  bool insert_sparse(std::int64_t tag, std::int64_t value) { return sparse_.emplace(tag, value).second; }
  std::vector<std::int64_t> dense_;
  std::unordered_map<std::int64_t, std::int64_t> sparse_;
  std::int64_t min_ = 0;
  bool use_dense_ = true;
};

std::string number_text(std::int64_t v) { return std::to_string(v); }

class MshParser {
 public:
  MshParser(std::string_view text, const std::filesystem::path& name, MshReadNotes* notes)
      : s_(name, text), text_(text), size_(text.size()), notes_(notes) {}

  VolumeMesh parse() {
    if (!next_content_line()) throw ParseError(s_.file(), 1, "expected $MeshFormat, found an empty file");
    header();
    while (next_content_line()) {
      const auto token = s_.next_token();
      if (token.empty() || token.front() != '$') s_.expected("a section ($Nodes, $Elements, ...)", token);
      const auto section = token.substr(1);
      if (!s_.at_end_of_line()) s_.expected("the end of the line after " + std::string(token), s_.next_token());
      if (section == "PhysicalNames")
        physical_names();
      else if (section == "Entities")
        binary_ ? entities_binary() : entities();
      else if (section == "PartitionedEntities")
        s_.fail("partitioned MSH files are not supported: expected $Entities, found $PartitionedEntities");
      else if (section == "Nodes")
        binary_ ? nodes_binary() : nodes();
      else if (section == "Elements")
        binary_ ? elements_binary() : elements();
      else if (section == "NodeData" || section == "ElementData")
        data(section == "NodeData");
      else if (section == "MeshFormat")
        s_.expected("one $MeshFormat section", token);
      else
        skip(section);
    }
    if (!have_nodes_) s_.fail("expected a $Nodes section, found the end of the file");
    if (!have_elements_) s_.fail("expected an $Elements section, found the end of the file");
    return assemble();
  }

 private:
  // ----------------------------------------------------------------------------------------- lines
  bool next_content_line() {
    while (s_.next_line())
      if (!s_.at_end_of_line()) return true;
    return false;
  }
  void need_line(std::string_view what) {
    if (!s_.next_line()) s_.fail("expected " + std::string(what) + ", found the end of the file");
  }
  void end_of_line(std::string_view after) {
    if (!s_.at_end_of_line()) s_.expected("the end of the line after " + std::string(after), s_.next_token());
  }
  void end_section(std::string_view section) {
    if (!next_content_line()) s_.fail("expected $End" + std::string(section) + ", found the end of the file");
    const auto token = s_.next_token();
    if (token != "$End" + std::string(section) || !s_.at_end_of_line())
      s_.expected("$End" + std::string(section), s_.line());
  }
  // The first line of $Nodes or $Elements: blocks, entries, smallest and largest tag.
  std::array<std::int64_t, 4> section_header(const std::string& entry) {
    need_line("the " + entry + " header: blocks " + entry + "s minTag maxTag");
    const auto blocks = count("the number of " + entry + " blocks");
    const auto total = count("the number of " + entry + "s");
    const auto min = s_.integer("the smallest " + entry + " tag");
    const auto max = s_.integer("the largest " + entry + " tag");
    end_of_line("the largest " + entry + " tag");
    return {blocks, total, min, max};
  }
  // A count that the rest of the file can hold (each entry takes at least two bytes).
  std::int64_t count(std::string_view what) {
    const auto token = s_.next_token();
    const auto v = to_integer(token);
    if (!v || *v < 0) s_.expected(what, token);
    if (static_cast<std::uint64_t>(*v) > size_ / 2)
      s_.expected(std::string(what) + " that a file of " + std::to_string(size_) + " bytes can hold", token);
    return *v;
  }
  std::int64_t tag(std::string_view what, std::int64_t max = kMaxTag) {
    const auto token = s_.next_token();
    const auto v = to_integer(token);
    if (!v || *v < 1 || *v > max) s_.expected(what, token);
    return *v;
  }
  int small(std::string_view what, std::int64_t lo, std::int64_t hi) {
    const auto token = s_.next_token();
    const auto v = to_integer(token);
    if (!v || *v < lo || *v > hi) s_.expected(what, token);
    return static_cast<int>(*v);
  }

  // -------------------------------------------------------------------------------------- sections
  void header() {
    const auto first = s_.next_token();
    if (first != "$MeshFormat") s_.expected("$MeshFormat (a Gmsh MSH file)", first);
    end_of_line("$MeshFormat");
    need_line("the MSH version line '4.1 0 8'");
    const auto version = s_.next_token();
    if (version != "4.1") s_.expected("MSH version 4.1", version);
    const auto type = s_.next_token();
    if (type != "0" && type != "1") s_.expected("file type 0 (ASCII) or 1 (binary)", type);
    binary_ = type == "1";
    const auto size = s_.next_token();
    if (size != "8") s_.expected("data size 8", size);
    end_of_line("the data size");
    if (binary_) {
      begin_binary();
      if (get<std::int32_t>("the binary integer 1") != 1)
        s_.fail("expected the binary integer 1 after the version line (a big-endian file is not supported)");
      end_binary();
    }
    end_section("MeshFormat");
  }

  // ---------------------------------------------------------------------------------- binary data
  void begin_binary() { at_ = s_.offset(); }
  void end_binary() { s_.resume_at(at_); }
  template <class T>
  T get(std::string_view what) {
    if (at_ > size_ || size_ - at_ < sizeof(T))
      s_.fail("expected " + std::string(what) + " at byte " + std::to_string(at_) + ", found the end of the file");
    T v;
    std::memcpy(&v, text_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  // A size_t count that the rest of the file can hold, `bytes` per entry at least.
  std::int64_t get_count(std::string_view what, std::size_t bytes = 4) {
    const auto v = get<std::uint64_t>(what);
    if (v > (size_ - std::min(at_, size_)) / bytes)
      s_.fail("expected " + std::string(what) + " that a file of " + std::to_string(size_) + " bytes can hold, found " +
              std::to_string(v) + " at byte " + std::to_string(at_ - 8));
    return static_cast<std::int64_t>(v);
  }
  std::int64_t get_tag(std::string_view what, std::int64_t max = kMaxTag) {
    const auto v = get<std::uint64_t>(what);
    if (v < 1 || v > static_cast<std::uint64_t>(max))
      s_.fail("expected " + std::string(what) + ", found " + std::to_string(v) + " at byte " + std::to_string(at_ - 8));
    return static_cast<std::int64_t>(v);
  }
  int get_small(std::string_view what, std::int64_t lo, std::int64_t hi) {
    const auto v = get<std::int32_t>(what);
    if (v < lo || v > hi)
      s_.fail("expected " + std::string(what) + ", found " + std::to_string(v) + " at byte " + std::to_string(at_ - 4));
    return v;
  }

  void entities_binary() {
    begin_binary();
    std::array<std::int64_t, 4> counts{};
    for (auto& c : counts) c = get_count("an entity count");
    for (int dim = 0; dim < 4; ++dim) {
      for (std::int64_t i = 0; i < counts[static_cast<std::size_t>(dim)]; ++i) {
        const auto t = get_small("an entity tag (a positive integer)", 1, kMaxSmallTag);
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) (void)get<double>("a bounding box coordinate");
        const auto physicals = get_count("the number of physical tags");
        std::int32_t first = 0;
        for (std::int64_t p = 0; p < physicals; ++p) {
          const auto v = get<std::int32_t>("a physical tag");
          if (v == 0 || v == std::numeric_limits<std::int32_t>::min()) s_.fail("expected a physical tag, found 0");
          if (p == 0) first = std::abs(v);
        }
        if (dim > 0) {
          const auto bounding = get_count("the number of bounding entities");
          for (std::int64_t b = 0; b < bounding; ++b) (void)get<std::int32_t>("a bounding entity tag");
        }
        entity_physical_[static_cast<std::size_t>(dim)][t] = first;
      }
    }
    end_binary();
    have_entities_ = true;
    end_section("Entities");
  }

  void nodes_binary() {
    if (have_nodes_) s_.fail("expected one $Nodes section, found a second one");
    begin_binary();
    const auto blocks = get_count("the number of node blocks");
    const auto total = get_count("the number of nodes", 32);
    const auto min = static_cast<std::int64_t>(get<std::uint64_t>("the smallest node tag"));
    const auto max = static_cast<std::int64_t>(get<std::uint64_t>("the largest node tag"));
    node_map_.reset(min, max, static_cast<std::size_t>(total));
    std::vector<double> xyz;
    xyz.reserve(static_cast<std::size_t>(total) * 3);
    std::vector<std::int64_t> tags;
    tags.reserve(static_cast<std::size_t>(total));
    for (std::int64_t b = 0; b < blocks; ++b) {
      const int dim = get_small("an entity dimension (0 to 3)", 0, 3);
      (void)get_small("an entity tag (a positive integer)", 1, kMaxSmallTag);
      const int parametric = get_small("0 or 1 (parametric)", 0, 1);
      const auto n = get_count("the number of nodes in the block", 32);
      if (static_cast<std::int64_t>(tags.size()) + n > total)
        s_.fail("expected at most " + number_text(total) + " nodes (the $Nodes header), found more");
      for (std::int64_t i = 0; i < n; ++i) {
        const auto t = get_tag("a node tag (a positive integer)");
        if (!node_map_.insert(t, static_cast<std::int64_t>(tags.size())))
          s_.fail("node tag " + number_text(t) + " is defined twice");
        tags.push_back(t);
      }
      const int extra = parametric ? dim : 0;
      for (std::int64_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
          const auto v = get<double>("a node coordinate");
          if (!std::isfinite(v)) s_.fail("expected a finite coordinate at byte " + std::to_string(at_ - 8));
          xyz.push_back(v);
        }
        for (int k = 0; k < extra; ++k) (void)get<double>("a parametric coordinate");
      }
    }
    if (static_cast<std::int64_t>(tags.size()) != total)
      s_.fail("expected " + number_text(total) + " nodes (the $Nodes header), found " + std::to_string(tags.size()));
    end_binary();
    end_section("Nodes");
    store_nodes(tags, xyz);
  }

  void elements_binary() {
    if (have_elements_) s_.fail("expected one $Elements section, found a second one");
    if (!have_nodes_) s_.fail("expected $Nodes before $Elements");
    begin_binary();
    const auto blocks = get_count("the number of element blocks");
    const auto total = get_count("the number of elements", 24);
    const auto min = static_cast<std::int64_t>(get<std::uint64_t>("the smallest element tag"));
    const auto max = static_cast<std::int64_t>(get<std::uint64_t>("the largest element tag"));
    TagMap seen;
    seen.reset(min, max, static_cast<std::size_t>(total));
    volumes_.reserve(static_cast<std::size_t>(total));
    std::int64_t read = 0;
    for (std::int64_t b = 0; b < blocks; ++b) {
      const int dim = get_small("an entity dimension (0 to 3)", 0, 3);
      const auto entity = get_small("an entity tag (a positive integer)", 1, kMaxSmallTag);
      const auto type = get<std::int32_t>("an element type");
      const int nodes = block_nodes(dim, type, std::to_string(type));
      const auto n = get_count("the number of elements in the block", 8 * static_cast<std::size_t>(nodes + 1));
      if (read + n > total)
        s_.fail("expected at most " + number_text(total) + " elements (the $Elements header), found more");
      read += n;
      const std::int32_t physical = physical_of(dim, entity);
      auto* list = dim < 2 ? nullptr : dim == 3 ? &volumes_ : &faces_;
      if (dim < 2) (dim == 0 ? skipped_points_ : skipped_lines_) += static_cast<std::size_t>(n);
      const auto cell = dim == 3 ? msh::cell_type(type) : std::nullopt;
      std::array<std::int64_t, 8> node{};
      for (std::int64_t i = 0; i < n; ++i) {
        const auto t = get_tag("an element tag (a positive integer)");
        if (!seen.insert(t, 0)) s_.fail("element tag " + number_text(t) + " is defined twice");
        for (int k = 0; k < nodes; ++k)
          node[static_cast<std::size_t>(k)] =
              node_index(t, static_cast<std::int64_t>(get<std::uint64_t>("a node tag")));
        add_element(t, node, nodes, list, cell);
        if (!list) continue;
        list->type.push_back(cell ? static_cast<std::uint8_t>(*cell) : static_cast<std::uint8_t>(nodes));
        list->physical.push_back(physical);
      }
    }
    if (read != total)
      s_.fail("expected " + number_text(total) + " elements (the $Elements header), found " + number_text(read));
    end_binary();
    end_section("Elements");
    have_elements_ = true;
  }

  void physical_names() {
    need_line("the number of physical names");
    const auto n = count("the number of physical names");
    end_of_line("the number of physical names");
    for (std::int64_t i = 0; i < n; ++i) {
      need_line("a physical name: dimension tag \"name\"");
      const int dim = small("a physical dimension (0 to 3)", 0, 3);
      const auto t = tag("a physical tag (a positive integer)", kMaxSmallTag);
      const auto rest = s_.rest();
      if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"') s_.expected("a quoted name", rest);
      names_[{dim, static_cast<std::int32_t>(t)}] = std::string(rest.substr(1, rest.size() - 2));
    }
    end_section("PhysicalNames");
  }

  void entities() {
    need_line("the entity counts: points curves surfaces volumes");
    std::array<std::int64_t, 4> counts{};
    for (auto& c : counts) c = count("an entity count");
    end_of_line("the entity counts");
    for (int dim = 0; dim < 4; ++dim) {
      for (std::int64_t i = 0; i < counts[static_cast<std::size_t>(dim)]; ++i) {
        need_line("an entity line");
        const auto t = tag("an entity tag (a positive integer)", kMaxSmallTag);
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) s_.real(dim == 0 ? "a coordinate" : "a bounding box coordinate");
        const auto physicals = count("the number of physical tags");
        std::int32_t first = 0;
        for (std::int64_t p = 0; p < physicals; ++p) {
          const auto token = s_.next_token();
          const auto v = to_integer(token);
          if (!v || *v == 0 || std::abs(*v) > kMaxSmallTag) s_.expected("a physical tag", token);
          if (p == 0) first = static_cast<std::int32_t>(std::abs(*v));
        }
        if (dim > 0) {
          const auto bounding = count("the number of bounding entities");
          for (std::int64_t b = 0; b < bounding; ++b) {
            const auto token = s_.next_token();
            if (!to_integer(token)) s_.expected("a bounding entity tag", token);
          }
        }
        end_of_line("the entity");
        entity_physical_[static_cast<std::size_t>(dim)][static_cast<std::int32_t>(t)] = first;
      }
    }
    have_entities_ = true;
    end_section("Entities");
  }

  void nodes() {
    if (have_nodes_) s_.fail("expected one $Nodes section, found a second one");
    const auto [blocks, total, min, max] = section_header("node");
    node_map_.reset(min, max, static_cast<std::size_t>(total));
    std::vector<double> xyz;
    // A node takes at least 8 bytes (tag line and coordinates line): never trust the header further.
    const auto expected = std::min<std::size_t>(static_cast<std::size_t>(total), size_ / 8);
    xyz.reserve(expected * 3);
    std::vector<std::int64_t> tags;
    tags.reserve(expected);
    for (std::int64_t b = 0; b < blocks; ++b) {
      need_line("a node block header: entityDim entityTag parametric nodes");
      const int dim = small("an entity dimension (0 to 3)", 0, 3);
      (void)tag("an entity tag (a positive integer)", kMaxSmallTag);
      const int parametric = small("0 or 1 (parametric)", 0, 1);
      const auto n = count("the number of nodes in the block");
      end_of_line("the number of nodes in the block");
      if (static_cast<std::int64_t>(tags.size()) + n > total)
        s_.fail("expected at most " + number_text(total) + " nodes (the $Nodes header), found more");
      const auto first = tags.size();
      for (std::int64_t i = 0; i < n; ++i) {
        need_line("a node tag");
        const auto t = tag("a node tag (a positive integer)");
        end_of_line("the node tag");
        if (!node_map_.insert(t, static_cast<std::int64_t>(tags.size())))
          s_.fail("node tag " + number_text(t) + " is defined twice");
        tags.push_back(t);
      }
      const int extra = parametric ? dim : 0;
      for (std::int64_t i = 0; i < n; ++i) {
        need_line("node coordinates x y z");
        for (int k = 0; k < 3; ++k) xyz.push_back(s_.finite("a finite coordinate"));
        for (int k = 0; k < extra; ++k) s_.real("a parametric coordinate");
        if (!s_.at_end_of_line())  // the message only when needed: this runs once per node
          end_of_line("the coordinates of node " + number_text(tags[first + static_cast<std::size_t>(i)]));
      }
    }
    if (static_cast<std::int64_t>(tags.size()) != total)
      s_.fail("expected " + number_text(total) + " nodes (the $Nodes header), found " + std::to_string(tags.size()));
    end_section("Nodes");
    store_nodes(tags, xyz);
  }

  // Points in ascending tag order: the map then gives a tag's point index. Usually the file is
  // already in that order and the map already right.
  void store_nodes(const std::vector<std::int64_t>& tags, std::vector<double>& xyz) {
    have_nodes_ = true;
    if (tags.size() > static_cast<std::size_t>(std::numeric_limits<MeshIndex>::max()))
      s_.fail("expected at most 2^31 - 1 nodes, found " + std::to_string(tags.size()));
    if (std::is_sorted(tags.begin(), tags.end())) {
      points_ = std::move(xyz);
      return;
    }
    points_.resize(xyz.size());
    std::int64_t next = 0;
    node_map_.in_order([&](std::int64_t t, std::int64_t file_index) {
      std::copy_n(&xyz[static_cast<std::size_t>(file_index) * 3], 3, &points_[static_cast<std::size_t>(next) * 3]);
      node_map_.set(t, next++);
    });
  }

  void elements() {
    if (have_elements_) s_.fail("expected one $Elements section, found a second one");
    if (!have_nodes_) s_.fail("expected $Nodes before $Elements");
    const auto [blocks, total, min, max] = section_header("element");
    TagMap seen;
    seen.reset(min, max, static_cast<std::size_t>(total));
    // A volume element line takes at least 10 bytes: never reserve for more than the file can hold.
    const auto expected = std::min<std::size_t>(static_cast<std::size_t>(total), size_ / 10);
    volumes_.reserve(expected);
    // Capacity only: pages that stay unused cost nothing. A node tag takes at least two bytes.
    volumes_.nodes.reserve(std::min<std::size_t>(static_cast<std::size_t>(total) * 8, size_ / 2));
    std::int64_t read = 0;
    for (std::int64_t b = 0; b < blocks; ++b) {
      need_line("an element block header: entityDim entityTag elementType elements");
      const int dim = small("an entity dimension (0 to 3)", 0, 3);
      const auto entity = tag("an entity tag (a positive integer)", kMaxSmallTag);
      const auto type_token = s_.next_token();
      const auto type = to_integer(type_token);
      if (!type) s_.expected("an element type", type_token);
      const int nodes = block_nodes(dim, *type, type_token);
      const auto n = count("the number of elements in the block");
      end_of_line("the number of elements in the block");
      if (read + n > total)
        s_.fail("expected at most " + number_text(total) + " elements (the $Elements header), found more");
      read += n;
      const std::int32_t physical = physical_of(dim, static_cast<std::int32_t>(entity));
      if (dim < 2) {
        (dim == 0 ? skipped_points_ : skipped_lines_) += static_cast<std::size_t>(n);
        for (std::int64_t i = 0; i < n; ++i) element_line(seen, nodes, nullptr, {});
        continue;
      }
      auto& list = dim == 3 ? volumes_ : faces_;
      const auto cell = dim == 3 ? msh::cell_type(static_cast<int>(*type)) : std::nullopt;
      for (std::int64_t i = 0; i < n; ++i) {
        element_line(seen, nodes, &list, cell);
        list.type.push_back(cell ? static_cast<std::uint8_t>(*cell) : static_cast<std::uint8_t>(nodes));
        list.physical.push_back(physical);
      }
    }
    if (read != total)
      s_.fail("expected " + number_text(total) + " elements (the $Elements header), found " + number_text(read));
    end_section("Elements");
    have_elements_ = true;
  }

  // The node count of a block's element type, which must be linear and of the block's dimension.
  int block_nodes(int dim, std::int64_t type, std::string_view type_token) {
    const int nodes = msh::node_count(static_cast<int>(std::clamp<std::int64_t>(type, 0, 1000)));
    if (nodes == 0)
      s_.expected(
          "a linear element type (2 triangle, 3 quadrangle, 4 tetrahedron, 5 hexahedron, 6 prism, 7 "
          "pyramid), not the " +
              std::string(msh::type_name(static_cast<int>(std::clamp<std::int64_t>(type, 0, 1000)))),
          type_token);
    const int type_dim = type == msh::kPoint ? 0 : type == msh::kLine ? 1 : type <= msh::kQuadrangle ? 2 : 3;
    if (type_dim != dim)
      s_.fail("expected elements of dimension " + std::to_string(dim) + " in this block, found the " +
              std::string(msh::type_name(static_cast<int>(type))));
    return nodes;
  }

  // The point index of node `tag`, which element `t` names.
  std::int64_t node_index(std::int64_t t, std::int64_t tag) {
    const auto index = node_map_.find(tag);
    if (index < 0)
      s_.fail("element " + number_text(t) + " names node " + number_text(tag) + ", which $Nodes does not define");
    return index;
  }

  // Element `t` with the point indices `node` (file order) into `list`, in VTK order.
  static void add_element(std::int64_t t, const std::array<std::int64_t, 8>& node, int nodes, ElementList* list,
                          std::optional<CellType> cell) {
    if (!list) return;
    list->tag.push_back(t);
    for (int i = 0; i < nodes; ++i)
      list->nodes.push_back(static_cast<MeshIndex>(node[static_cast<std::size_t>(cell ? msh::vtk_node(*cell, i) : i)]));
    list->offsets.push_back(static_cast<MeshIndex>(list->nodes.size()));
  }

  void element_line(TagMap& seen, int nodes, ElementList* list, std::optional<CellType> cell) {
    need_line("an element: tag and its nodes");
    const auto t = tag("an element tag (a positive integer)");
    if (!seen.insert(t, 0)) s_.fail("element tag " + number_text(t) + " is defined twice");
    std::array<std::int64_t, 8> node{};
    for (int i = 0; i < nodes; ++i) {
      const auto token = s_.next_token();
      const auto v = to_integer(token);
      if (!v) s_.expected("a node tag (" + std::to_string(nodes) + " per element)", token);
      node[static_cast<std::size_t>(i)] = node_index(t, *v);
    }
    if (!s_.at_end_of_line()) end_of_line("the " + std::to_string(nodes) + " nodes of element " + number_text(t));
    add_element(t, node, nodes, list, cell);
  }

  std::int32_t physical_of(int dim, std::int32_t entity) {
    auto& map = entity_physical_[static_cast<std::size_t>(dim)];
    auto it = map.find(entity);
    if (it != map.end()) return it->second;
    if (have_entities_)
      s_.fail("expected an entity that $Entities defines, found " +
              std::string(dim == 3   ? "volume"
                          : dim == 2 ? "surface"
                                     : "curve") +
              " entity " + std::to_string(entity));
    return 0;
  }

  void data(bool node_data) {
    const std::string section = node_data ? "NodeData" : "ElementData";
    if (node_data ? !have_nodes_ : !have_elements_)
      s_.fail("expected " + std::string(node_data ? "$Nodes" : "$Elements") + " before $" + section);
    need_line("the number of string tags");
    const auto strings = count("the number of string tags");
    end_of_line("the number of string tags");
    std::string name;
    for (std::int64_t i = 0; i < strings; ++i) {
      need_line("a quoted string tag");
      const auto rest = s_.rest();
      if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"') s_.expected("a quoted string tag", rest);
      if (i == 0) name = std::string(rest.substr(1, rest.size() - 2));
    }
    need_line("the number of real tags");
    const auto reals = count("the number of real tags");
    end_of_line("the number of real tags");
    for (std::int64_t i = 0; i < reals; ++i) {
      need_line("a real tag");
      s_.real("a real tag");
      end_of_line("the real tag");
    }
    need_line("the number of integer tags");
    const auto ints = count("the number of integer tags");
    end_of_line("the number of integer tags");
    if (ints < 3)
      s_.fail("expected at least 3 integer tags (time step, components, entries), found " + number_text(ints));
    std::array<std::int64_t, 3> values{};
    for (std::int64_t i = 0; i < ints; ++i) {
      need_line("an integer tag");
      const auto v = s_.integer("an integer tag");
      end_of_line("the integer tag");
      if (i < 3) values[static_cast<std::size_t>(i)] = v;
    }
    const auto components = values[1], entries = values[2];
    if (components < 1 || components > 9) s_.fail("expected 1 to 9 components, found " + number_text(components));
    if (entries < 0 || static_cast<std::uint64_t>(entries) > size_ / 2)
      s_.fail("expected a number of entries that the file can hold, found " + number_text(entries));
    auto& arrays = node_data ? node_arrays_ : cell_arrays_;
    const bool duplicate =
        name.empty() || std::any_of(arrays.begin(), arrays.end(), [&](const auto& a) { return a.name == name; });
    DataArray array{name, static_cast<int>(components), {}, {}};
    if (binary_) {  // int tag, then the values
      begin_binary();
      for (std::int64_t i = 0; i < entries; ++i) {
        const auto t = get_small(node_data ? "a node tag (a positive integer)" : "an element tag (a positive integer)",
                                 1, kMaxSmallTag);
        if (node_data && node_map_.find(t) < 0)
          s_.fail("expected a node tag that $Nodes defines, found " + number_text(t));
        array.tags.push_back(t);
        for (std::int64_t k = 0; k < components; ++k) array.values.push_back(get<double>("a value"));
      }
      end_binary();
    }
    for (std::int64_t i = 0; i < (binary_ ? 0 : entries); ++i) {
      need_line("a data entry: tag and values");
      const auto t = tag(node_data ? "a node tag (a positive integer)" : "an element tag (a positive integer)");
      if (node_data && node_map_.find(t) < 0)
        s_.fail("expected a node tag that $Nodes defines, found " + number_text(t));
      array.tags.push_back(t);
      for (std::int64_t k = 0; k < components; ++k) array.values.push_back(s_.real("a value"));
      if (!s_.at_end_of_line()) end_of_line("the " + number_text(components) + " values");
    }
    end_section(section);
    if (duplicate) {
      note("$" + section + " '" + name + "' " + (name.empty() ? "has no name" : "appears again (another time step)") +
           ": ignored");
      return;
    }
    arrays.push_back(std::move(array));
  }

  void skip(std::string_view section) {
    const std::string end = "$End" + std::string(section);
    while (s_.next_line())
      if (s_.rest() == end) {
        note("section $" + std::string(section) + " ignored");
        return;
      }
    s_.fail("expected " + end + ", found the end of the file");
  }

  void note(std::string message) {
    if (notes_) notes_->messages.push_back(std::move(message));
  }

  // ------------------------------------------------------------------------------------- assembly
  // Indices of the list's elements in ascending tag order.
  static bool is_identity(const std::vector<std::size_t>& order) {
    for (std::size_t i = 0; i < order.size(); ++i)
      if (order[i] != i) return false;
    return true;
  }

  static std::vector<std::size_t> by_tag(const ElementList& list) {
    std::vector<std::size_t> order(list.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (std::is_sorted(list.tag.begin(), list.tag.end())) return order;
    // Tags are unique (checked while reading); when they are nearly contiguous, place them directly.
    const auto [lo, hi] = std::minmax_element(list.tag.begin(), list.tag.end());
    const auto range = static_cast<std::uint64_t>(*hi - *lo) + 1;
    if (range <= 2 * static_cast<std::uint64_t>(list.size()) + 1024) {
      std::vector<std::int64_t> slot(range, -1);
      for (std::size_t i = 0; i < list.size(); ++i)
        slot[static_cast<std::size_t>(list.tag[i] - *lo)] = static_cast<std::int64_t>(i);
      order.clear();
      for (auto i : slot)
        if (i >= 0) order.push_back(static_cast<std::size_t>(i));
      return order;
    }
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return list.tag[a] < list.tag[b]; });
    return order;
  }

  VolumeMesh assemble() {
    VolumeMesh mesh;
    mesh.points = std::move(points_);

    const auto cells = by_tag(volumes_);
    if (is_identity(cells)) {  // the usual case (write_msh's files): no copy
      mesh.cell_types = std::move(volumes_.type);
      mesh.offsets = std::move(volumes_.offsets);
      mesh.connectivity = std::move(volumes_.nodes);
    } else {
      mesh.cell_types.reserve(cells.size());
      mesh.offsets.reserve(cells.size() + 1);
      mesh.connectivity.reserve(volumes_.nodes.size());
      for (auto c : cells) {
        mesh.cell_types.push_back(volumes_.type[c]);
        mesh.connectivity.insert(mesh.connectivity.end(), volumes_.nodes.begin() + volumes_.offsets[c],
                                 volumes_.nodes.begin() + volumes_.offsets[c + 1]);
        mesh.offsets.push_back(static_cast<MeshIndex>(mesh.connectivity.size()));
      }
    }
    volume_groups(mesh, cells);

    const auto faces = by_tag(faces_);
    std::set<std::int32_t> surface_groups;
    for (const auto& [key, name] : names_)
      if (key.first == 2) surface_groups.insert(key.second);
    for (auto p : faces_.physical)
      if (p > 0) surface_groups.insert(p);
    std::map<std::int32_t, std::int32_t> group_index;
    for (auto p : surface_groups) {
      auto it = names_.find({2, p});
      if (it != names_.end() && it->second == kUntaggedFaces) {
        group_index[p] = -1;
        continue;
      }
      group_index[p] = static_cast<std::int32_t>(mesh.face_tag_names.size());
      mesh.face_tag_names.push_back(it != names_.end() ? it->second : "physical_" + std::to_string(p));
    }
    for (auto f : faces) {
      mesh.face_connectivity.insert(mesh.face_connectivity.end(), faces_.nodes.begin() + faces_.offsets[f],
                                    faces_.nodes.begin() + faces_.offsets[f + 1]);
      mesh.face_offsets.push_back(static_cast<MeshIndex>(mesh.face_connectivity.size()));
      mesh.face_tag.push_back(faces_.physical[f] > 0 ? group_index[faces_.physical[f]] : -1);
    }

    for (auto& a : node_arrays_) {
      NamedArray out{a.name, a.components,
                     std::vector<double>(mesh.point_count() * static_cast<std::size_t>(a.components),
                                         std::numeric_limits<double>::quiet_NaN())};
      for (std::size_t i = 0; i < a.tags.size(); ++i)
        std::copy_n(
            &a.values[i * static_cast<std::size_t>(a.components)], a.components,
            &out.values[static_cast<std::size_t>(node_map_.find(a.tags[i])) * static_cast<std::size_t>(a.components)]);
      mesh.point_data.push_back(std::move(out));
    }
    if (!cell_arrays_.empty()) {
      TagMap cell_of;
      cell_of.reset(cells.empty() ? 0 : volumes_.tag[cells.front()], cells.empty() ? 0 : volumes_.tag[cells.back()],
                    cells.size());
      for (std::size_t i = 0; i < cells.size(); ++i)
        cell_of.insert(volumes_.tag[cells[i]], static_cast<std::int64_t>(i));
      for (auto& a : cell_arrays_) {
        NamedArray out{a.name, a.components,
                       std::vector<double>(cells.size() * static_cast<std::size_t>(a.components),
                                           std::numeric_limits<double>::quiet_NaN())};
        std::size_t ignored = 0;
        for (std::size_t i = 0; i < a.tags.size(); ++i) {
          const auto c = cell_of.find(a.tags[i]);
          if (c < 0) {  // a face element: write_msh pads those with NaN
            const auto* v = &a.values[i * static_cast<std::size_t>(a.components)];
            if (std::any_of(v, v + a.components, [](double x) { return !std::isnan(x); })) ++ignored;
            continue;
          }
          std::copy_n(&a.values[i * static_cast<std::size_t>(a.components)], a.components,
                      &out.values[static_cast<std::size_t>(c) * static_cast<std::size_t>(a.components)]);
        }
        if (ignored > 0)
          note("$ElementData '" + a.name + "': " + std::to_string(ignored) +
               " values on elements that are not volume cells ignored");
        if (a.name == "layer" || a.name == "physical") {
          note("$ElementData '" + a.name + "' ignored: the name is taken by the volume physical groups");
          continue;
        }
        mesh.cell_data.push_back(std::move(out));
      }
    }
    if (notes_) {
      notes_->skipped_points = skipped_points_;
      notes_->skipped_lines = skipped_lines_;
    }
    return mesh;
  }

  // Groups named layer_<number> give `layer`; any other volume groups the cell array `physical`.
  void volume_groups(VolumeMesh& mesh, const std::vector<std::size_t>& cells) {
    std::set<std::int32_t> used(volumes_.physical.begin(), volumes_.physical.end());
    if (used.empty()) return;
    std::map<std::int32_t, double> layer_of;
    bool layers = true;
    for (auto p : used) {
      auto it = names_.find({3, p});
      if (p == 0 || it == names_.end() || !it->second.starts_with("layer_")) {
        layers = false;
        break;
      }
      const auto v = to_real(std::string_view(it->second).substr(6));
      if (!v || !std::isfinite(*v)) {
        layers = false;
        break;
      }
      layer_of[p] = *v;
    }
    if (!layers && used.size() == 1 && *used.begin() > 0) {
      auto it = names_.find({3, *used.begin()});
      if (it != names_.end() && it->second == "volume") return;  // what write_msh gives a mesh without layers
    }
    NamedArray array{layers ? "layer" : "physical", 1, {}};
    array.values.reserve(cells.size());
    for (auto c : cells) {
      const auto p = volumes_.physical[c];
      array.values.push_back(layers ? layer_of[p] : static_cast<double>(p));
    }
    mesh.cell_data.push_back(std::move(array));
  }

  TextScanner s_;
  std::string_view text_;
  std::size_t size_;
  std::size_t at_ = 0;  // the next binary byte
  bool binary_ = false;
  MshReadNotes* notes_;
  std::map<std::pair<int, std::int32_t>, std::string> names_;
  std::array<std::unordered_map<std::int32_t, std::int32_t>, 4> entity_physical_;
  bool have_entities_ = false, have_nodes_ = false, have_elements_ = false;
  TagMap node_map_;
  std::vector<double> points_;
  ElementList volumes_, faces_;
  std::vector<DataArray> node_arrays_, cell_arrays_;
  std::size_t skipped_points_ = 0, skipped_lines_ = 0;
};

}  // namespace

VolumeMesh parse_msh(std::string_view text, const std::filesystem::path& name, MshReadNotes* notes) {
  return MshParser(text, name, notes).parse();
}

VolumeMesh read_msh(const std::filesystem::path& path, MshReadNotes* notes) {
  const MappedFile file(path);
  return parse_msh(file.text(), path, notes);
}

Identification identify_msh(const std::filesystem::path& path, std::string_view head) {
  if (head.starts_with("\xEF\xBB\xBF")) head.remove_prefix(3);
  const auto start = head.find_first_not_of(" \t\r\n");
  if (start != std::string_view::npos && head.substr(start).starts_with("$MeshFormat")) return Identification::yes;
  const auto ext = lower_extension(path);
  return ext == ".msh" ? Identification::unknown : Identification::no;
}

}  // namespace basinmesh
