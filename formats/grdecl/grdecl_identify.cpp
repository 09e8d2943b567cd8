#include "grdecl_identify.hpp"

#include <basinmesh/strings.hpp>

#include <algorithm>
#include <array>
#include <string>

namespace basinmesh::grdecl {

Identification identify(const std::filesystem::path& path, std::string_view head) {
  const bool known = lower_extension(path) == ".grdecl";
  static constexpr std::array<std::string_view, 16> keywords = {
      "SPECGRID", "DIMENS",   "COORD",   "ZCORN",  "ACTNUM",   "FAULTS", "MAPAXES", "MAPUNITS",
      "GRIDUNIT", "GDORIENT", "INCLUDE", "NOECHO", "COORDSYS", "GRID",   "PINCH",   "ECHO"};
  std::size_t pos = 0;
  while (pos < head.size()) {
    const auto eol = head.find('\n', pos);
    auto line = head.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
    pos = eol == std::string_view::npos ? head.size() : eol + 1;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string_view::npos || line.substr(b, 2) == "--") continue;
    line = line.substr(b);
    const auto e = line.find_first_of(" \t\r/");
    const auto word = line.substr(0, e);
    if (std::find(keywords.begin(), keywords.end(), word) != keywords.end()) return Identification::yes;
    return known ? Identification::unknown : Identification::no;
  }
  return known ? Identification::unknown : Identification::no;
}

}  // namespace basinmesh::grdecl
