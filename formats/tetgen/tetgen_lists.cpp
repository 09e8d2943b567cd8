#include "tetgen_lists.hpp"

#include "tetgen_files.hpp"

#include <string>

namespace basinmesh::tetgen {

NodeList read_node_list(DataLines& in, int dimension, const NodeWords& words) {
  in.need(std::string(words.header) + ": " + std::string(words.fields));
  const auto count = in.count(words.count);
  const auto dim = in.integer_or("the dimension", dimension);
  if (dim != dimension) in.fail("expected dimension " + std::to_string(dimension) + ", found " + std::to_string(dim));
  const auto attributes = in.integer_or("the number of attributes", 0);
  if (attributes < 0 || attributes > 1000)
    in.fail("expected 0 to 1000 attributes, found " + std::to_string(attributes));
  const auto markers = in.integer_or("the number of boundary markers (0 or 1)", 0);
  if (markers != 0 && markers != 1) in.fail("expected 0 or 1 boundary markers, found " + std::to_string(markers));
  in.end(words.header);
  // The shortest node line is "1 0 0\n" in 2D, "1 0 0 0\n" in 3D.
  const auto room = in.reserve(count, 2 * static_cast<std::size_t>(dimension + 1));
  NodeList nodes;
  nodes.coordinates.reserve(room * static_cast<std::size_t>(dimension));
  auto arrays = named_columns(in.comments(), kPointArray, attributes, room);
  NamedArray marker{"boundary_marker", 1, {}};
  const std::string index_word = std::string(words.one) + " index";
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry(words.one, i, count);
    const auto t = in.token();
    const auto index = to_integer(t);
    if (i == 0) {
      if (!index) in.expected("a " + index_word, t);
      nodes.first_index = *index;
    } else if (!index || *index != nodes.first_index + i) {
      in.expected(index_word + " " + std::to_string(nodes.first_index + i), t);
    }
    for (int k = 0; k < dimension; ++k) nodes.coordinates.push_back(in.finite("a finite coordinate"));
    read_columns(in, arrays);
    if (markers) marker.values.push_back(static_cast<double>(in.integer("a boundary marker")));
    if (!in.at_end()) in.end(std::string(words.one) + " " + std::to_string(*index));
  }
  nodes.point_data = std::move(arrays);
  if (markers) nodes.point_data.push_back(std::move(marker));
  return nodes;
}

std::int32_t node_index(DataLines& in, const NodeNumbers& nodes, std::string_view entry, std::int64_t number) {
  const auto t = in.token();
  const auto v = to_integer(t);
  const auto& w = *nodes.words;
  if (!v) in.expected("a " + std::string(w.one) + " index", t);
  if (*v < nodes.first || *v - nodes.first >= nodes.count)
    in.fail(std::string(entry) + " " + std::to_string(number) + " names " + std::string(w.one) + " " +
            std::to_string(*v) + ", but " + std::string(w.file) + " numbers its " + std::to_string(nodes.count) + " " +
            std::string(w.many) + " from " + std::to_string(nodes.first) + " to " +
            std::to_string(nodes.first + nodes.count - 1));
  return static_cast<std::int32_t>(*v - nodes.first);
}

ElementList read_element_list(DataLines& in, int corners, int second_order, const ElementWords& words,
                              const NodeNumbers& nodes) {
  const std::string one(words.one), many(words.many);
  in.need(std::string(words.header) + ": " + std::string(words.fields));
  const auto count = in.count("the number of " + many);
  const auto per = in.integer_or("the number of nodes per " + one, corners);
  const auto expected_per = "expected " + std::to_string(corners) + " nodes per " + one + ", found ";
  if (per == second_order)
    in.fail(expected_per + std::to_string(per) + " (second-order " + many + " are not supported)");
  if (per != corners) in.fail(expected_per + std::to_string(per));
  const auto attributes = in.integer_or("the number of attributes", 0);
  if (attributes < 0 || attributes > 1000)
    in.fail("expected 0 to 1000 attributes, found " + std::to_string(attributes));
  in.end(words.header);
  // The shortest element line is "1 1 2 3\n" for a triangle, "1 1 2 3 4\n" for a tetrahedron.
  const auto room = in.reserve(count, 2 * static_cast<std::size_t>(corners + 1));
  ElementList elements;
  elements.connectivity.reserve(room * static_cast<std::size_t>(corners));
  elements.cell_data = named_columns(in.comments(), kCellArray, attributes, room);
  const std::string index_word = "a " + one + " index";
  for (std::int64_t i = 0; i < count; ++i) {
    in.need_entry(one, i, count);
    const auto index = in.integer(index_word);
    for (int k = 0; k < corners; ++k) elements.connectivity.push_back(node_index(in, nodes, one, index));
    read_columns(in, elements.cell_data);
    if (!in.at_end()) in.end(one + " " + std::to_string(index));
  }
  return elements;
}

}  // namespace basinmesh::tetgen
