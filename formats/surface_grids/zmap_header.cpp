#include "zmap_header.hpp"

#include <algorithm>
#include <cctype>

namespace basinmesh::zmap {

std::string_view trim(std::string_view text) {
  const auto start = text.find_first_not_of(" \t\r");
  if (start == std::string_view::npos) return {};
  const auto stop = text.find_last_not_of(" \t\r");
  return text.substr(start, stop - start + 1);
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
         });
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> result;
  for (;;) {
    const auto comma = line.find(',');
    result.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  if (result.size() > 1 && result.back().empty()) result.pop_back();
  return result;
}

bool next_header_line(TextScanner& s) {
  while (s.next_line()) {
    const auto line = s.line();
    if (!s.at_end_of_line() && line.front() != '!' && line.front() != '+') return true;
  }
  return false;
}

Kind kind(std::string_view head) {
  // The last line may be cut short by the head's end: only whole lines count.
  std::size_t at = 0;
  while (at < head.size()) {
    const auto end = head.find('\n', at);
    if (end == std::string_view::npos) {
      // A line cut short by the head's end: still possibly ours if it starts like a comment or a header.
      const auto rest = trim(head.substr(at));
      return rest.empty() || rest.front() == '!' || rest.front() == '@' ? Kind::undecided : Kind::other;
    }
    const auto line = trim(head.substr(at, end - at));
    at = end + 1;
    if (line.empty() || line.front() == '!') continue;
    if (line.front() != '@') return Kind::other;
    const auto f = fields(line.substr(1));
    if (f.size() >= 2 && iequals(f[1], "GRID")) return Kind::grid;
    if (f.size() >= 2 && iequals(f[1], "DATA")) return Kind::points;
    return Kind::other;
  }
  return Kind::undecided;
}

Identification identify(std::string_view head, Kind wanted) {
  const Kind k = kind(head);
  if (k == wanted) return Identification::yes;
  return k == Kind::undecided ? Identification::unknown : Identification::no;
}

}  // namespace basinmesh::zmap
