#include "variant_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace basinmesh::compare {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Nearest-rank percentile of sorted values, the rule of QualityReport::summarize.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

// +1 when larger values are better, -1 when smaller are, 0 without a direction.
int sign_of(Direction direction) {
  return direction == Direction::higher_is_better ? 1 : direction == Direction::lower_is_better ? -1 : 0;
}

// The variants whose value is best, within the same-value tolerance; none when
// the row has no direction or all variants are equally good.
std::vector<std::size_t> best_of(const std::vector<double>& values, Direction direction) {
  const int sign = sign_of(direction);
  if (sign == 0) return {};
  double best = kNaN;
  std::size_t known = 0;
  for (const double v : values) {
    if (std::isnan(v)) continue;
    ++known;
    if (std::isnan(best) || sign * v > sign * best) best = v;
  }
  if (known < 2) return {};
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isnan(values[i]) && std::abs(values[i] - best) <= same_value_tolerance(values[i], best)) out.push_back(i);
  if (out.size() == known) return {};  // a tie of all is no win
  return out;
}

const Metric* find_metric(const QualityReport& report, const std::string& name) {
  for (const auto& m : report.metrics)
    if (m.name == name) return &m;
  return nullptr;
}

bool has_values(const Metric& m) { return !m.values.empty() && m.values.size() == m.summary.count; }

PairedDelta paired_delta(const Metric& base, const Metric& other, std::size_t variant, Direction direction) {
  PairedDelta d;
  d.variant = variant;
  if (sign_of(direction) == 0) {
    d.reason = "not paired (no better direction known for this metric)";
    return d;
  }
  if (!has_values(base) || !has_values(other)) {
    d.reason = "not paired (per-element values missing)";
    return d;
  }
  if (base.values.size() != other.values.size()) {
    d.reason = "not paired (counts differ: " + std::to_string(base.values.size()) + " vs " +
               std::to_string(other.values.size()) + ")";
    return d;
  }
  d.paired = true;
  double gain = 0, loss = 0;
  for (std::size_t k = 0; k < base.values.size(); ++k) {
    const double a = base.values[k], b = other.values[k];
    const double delta = sign_of(direction) * (b - a);  // > 0: better than the baseline
    if (std::abs(b - a) <= same_value_tolerance(a, b)) {
      ++d.unchanged;
    } else if (delta > 0) {
      ++d.improved;
      gain += delta;
      d.largest_gain = std::max(d.largest_gain, delta);
    } else {
      ++d.worsened;
      loss -= delta;
      if (-delta > d.largest_loss) {
        d.largest_loss = -delta;
        d.largest_loss_element = k;
      }
    }
  }
  d.mean_gain = d.improved ? gain / static_cast<double>(d.improved) : 0.0;
  d.mean_loss = d.worsened ? loss / static_cast<double>(d.worsened) : 0.0;
  return d;
}

// Histograms are drawn for the metrics a person reads as shapes.
bool wants_histogram(std::string_view name) {
  for (const std::string_view prefix :
       {"orthogonality", "scaled_jacobian", "column_tilt", "face_non_orthogonality", "tpfa_flux_error"})
    if (name.starts_with(prefix)) return true;
  return false;
}

std::vector<std::size_t> bin(const std::vector<double>& values, double low, double high, std::size_t bins) {
  std::vector<std::size_t> counts(bins, 0);
  const double width = (high - low) / static_cast<double>(bins);
  for (const double v : values) {  // the binning of QualityReport::summarize: clamped to the end bins
    auto b = static_cast<std::int64_t>(std::floor((v - low) / width));
    b = std::clamp<std::int64_t>(b, 0, static_cast<std::int64_t>(bins) - 1);
    ++counts[static_cast<std::size_t>(b)];
  }
  return counts;
}

