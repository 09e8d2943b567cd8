#pragma once
// What TetGen's files share with each other and with Triangle's, their 2D
// sibling (formats/triangle): the node list (a .node file, and part 1 of a
// .poly/.smesh) and the element list (an .ele file) written, and the
// `# basinmesh ...` comment lines that carry the names of attribute columns,
// written and read.
#include "data_lines.hpp"
#include "text_output.hpp"

#include <basinmesh/data/geometry.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh::tetgen {

// The comment prefix the reader looks for before a file's first number line.
inline constexpr std::string_view kPointArray = "# basinmesh point array ";
inline constexpr std::string_view kCellArray = "# basinmesh cell array ";
inline constexpr std::string_view kFaceTag = "# basinmesh face tag ";

// `# basinmesh point array 3 displacement` (names are single-line: line breaks are replaced).
void write_array_names(TextOutput& out, std::string_view prefix, const std::vector<NamedArray>& arrays);

// "<count> <dimension> <attributes> 0" then "<i> x y [z] a..." for the given points (all when `ids` is
// null), 1-based; `coordinates` holds `dimension` values per point.
void write_node_list(TextOutput& out, const std::vector<double>& coordinates, int dimension,
                     const std::vector<std::int64_t>* ids, const std::vector<NamedArray>& attributes);

// "<count> <corners> <attributes>" then "<i> n1 .. n<corners> a..." (1-based nodes) for the given elements (all
// when `ids` is null): element e's nodes start at connectivity[offsets[e]] (corners * e when `offsets` is null),
// its attribute values are entry e of the arrays.
void write_element_list(TextOutput& out, const std::vector<std::int32_t>& connectivity, int corners,
                        const std::vector<std::size_t>* ids, const std::vector<std::int32_t>* offsets,
                        const std::vector<NamedArray>& attributes);

// A name on one comment line.
std::string one_line(std::string_view name);

// The arrays of `columns` attribute columns, named by the `<prefix><components> <name>` comment lines
// that write_array_names wrote when their components add up to `columns`, else one scalar
// `attribute_<k>` per column; room reserved for `count` entries.
std::vector<NamedArray> named_columns(const std::vector<std::string_view>& comments, std::string_view prefix,
                                      std::int64_t columns, std::size_t count);

// Reads one entry's attribute values into the arrays, in their order.
void read_columns(DataLines& in, std::vector<NamedArray>& arrays);

}  // namespace basinmesh::tetgen
