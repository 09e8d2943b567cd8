#pragma once
// The number lines of TetGen's and Triangle's files (.node, .ele, .face, .poly):
// numbers separated by blanks (or commas), `#` starts a comment, blank lines are
// skipped. Comment lines before the first number line are kept: they may carry
// names. Errors are ParseErrors naming the file and the line.
#include "text_scanner.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh {

class DataLines {
 public:
  DataLines(const std::filesystem::path& name, std::string_view text) : s_(name, text), size_(text.size()) {}

  // Advances to the next line that holds data; false at the end of the text.
  bool next();
  // next(), or "expected <what>, found the end of the file" (or an empty file, or only comments).
  void need(std::string_view what);
  // need() for lines whose description costs a string ("node 3 of 8"): built only when the line is missing.
  void need_entry(std::string_view kind, std::int64_t i, std::int64_t count);
  [[noreturn]] void missing(std::string_view what) const;

  // The next token of the line ("" at its end).
  std::string_view token() {
    while (pos_ < data_.size() && blank(data_[pos_])) ++pos_;
    const auto start = pos_;
    while (pos_ < data_.size() && !blank(data_[pos_])) ++pos_;
    return data_.substr(start, pos_ - start);
  }
  bool at_end() {
    auto p = pos_;
    while (p < data_.size() && blank(data_[p])) ++p;
    return p == data_.size();
  }
  std::int64_t integer(std::string_view what);
  // A header field that may be left out (the programs' defaults).
  std::int64_t integer_or(std::string_view what, std::int64_t fallback) { return at_end() ? fallback : integer(what); }
  // A count the file can hold (an entry takes more than a byte); `reserve` how many to allocate for.
  std::int64_t count(std::string_view what);
  // Entries of at least `bytes` bytes that the file can hold: never allocate for more than that.
  [[nodiscard]] std::size_t reserve(std::int64_t count, std::size_t bytes) const {
    return std::min(static_cast<std::size_t>(count), size_ / bytes);
  }
  double real(std::string_view what);
  double finite(std::string_view what);
  // "expected the end of the line after <after>" unless the line is done.
  void end(std::string_view after);
  [[noreturn]] void fail(const std::string& message) const { s_.fail(message); }
  [[noreturn]] void expected(std::string_view what, std::string_view found) const { s_.expected(what, found); }
  // The comment lines before the first number line, each from its '#'.
  [[nodiscard]] const std::vector<std::string_view>& comments() const { return comments_; }

 private:
  static bool blank(char c) { return c == ' ' || c == '\t' || c == ','; }
  TextScanner s_;
  std::size_t size_;
  std::string_view data_;
  std::size_t pos_ = 0;
  bool seen_data_ = false;
  std::vector<std::string_view> comments_;
};

}  // namespace basinmesh
