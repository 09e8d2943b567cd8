#include "data_lines.hpp"

#include <cmath>

namespace basinmesh {

bool DataLines::next() {
  while (s_.next_line()) {
    auto line = s_.line();
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) {
      if (!seen_data_) comments_.push_back(line.substr(hash));
      line = line.substr(0, hash);
    }
    data_ = line;
    pos_ = 0;
    if (!at_end()) {
      seen_data_ = true;
      return true;
    }
  }
  return false;
}

void DataLines::need(std::string_view what) {
  if (!next()) missing(what);
}

void DataLines::need_entry(std::string_view kind, std::int64_t i, std::int64_t count) {
  if (!next()) missing(std::string(kind) + " " + std::to_string(i + 1) + " of " + std::to_string(count));
}

void DataLines::missing(std::string_view what) const {
  if (!seen_data_)
    throw ParseError(s_.file(), std::max<std::size_t>(s_.line_number(), 1),
                     "expected " + std::string(what) + ", found " +
                         (s_.line_number() == 0 ? "an empty file" : "only comments and blank lines"));
  s_.fail("expected " + std::string(what) + ", found the end of the file");
}

std::int64_t DataLines::integer(std::string_view what) {
  const auto t = token();
  const auto v = to_integer(t);
  if (!v) s_.expected(what, t);
  return *v;
}

std::int64_t DataLines::count(std::string_view what) {
  const auto t = token();
  const auto v = to_integer(t);
  if (!v || *v < 0) s_.expected(what, t);
  if (static_cast<std::uint64_t>(*v) > size_)
    s_.expected(std::string(what) + " that a file of " + std::to_string(size_) + " bytes can hold", t);
  return *v;
}

double DataLines::real(std::string_view what) {
  const auto t = token();
  const auto v = to_real(t);
  if (!v) s_.expected(what, t);
  return *v;
}

double DataLines::finite(std::string_view what) {
  const auto t = token();
  const auto v = to_real(t);
  if (!v || !std::isfinite(*v)) s_.expected(what, t);
  return *v;
}

void DataLines::end(std::string_view after) {
  if (!at_end()) s_.expected("the end of the line after " + std::string(after), token());
}

}  // namespace basinmesh