// The summaries' own bins when every variant's agree; else the values rebinned
// over the union of the ranges at the finest bin count.
void add_histogram(MetricComparison& out, const std::vector<const Metric*>& metrics) {
  const MetricSummary& first = metrics.front()->summary;
  bool same_bins = true, all_values = true;
  double low = first.histogram_low, high = first.histogram_high;
  std::size_t bins = first.histogram.size();
  for (const Metric* m : metrics) {
    const MetricSummary& s = m->summary;
    same_bins = same_bins && s.histogram_low == first.histogram_low && s.histogram_high == first.histogram_high &&
                s.histogram.size() == first.histogram.size();
    all_values = all_values && has_values(*m);
    low = std::min(low, s.histogram_low);
    high = std::max(high, s.histogram_high);
    bins = std::max(bins, s.histogram.size());
  }
  Histogram h;
  if (same_bins && bins > 0) {
    h.low = first.histogram_low;
    h.high = first.histogram_high;
    for (const Metric* m : metrics) h.counts.push_back(m->summary.histogram);
  } else if (all_values && bins > 0 && high > low) {
    h.low = low;
    h.high = high;
    for (const Metric* m : metrics) h.counts.push_back(bin(m->values, low, high, bins));
  } else {
    out.histogram_note = "no histogram: the variants' bins differ and per-element values are missing";
    return;
  }
  out.histogram = std::move(h);
}

MetricComparison compare_metric(const std::vector<const Metric*>& metrics, std::size_t baseline) {
  MetricComparison out;
  out.name = metrics.front()->name;
  out.unit = metrics.front()->unit;
  out.direction = direction_of(out.name);
  std::vector<MetricStats> stats;
  for (const Metric* m : metrics) stats.push_back(statistics_of(*m));
  for (const Statistic s : kStatistics) {
    Row row{std::string(to_string(s)), {}, {}};
    for (const auto& st : stats) row.values.push_back(st.get(s));
    // The count is the mesh's size, not its quality; every other statistic moves with the metric.
    row.best = s == Statistic::count ? std::vector<std::size_t>{} : best_of(row.values, out.direction);
    out.rows.push_back(std::move(row));
  }
  for (std::size_t v = 0; v < metrics.size(); ++v)
    if (v != baseline) out.deltas.push_back(paired_delta(*metrics[baseline], *metrics[v], v, out.direction));
  if (wants_histogram(out.name)) add_histogram(out, metrics);
  return out;
}

void count_wins(Comparison& c, const Row& row) {
  if (row.best.empty()) return;
  ++c.marked_rows;
  for (const std::size_t v : row.best) ++c.wins[v];
}

}  // namespace

// Names as analyzers.quality writes them (mesh_quality.cpp). Orthogonality is
// 1 - |θ - 90°|/90° (1 a rectangle), the scaled Jacobian 1 for a perfect cell
// and <= 0 inverted, the hex fractions shares in [0, 1]: higher is better.
// Tilt, corner-angle deviation and face non-orthogonality are angles in degrees
// from the ideal (0), the two-point flux error a share of the exact flux: lower
// is better, as is the inverted-cell count. Counts
// and volumes describe the mesh, not its quality.
Direction direction_of(std::string_view name) {
  for (const std::string_view prefix : {"orthogonality", "scaled_jacobian", "hex_fraction"})
    if (name.starts_with(prefix)) return Direction::higher_is_better;
  for (const std::string_view prefix :
       {"column_tilt", "xy_angle_deviation", "face_non_orthogonality", "tpfa_flux_error", "node_to_horizon_distance",
        "cells_with_scaled_jacobian_below", "cells_below_floor"})
    if (name.starts_with(prefix)) return Direction::lower_is_better;
  if (name == "inverted_cells") return Direction::lower_is_better;
  return Direction::neutral;
}

std::string_view to_string(Direction direction) {
  return direction == Direction::higher_is_better  ? "higher"
         : direction == Direction::lower_is_better ? "lower"
                                                   : "neutral";
}

namespace {
// Each statistic's name and field, in Statistic's order.
struct StatisticField {
  std::string_view name;
  double MetricStats::*field;
};
constexpr StatisticField kFields[] = {{"count", &MetricStats::count},   {"min", &MetricStats::min},
                                      {"p1", &MetricStats::p1},         {"p5", &MetricStats::p5},
                                      {"median", &MetricStats::median}, {"mean", &MetricStats::mean},
                                      {"p95", &MetricStats::p95},       {"max", &MetricStats::max}};
}  // namespace

std::string_view to_string(Statistic statistic) { return kFields[static_cast<std::size_t>(statistic)].name; }

double MetricStats::get(Statistic statistic) const { return this->*kFields[static_cast<std::size_t>(statistic)].field; }

