#pragma once
// The node and element lists of TetGen's files and of Triangle's, their 2D
// sibling (formats/triangle), read: a header line of counts, then one numbered
// line per entry. Only the dimension, the nodes per element and the words of
// the messages differ, so both readers call these with their own.
#include "data_lines.hpp"

#include <basinmesh/data/geometry.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

namespace basinmesh::tetgen {

// How a file's messages name its nodes.
struct NodeWords {
  std::string_view header;  // "the .node header"
  std::string_view fields;  // "points dimension attributes markers"
  std::string_view count;   // "the number of points"
  std::string_view one;     // "node": "node 4 of 8", "node index 4", "names node 9"
  std::string_view many;    // "nodes": "numbers its 8 nodes from 1 to 8"
  std::string_view file;    // "the .node file", the file that lists them
};

struct NodeList {
  std::vector<double> coordinates;     // `dimension` values per node
  std::int64_t first_index = 1;        // the first node's number; the others follow it
  std::vector<NamedArray> point_data;  // the attributes, then `boundary_marker` when the file has markers
};

// "<count> <dimension> <attributes> <markers>" (fields left out: `dimension`, 0, 0), then `count` lines
// "<number> <coordinates> [attributes] [marker]" numbered on from the first line's number. Attribute
// names come from `# basinmesh point array` comment lines.
NodeList read_node_list(DataLines& in, int dimension, const NodeWords& words);

// The nodes that element lines name: `count` of them, numbered from `first`.
struct NodeNumbers {
  std::int64_t first = 1;
  std::int64_t count = 0;
  const NodeWords* words = nullptr;
};

// The next token, a node number, as a 0-based index. `entry` and `number` name the line that names it:
// "tetrahedron 6 names node 9, but the .node file numbers its 8 nodes from 1 to 8".
std::int32_t node_index(DataLines& in, const NodeNumbers& nodes, std::string_view entry, std::int64_t number);

// How a file's messages name its elements.
struct ElementWords {
  std::string_view header;  // "the .ele header"
  std::string_view fields;  // "tetrahedra nodes-per-tetrahedron attributes"
  std::string_view one;     // "tetrahedron"
  std::string_view many;    // "tetrahedra"
};

struct ElementList {
  std::vector<std::int32_t> connectivity;  // `corners` node indices per element
  std::vector<NamedArray> cell_data;       // the attributes
};

// "<count> <nodes per element> <attributes>" (fields left out: `corners`, 0), then `count` lines
// "<number> <nodes> [attributes]". Elements of `second_order` nodes are refused as such. Attribute
// names come from `# basinmesh cell array` comment lines.
ElementList read_element_list(DataLines& in, int corners, int second_order, const ElementWords& words,
                              const NodeNumbers& nodes);

}  // namespace basinmesh::tetgen
