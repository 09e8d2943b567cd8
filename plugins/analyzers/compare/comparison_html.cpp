#include "comparison_html.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace basinmesh::compare {
namespace {

// Okabe-Ito colours (told apart with colour-blindness too), with dashes so
// that identical series stay visible on top of each other.
constexpr std::array<const char*, 8> kColours{"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                              "#e69f00", "#56b4e9", "#000000", "#f0e442"};
constexpr std::array<const char*, 4> kDashes{"", "7 3", "2 2", "9 3 2 3"};

// The stroke attributes of a variant's series and legend line.
std::string stroke(std::size_t variant) {
  const std::string dash = kDashes[variant % kDashes.size()];
  return std::string(" stroke=\"") + kColours[variant % kColours.size()] + "\" stroke-width=\"1.6\"" +
         (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"");
}

// A coordinate in the SVG: two decimals are a hundredth of a pixel.
std::string px(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

std::string direction_text(Direction direction) {
  return direction == Direction::neutral ? "no better direction" : std::string(to_string(direction)) + " is better";
}

// A round number at or above `value`, for the top of the count axis.
double nice_ceiling(double value) {
  if (!(value > 0)) return 1;
  const double magnitude = std::pow(10.0, std::floor(std::log10(value)));
  for (const double step : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (step * magnitude >= value) return step * magnitude;
  return 10 * magnitude;
}

bool is_best(const Row& row, std::size_t variant) {
  return std::find(row.best.begin(), row.best.end(), variant) != row.best.end();
}

// Six significant digits, or as many more as it takes for values that differ
// to print differently: a marked win must be visible in the numbers.
int row_digits(const std::vector<double>& values) {
  int digits = 6;
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = i + 1; j < values.size(); ++j) {
      if (std::abs(values[i] - values[j]) <= same_value_tolerance(values[i], values[j])) continue;
      while (digits < 17 && format_number(values[i], digits) == format_number(values[j], digits)) ++digits;
    }
  return digits;
}

void value_cells(std::string& out, const Row& row) {
  const int digits = row_digits(row.values);
  for (std::size_t v = 0; v < row.values.size(); ++v)
    out +=
        std::string(is_best(row, v) ? "<td class=\"best\">" : "<td>") + format_number(row.values[v], digits) + "</td>";
}

void header_row(std::string& out, const std::vector<std::string>& first, const std::vector<std::string>& labels) {
  out += "<tr>";
  for (const auto& h : first) out += "<th>" + escape_html(h) + "</th>";
  for (const auto& l : labels) out += "<th>" + escape_html(l) + "</th>";
  out += "</tr>\n";
}

std::string label_list(const std::vector<std::size_t>& variants, const std::vector<std::string>& labels) {
  std::string out;
  for (const std::size_t v : variants) out += (out.empty() ? "" : ", ") + escape_html(labels[v]);
  return out;
}

void metrics_table(std::string& out, const Comparison& c) {
  out += "<h2>Metrics</h2>\n<table>\n";
  header_row(out, {"metric", "statistic"}, c.labels);
  for (const auto& m : c.metrics) {
    for (std::size_t r = 0; r < m.rows.size(); ++r) {
      out += "<tr>";
      if (r == 0) {
        out += "<th rowspan=\"" + std::to_string(m.rows.size()) + "\" class=\"metric\">" + escape_html(m.name);
        if (!m.unit.empty()) out += " (" + escape_html(m.unit) + ")";
        out += "<br><span class=\"direction\">" + direction_text(m.direction) + "</span></th>";
      }
      out += "<td>" + escape_html(m.rows[r].name) + "</td>";
      value_cells(out, m.rows[r]);
      out += "</tr>\n";
    }
  }
  out += "</table>\n";
}

void scalars_table(std::string& out, const Comparison& c) {
  out += "<h2>Scalars</h2>\n<table>\n";
  header_row(out, {"scalar", "better"}, c.labels);
  for (std::size_t s = 0; s < c.scalars.size(); ++s) {
    out += "<tr><td>" + escape_html(c.scalars[s].name) + "</td><td>" + std::string(to_string(c.scalar_directions[s])) +
           "</td>";
    value_cells(out, c.scalars[s]);
    out += "</tr>\n";
  }
  out += "</table>\n";
}

void missing_list(std::string& out, const char* what, const std::vector<MissingMetric>& missing,
                  const std::vector<std::string>& labels) {
  if (missing.empty()) return;
  out += "<p class=\"note\">" + std::string(what) + " not in every variant (not compared):</p>\n<ul>\n";
  for (const auto& m : missing)
    out += "<li>" + escape_html(m.name) + ": missing in " + label_list(m.missing_in, labels) + "</li>\n";
  out += "</ul>\n";
}

void deltas_table(std::string& out, const Comparison& c) {
  out += "<h2>Paired deltas against " + escape_html(c.labels[c.baseline]) + "</h2>\n";
  out +=
      "<p class=\"note\">Element k of a variant is element k of the baseline (the topology is the same); gain "
      "and loss are |&Delta;| in the metric's better and worse direction.</p>\n<table>\n";
  header_row(out,
             {"metric", "variant", "improved", "worsened", "unchanged", "mean gain", "largest gain", "mean loss",
              "largest loss", "at element"},
             {});
  for (const auto& m : c.metrics)
    for (const auto& d : m.deltas) {
      out += "<tr><td>" + escape_html(m.name) + "</td><td>" + escape_html(c.labels[d.variant]) + "</td>";
      if (!d.paired) {
        out += "<td colspan=\"8\" class=\"note\">" + escape_html(d.reason) + "</td></tr>\n";
        continue;
      }
      out +=
          std::string(d.improved > d.worsened ? "<td class=\"best\">" : "<td>") + std::to_string(d.improved) + "</td>";
      out +=
          std::string(d.worsened > d.improved ? "<td class=\"worse\">" : "<td>") + std::to_string(d.worsened) + "</td>";
      out += "<td>" + std::to_string(d.unchanged) + "</td>";
      for (const double v : {d.mean_gain, d.largest_gain, d.mean_loss, d.largest_loss})
        out += "<td>" + format_number(v) + "</td>";
      out += "<td>" + (d.worsened ? std::to_string(d.largest_loss_element) : std::string("&mdash;")) + "</td></tr>\n";
    }
  out += "</table>\n";
}

void wins_list(std::string& out, const Comparison& c) {
  out += "<h2>Who wins</h2>\n<ul>\n";
  for (std::size_t v = 0; v < c.labels.size(); ++v)
    out += "<li>" + escape_html(c.labels[v]) + ": best in " + std::to_string(c.wins[v]) + " of " +
           std::to_string(c.marked_rows) + " rows with a winner</li>\n";
  out += "</ul>\n";
}

constexpr const char* kStyle = R"(body { font-family: sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th { background: #f2f2f2; }
th.metric { text-align: left; vertical-align: top; }
td:first-child { text-align: left; }
td.best { font-weight: bold; background: #d9f2d9; }
td.worse { background: #f8dcdc; }
.direction, .note { color: #666; font-size: 0.9em; }
figure { margin: 0 0 1.5em; }
svg text { font-family: sans-serif; font-size: 11px; fill: #222; }
)";

}  // namespace

std::string escape_html(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string format_number(double value, int digits) {
  if (std::isnan(value)) return "n/a";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string histogram_svg(const MetricComparison& metric, const std::vector<std::string>& labels) {
  if (!metric.histogram) return {};
  const Histogram& h = *metric.histogram;
  const std::size_t bins = h.counts.empty() ? 0 : h.counts.front().size();
  constexpr double kWidth = 640, kHeight = 280, kLeft = 56, kRight = 16, kTop = 16, kBottom = 48;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  // Shares, not counts, so variants with other element counts stay comparable.
  std::vector<std::vector<double>> share;
  double top_share = 0;
  for (const auto& counts : h.counts) {
    double total = 0;
    for (const auto n : counts) total += static_cast<double>(n);
    auto& s = share.emplace_back();
    for (const auto n : counts) s.push_back(total > 0 ? 100.0 * static_cast<double>(n) / total : 0.0);
    for (const double v : s) top_share = std::max(top_share, v);
  }
  const double y_max = nice_ceiling(top_share);
  auto x_of = [&](std::size_t edge) { return kLeft + plot_w * static_cast<double>(edge) / static_cast<double>(bins); };
  auto y_of = [&](double s) { return kTop + plot_h * (1 - s / y_max); };

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(kWidth) + "\" height=\"" + px(kHeight) +
                    "\" viewBox=\"0 0 " + px(kWidth) + " " + px(kHeight) + "\" role=\"img\" aria-label=\"" +
                    escape_html("histogram of " + metric.name) + "\">\n";
  // Axes, bin ticks (every bin; a label on about ten of them) and count ticks.
  svg += "<path d=\"M" + px(kLeft) + " " + px(kTop) + "V" + px(kTop + plot_h) + "H" + px(kLeft + plot_w) +
         "\" fill=\"none\" stroke=\"#444\"/>\n";
  const std::size_t label_every = std::max<std::size_t>(1, (bins + 9) / 10);
  for (std::size_t e = 0; e <= bins; ++e) {
    const bool labelled = e % label_every == 0 || e == bins;
    svg += "<line x1=\"" + px(x_of(e)) + "\" y1=\"" + px(kTop + plot_h) + "\" x2=\"" + px(x_of(e)) + "\" y2=\"" +
           px(kTop + plot_h + (labelled ? 6 : 3)) + "\" stroke=\"#444\"/>\n";
    if (labelled)
      svg += "<text x=\"" + px(x_of(e)) + "\" y=\"" + px(kTop + plot_h + 18) + "\" text-anchor=\"middle\">" +
             format_number(h.low + (h.high - h.low) * static_cast<double>(e) / static_cast<double>(bins)) + "</text>\n";
  }
  for (const double f : {0.0, 0.5, 1.0}) {
    svg += "<line x1=\"" + px(kLeft - 4) + "\" y1=\"" + px(y_of(f * y_max)) + "\" x2=\"" + px(kLeft) + "\" y2=\"" +
           px(y_of(f * y_max)) + "\" stroke=\"#444\"/>\n";
    svg += "<text x=\"" + px(kLeft - 7) + "\" y=\"" + px(y_of(f * y_max) + 4) + "\" text-anchor=\"end\">" +
           format_number(f * y_max) + "</text>\n";
  }
  svg += "<text x=\"" + px(kLeft + plot_w / 2) + "\" y=\"" + px(kHeight - 6) + "\" text-anchor=\"middle\">" +
         escape_html(metric.name + (metric.unit.empty() ? "" : " (" + metric.unit + ")")) + "</text>\n";
  svg += "<text transform=\"translate(14 " + px(kTop + plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">% of elements</text>\n";
  // One step outline per variant, drawn from the base line up and back down.
  for (std::size_t v = 0; v < share.size(); ++v) {
    std::string d = "M" + px(x_of(0)) + " " + px(y_of(0));
    for (std::size_t b = 0; b < bins; ++b) d += "V" + px(y_of(share[v][b])) + "H" + px(x_of(b + 1));
    d += "V" + px(y_of(0));
    svg += "<path class=\"series\" data-variant=\"" + escape_html(labels[v]) + "\" d=\"" + d + "\" fill=\"none\"" +
           stroke(v) + "/>\n";
  }
  // The legend, top right inside the plot, on white so that the series do not cross its text.
  svg += "<rect x=\"" + px(kLeft + plot_w - 156) + "\" y=\"" + px(kTop + 2) + "\" width=\"152\" height=\"" +
         px(16 * static_cast<double>(share.size()) + 6) + "\" fill=\"#fff\" fill-opacity=\"0.85\"/>\n";
  for (std::size_t v = 0; v < share.size(); ++v) {
    const double y = kTop + 12 + 16 * static_cast<double>(v), x = kLeft + plot_w - 150;
    svg += "<line x1=\"" + px(x) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 24) + "\" y2=\"" + px(y) + "\"" +
           stroke(v) + "/>\n";
    svg += "<text x=\"" + px(x + 30) + "\" y=\"" + px(y + 4) + "\">" + escape_html(labels[v]) + "</text>\n";
  }
  return svg + "</svg>\n";
}

std::string comparison_html(const Comparison& c, std::string_view title) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    escape_html(title) + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n<body>\n";
  out += "<h1>" + escape_html(title) + "</h1>\n";
  std::string variants;
  for (const auto& l : c.labels) variants += (variants.empty() ? "" : ", ") + escape_html(l);
  out += "<p>Variants: " + variants + "; baseline " + escape_html(c.labels[c.baseline]) +
         ". A <b>bold green</b> cell is the best of its row in the metric's direction; rows without a direction "
         "(counts, volumes) or where every variant is equal have none.</p>\n";
  wins_list(out, c);
  metrics_table(out, c);
  missing_list(out, "Metrics", c.missing_metrics, c.labels);
  scalars_table(out, c);
  missing_list(out, "Scalars", c.missing_scalars, c.labels);
  deltas_table(out, c);
  out += "<h2>Histograms</h2>\n";
  for (const auto& m : c.metrics) {
    if (m.histogram)
      out += "<figure>\n" + histogram_svg(m, c.labels) + "<figcaption>" + escape_html(m.name) +
             ": share of elements per bin, the same bins for every variant</figcaption>\n</figure>\n";
    else if (!m.histogram_note.empty())
      out += "<p class=\"note\">" + escape_html(m.name) + ": " + escape_html(m.histogram_note) + "</p>\n";
  }
  return out + "</body>\n</html>\n";
}

}  // namespace basinmesh::compare
