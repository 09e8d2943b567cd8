// ZMAP+ grid: the header between `@` lines, then nrow·ncol free-format values,
// column by column from xmin, each column from ymax down to ymin (as xtgeo and
// RMS read and write it). `!` and `+` lines are comments.
#include "token_stream.hpp"
#include "zmap.hpp"
#include "zmap_header.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace basinmesh {

namespace {

struct Header {
  TextScanner& s;
  std::vector<std::string_view> f;

  // The next header line, split; exactly `count` fields.
  void line(std::size_t count, std::string_view what) {
    if (!zmap::next_header_line(s)) s.fail("expected " + std::string(what) + ", found the end of the file");
    f = zmap::fields(s.line());
    if (f.size() != count)
      s.fail("expected " + std::to_string(count) + " comma-separated fields (" + std::string(what) + "), found " +
             std::to_string(f.size()));
  }
  [[nodiscard]] double number(std::size_t k, std::string_view what) const {
    const auto v = to_real(f[k]);
    if (!v || !std::isfinite(*v)) s.expected(what, f[k]);
    return *v;
  }
  [[nodiscard]] std::int64_t count(std::size_t k, std::string_view what) const {
    const auto v = to_integer(f[k]);
    if (!v || *v < 1 || *v > 2147483647) s.expected(what, f[k]);
    return *v;
  }
};

}  // namespace

SurfaceGrid parse_zmap(std::string_view text, const std::filesystem::path& name) {
  if (text.empty()) throw ParseError(name, 1, "expected a ZMAP+ header '@name HEADER, GRID, ...', found an empty file");
  TextScanner s(name, text);
  Header h{s, {}};
  if (!zmap::next_header_line(s))
    s.fail("expected a ZMAP+ header '@name HEADER, GRID, nodes per line', found the end of the file");
  if (s.rest().front() != '@') s.expected("a ZMAP+ header '@name HEADER, GRID, nodes per line'", s.next_token());
  h.f = zmap::fields(s.rest().substr(1));
  if (h.f.size() >= 2 && !zmap::iequals(h.f[1], "GRID")) s.expected("GRID after the header name", h.f[1]);
  if (h.f.size() != 3)
    s.fail("expected 3 comma-separated fields ('@name HEADER, GRID, nodes per line'), found " +
           std::to_string(h.f.size()));
  (void)h.count(2, "the number of nodes per line, a positive integer");
  SurfaceGrid grid;
  auto title = h.f[0];
  if (title.size() >= 6 && zmap::iequals(title.substr(title.size() - 6), "HEADER"))
    title = zmap::trim(title.substr(0, title.size() - 6));
  grid.name = title.empty() ? name.stem().string() : std::string(title);

  h.line(5, "field width, null value, user null value, decimals, start column");
  (void)h.count(0, "the field width, a positive integer");
  const auto null_field = !h.f[1].empty() ? 1 : 2;
  if (h.f[null_field].empty()) s.fail("expected a null value in field 2 or 3, found neither");
  const double null_value = h.number(null_field, "the null value, a finite number");

  h.line(6, "nrow, ncol, xmin, xmax, ymin, ymax");
  const auto nrow = h.count(0, "nrow, a positive integer");
  const auto ncol = h.count(1, "ncol, a positive integer");
  const double xmin = h.number(2, "xmin, a finite number"), xmax = h.number(3, "xmax, a finite number");
  const double ymin = h.number(4, "ymin, a finite number"), ymax = h.number(5, "ymax, a finite number");
  if (ncol > 1 && !(xmax > xmin)) s.expected("xmax greater than xmin", h.f[3]);
  if (nrow > 1 && !(ymax > ymin)) s.expected("ymax greater than ymin", h.f[5]);

  h.line(3, "the line 0., 0., 0.");
  for (std::size_t k = 0; k < 3; ++k) (void)h.number(k, "a finite number");
  if (!zmap::next_header_line(s)) s.fail("expected '@' ending the header, found the end of the file");
  if (zmap::trim(s.line()) != "@") s.expected("'@' ending the header", s.rest());

  grid.nx = ncol;
  grid.ny = nrow;
  grid.xori = xmin;
  grid.yori = ymin;
  grid.xinc = ncol > 1 ? (xmax - xmin) / static_cast<double>(ncol - 1) : 0.0;
  grid.yinc = nrow > 1 ? (ymax - ymin) / static_cast<double>(nrow - 1) : 0.0;

  const auto count = static_cast<std::size_t>(nrow * ncol);
  const std::string of =
      " of " + std::to_string(count) + " (nrow " + std::to_string(nrow) + " x ncol " + std::to_string(ncol) + ")";
  // Read in file order first: never trust the header with an allocation larger than the text could fill.
  std::vector<double> stored;
  stored.reserve(std::min(count, text.size() / 2 + 1));
  const double tolerance = 1e-9 * std::max(1.0, std::abs(null_value));
  TokenStream t(s, "!+");
  for (std::size_t n = 0; n < count; ++n) {
    const auto token = t.next();
    const auto v = to_real(token);
    if (!v || !std::isfinite(*v)) t.expected("value " + std::to_string(n + 1) + of + ", a finite number", token);
    stored.push_back(std::abs(*v - null_value) <= tolerance ? std::nan("") : *v);
  }
  const auto extra = t.next();
  if (!extra.empty()) t.expected("the end of the file after " + std::to_string(count) + " values", extra);

  grid.values.resize(count);
  const auto rows = static_cast<std::size_t>(nrow), cols = static_cast<std::size_t>(ncol);
  for (std::size_t col = 0; col < cols; ++col)
    for (std::size_t row = 0; row < rows; ++row) grid.values[(rows - 1 - row) * cols + col] = stored[col * rows + row];
  return grid;
}

SurfaceGrid read_zmap(const std::filesystem::path& path) { return parse_zmap(read_file(path), path); }

Identification identify_zmap_grid(const std::filesystem::path&, std::string_view head) {
  return zmap::identify(head, zmap::Kind::grid);
}

}  // namespace basinmesh