std::vector<std::string> variant_labels(const std::vector<std::string>& sources,
                                        const std::vector<std::string>& overrides) {
  std::vector<std::string> labels;
  if (!overrides.empty()) {
    if (overrides.size() != sources.size())
      throw std::invalid_argument("labels has " + std::to_string(overrides.size()) + " entries but " +
                                  std::to_string(sources.size()) + " reports are connected: give one label a report");
    labels = overrides;
  } else {
    for (const auto& source : sources) {
      std::string label = source.substr(0, source.rfind('.'));  // "quality@cot.report": drop the port
      if (const auto at = label.find('@'); at != std::string::npos) label = label.substr(at + 1);  // --vary's mark
      labels.push_back(std::move(label));
    }
  }
  std::set<std::string> seen;
  for (const auto& label : labels)
    if (label.empty() || !seen.insert(label).second)
      throw std::invalid_argument("variant label '" + label + "' is " + (label.empty() ? "empty" : "used twice") +
                                  ": set the labels parameter, one distinct label a report");
  return labels;
}

MetricStats statistics_of(const Metric& metric) {
  const MetricSummary& s = metric.summary;
  if (!has_values(metric))  // a summary alone (a report read back)
    return {static_cast<double>(s.count), s.min, s.p1, s.p5, s.median, s.mean, s.p95, s.max};
  std::vector<double> sorted(metric.values);
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (const double v : sorted) sum += v;  // sorted order, as summarize, so the means agree to the bit
  return {static_cast<double>(sorted.size()),
          sorted.front(),
          percentile(sorted, 1),
          percentile(sorted, 5),
          percentile(sorted, 50),
          sum / static_cast<double>(sorted.size()),
          percentile(sorted, 95),
          sorted.back()};
}

// Metric values are O(1) (scaled Jacobian, orthogonality, fractions) or angles
// of at most 180°, so a difference of 1e-12 of the larger magnitude — floored
// at 1e-12 absolute for values near 0, such as the tilt of a vertical column —
// is a thousand round-offs of recomputing the same cell, not a change.
double same_value_tolerance(double a, double b) { return 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

Comparison compare_variants(const LabelledReports& variants, const std::string& baseline) {
  if (variants.size() < 2)
    throw std::invalid_argument("analyzers.compare needs two or more reports to compare, got " +
                                std::to_string(variants.size()) + ": connect every variant's report to 'reports'");
  Comparison c;
  for (const auto& [label, report] : variants) {
    if (!report) throw std::invalid_argument("variant '" + label + "' has no report");
    c.labels.push_back(label);
  }
  if (!baseline.empty()) {
    const auto it = std::find(c.labels.begin(), c.labels.end(), baseline);
    if (it == c.labels.end()) {
      std::string known;
      for (const auto& l : c.labels) known += (known.empty() ? "" : ", ") + l;
      throw std::invalid_argument("baseline '" + baseline + "' is not a variant (variants: " + known + ")");
    }
    c.baseline = static_cast<std::size_t>(it - c.labels.begin());
  }
  c.wins.assign(variants.size(), 0);

  // Metrics: the first report's order; the others' extra names only as missing.
  std::vector<std::string> names;
  for (const auto& [label, report] : variants)
    for (const auto& m : report->metrics)
      if (std::find(names.begin(), names.end(), m.name) == names.end()) names.push_back(m.name);
  for (const auto& name : names) {
    std::vector<const Metric*> metrics;
    MissingMetric missing{name, {}};
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Metric* m = find_metric(*variants[v].second, name);
      if (m)
        metrics.push_back(m);
      else
        missing.missing_in.push_back(v);
    }
    if (!missing.missing_in.empty()) {
      c.missing_metrics.push_back(std::move(missing));
      continue;
    }
    c.metrics.push_back(compare_metric(metrics, c.baseline));
    for (const auto& row : c.metrics.back().rows) count_wins(c, row);
  }

  // Scalars: std::map keeps them in name order.
  std::map<std::string, std::vector<std::size_t>> holders;
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (const auto& [name, value] : variants[v].second->scalars) holders[name].push_back(v);
  for (const auto& [name, have] : holders) {
    if (have.size() != variants.size()) {
      MissingMetric missing{name, {}};
      for (std::size_t v = 0; v < variants.size(); ++v)
        if (std::find(have.begin(), have.end(), v) == have.end()) missing.missing_in.push_back(v);
      c.missing_scalars.push_back(std::move(missing));
      continue;
    }
    Row row{name, {}, {}};
    for (const auto& [label, report] : variants) row.values.push_back(report->scalars.at(name));
    c.scalar_directions.push_back(direction_of(name));
    row.best = best_of(row.values, c.scalar_directions.back());
    count_wins(c, row);
    c.scalars.push_back(std::move(row));
  }
  return c;
}

}  // namespace basinmesh::compare
