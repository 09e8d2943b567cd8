#include "tetgen_files.hpp"

namespace basinmesh::tetgen {

std::string one_line(std::string_view name) {
  std::string s(name);
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

void write_array_names(TextOutput& out, std::string_view prefix, const std::vector<NamedArray>& arrays) {
  for (const auto& a : arrays) out.text(prefix).integer(a.components).put(' ').text(one_line(a.name)).put('\n');
}

namespace {

std::int64_t column_count(const std::vector<NamedArray>& attributes) {
  std::int64_t columns = 0;
  for (const auto& a : attributes) columns += a.components;
  return columns;
}

// `count` lines "<i> <fields> <attribute values>", i from 1: line i is of entry `entry(i)`, whose own fields
// `fields(e)` writes, each after a blank.
template <class Entry, class Fields>
void write_numbered(TextOutput& out, std::size_t count, const Entry& entry, const Fields& fields,
                    const std::vector<NamedArray>& attributes) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t e = entry(i);
    out.integer(static_cast<std::int64_t>(i + 1));
    fields(e);
    for (const auto& a : attributes) {
      const auto k = static_cast<std::size_t>(a.components);
      for (std::size_t c = 0; c < k; ++c) out.put(' ').real(a.values[e * k + c]);
    }
    out.put('\n');
  }
}

}  // namespace

void write_node_list(TextOutput& out, const std::vector<double>& coordinates, int dimension,
                     const std::vector<std::int64_t>* ids, const std::vector<NamedArray>& attributes) {
  const auto d = static_cast<std::size_t>(dimension);
  const auto count = ids ? ids->size() : coordinates.size() / d;
  out.integer(static_cast<std::int64_t>(count)).put(' ').integer(dimension).put(' ');
  out.integer(column_count(attributes)).text(" 0\n");
  write_numbered(
      out, count, [&](std::size_t i) { return ids ? static_cast<std::size_t>((*ids)[i]) : i; },
      [&](std::size_t p) {
        for (std::size_t k = 0; k < d; ++k) out.put(' ').real(coordinates[d * p + k]);
      },
      attributes);
}

void write_element_list(TextOutput& out, const std::vector<std::int32_t>& connectivity, int corners,
                        const std::vector<std::size_t>* ids, const std::vector<std::int32_t>* offsets,
                        const std::vector<NamedArray>& attributes) {
  const auto per = static_cast<std::size_t>(corners);
  const auto count = ids ? ids->size() : connectivity.size() / per;
  out.integer(static_cast<std::int64_t>(count)).put(' ').integer(corners).put(' ');
  out.integer(column_count(attributes)).put('\n');
  write_numbered(
      out, count, [&](std::size_t i) { return ids ? (*ids)[i] : i; },
      [&](std::size_t e) {
        const auto* n = &connectivity[offsets ? static_cast<std::size_t>((*offsets)[e]) : per * e];
        for (std::size_t k = 0; k < per; ++k) out.put(' ').integer(n[k] + 1);
      },
      attributes);
}

std::vector<NamedArray> named_columns(const std::vector<std::string_view>& comments, std::string_view prefix,
                                      std::int64_t columns, std::size_t count) {
  std::vector<NamedArray> arrays;
  std::int64_t named = 0;
  for (auto line : comments) {
    if (!line.starts_with(prefix)) continue;
    line.remove_prefix(prefix.size());
    const auto space = line.find(' ');
    const auto k = to_integer(line.substr(0, space));
    if (!k || *k < 1 || *k > 9 || space == std::string_view::npos) continue;
    arrays.push_back({std::string(line.substr(space + 1)), static_cast<int>(*k), {}});
    named += *k;
  }
  if (named != columns) {  // not ours, or edited: one scalar array per column
    arrays.clear();
    for (std::int64_t i = 0; i < columns; ++i) arrays.push_back({"attribute_" + std::to_string(i + 1), 1, {}});
  }
  for (auto& a : arrays) a.values.reserve(count * static_cast<std::size_t>(a.components));
  return arrays;
}

void read_columns(DataLines& in, std::vector<NamedArray>& arrays) {
  for (auto& a : arrays)
    for (int k = 0; k < a.components; ++k) a.values.push_back(in.real("an attribute value"));
}

}  // namespace basinmesh::tetgen
