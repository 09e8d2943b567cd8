#pragma once
// What the two ZMAP+ readers share: comma-separated header fields and the
// kind of header a file starts with.
#include "text_scanner.hpp"

#include <basinmesh/stage_descriptor.hpp>

#include <string_view>
#include <vector>

namespace basinmesh::zmap {

// undecided: the first bytes hold only comments (or a line they cut short).
enum class Kind : std::uint8_t { grid, points, undecided, other };

// Fields of a header line split at commas, blanks trimmed; a trailing empty field (a line ending with ',') dropped.
[[nodiscard]] std::vector<std::string_view> fields(std::string_view line);
[[nodiscard]] std::string_view trim(std::string_view text);
[[nodiscard]] bool iequals(std::string_view a, std::string_view b);

// Advances to the next line that is neither blank nor a comment (first character `!` or `+`, as xtgeo reads
// them); false at the end.
bool next_header_line(TextScanner& s);

// The kind of the first `@` line in `head` (the first bytes of a file).
[[nodiscard]] Kind kind(std::string_view head);
// Whether `head` starts a file of kind `wanted`: unknown while only comments have been seen.
[[nodiscard]] Identification identify(std::string_view head, Kind wanted);

}  // namespace basinmesh::zmap
