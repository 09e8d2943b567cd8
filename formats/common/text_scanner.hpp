#pragma once
// Reads a text file whole and walks it line by line and token by token,
// with std::from_chars numbers: the fast path every text reader shares.
// Errors name the file and the line, what was expected and what was found.
#include "parse_error.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace basinmesh {

// The whole file in memory (readers are bandwidth-bound; one read beats line-by-line streams).
std::string read_file(const std::filesystem::path& file);

class TextScanner {
 public:
  TextScanner(std::filesystem::path file, std::string_view text) : file_(std::move(file)), text_(text) {}

  // Advances to the next line; false at the end. Strips a trailing '\r'.
  bool next_line();
  [[nodiscard]] std::string_view line() const { return line_; }
  [[nodiscard]] std::size_t line_number() const { return line_number_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  // Where the next line starts; resume_at() continues there after binary data read in between.
  [[nodiscard]] std::size_t offset() const { return next_; }
  void resume_at(std::size_t offset) {
    next_ = offset;
    line_ = {};
    cursor_ = 0;
  }

  // Tokens of the current line, separated by blanks (spaces, tabs).
  [[nodiscard]] std::string_view next_token();  // empty at the end of the line
  [[nodiscard]] std::string_view rest() const;  // the rest of the line, leading blanks skipped
  [[nodiscard]] bool at_end_of_line() const;

  // The next token as a number; throws ParseError naming `what` when it is missing or not a number.
  double real(std::string_view what);
  std::int64_t integer(std::string_view what);
  // A finite number (NaN and Inf rejected): coordinates.
  double finite(std::string_view what);

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void expected(std::string_view what, std::string_view found) const;

 private:
  std::filesystem::path file_;
  std::string_view text_;
  std::size_t next_ = 0;  // where the next line starts
  std::string_view line_;
  std::size_t cursor_ = 0;  // within line_
  std::size_t line_number_ = 0;
};

// Number parsing on a token; nullopt when the whole token is not a number.
std::optional<double> to_real(std::string_view token);
std::optional<std::int64_t> to_integer(std::string_view token);

// What a token looks like in an error message: quoted, shortened, non-printable bytes escaped.
std::string quote_token(std::string_view token);

}  // namespace basinmesh
