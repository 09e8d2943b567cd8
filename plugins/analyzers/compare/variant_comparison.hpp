#pragma once
// analyzers.compare: quality reports of two or more variants of one workflow
// (the same mesh smoothed with other weights, say) side by side. Pure
// functions: labelled reports in, a comparison out; rendering is elsewhere.
#include <basinmesh/data/quality_report.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace basinmesh::compare {

using LabelledReports = std::vector<std::pair<std::string, const QualityReport*>>;

enum class Direction { higher_is_better, lower_is_better, neutral };

// Which way a metric or scalar improves, from its name; neutral for counts,
// volumes and any name not known here.
Direction direction_of(std::string_view name);
std::string_view to_string(Direction direction);

// Variant labels from the producers of the list port ("quality@cot.report" ->
// "cot", "quality_cot.report" -> "quality_cot"), or `overrides` when given.
// Throws when the counts differ or two labels are the same.
std::vector<std::string> variant_labels(const std::vector<std::string>& sources,
                                        const std::vector<std::string>& overrides);

// The statistics of a metric's table rows, in table order (NaN: a metric without values).
enum class Statistic { count, min, p1, p5, median, mean, p95, max };  // kFields (.cpp) follows this order
inline constexpr Statistic kStatistics[] = {Statistic::count,  Statistic::min,  Statistic::p1,  Statistic::p5,
                                            Statistic::median, Statistic::mean, Statistic::p95, Statistic::max};
std::string_view to_string(Statistic statistic);

struct MetricStats {
  double count = 0, min = 0, p1 = 0, p5 = 0, median = 0, mean = 0, p95 = 0, max = 0;
  [[nodiscard]] double get(Statistic statistic) const;
};

// The metric's statistics from its per-element values (nearest-rank
// percentiles, as QualityReport::summarize), or from its summary without them.
MetricStats statistics_of(const Metric& metric);

// One table row: a value per variant and which variants are best (empty when
// the row has no direction or every variant is equally good).
struct Row {
  std::string name;  // "min" for a metric's row, the scalar's name for a scalar
  std::vector<double> values;
  std::vector<std::size_t> best;
};

// A variant against the baseline, element by element.
struct PairedDelta {
  std::size_t variant = 0;
  bool paired = false;
  std::string reason;  // why not paired
  std::size_t improved = 0, worsened = 0, unchanged = 0;
  // Magnitudes |Δ| over the improved (gain) and worsened (loss) elements.
  double mean_gain = 0, largest_gain = 0, mean_loss = 0, largest_loss = 0;
  std::size_t largest_loss_element = 0;  // where to look first
};

// Bins shared by every variant, counts per variant.
struct Histogram {
  double low = 0, high = 1;
  std::vector<std::vector<std::size_t>> counts;  // [variant][bin]
};

struct MetricComparison {
  std::string name, unit;
  Direction direction = Direction::neutral;
  std::vector<Row> rows;  // one per Statistic, in kStatistics order
  std::vector<PairedDelta> deltas;
  std::optional<Histogram> histogram;
  std::string histogram_note;  // why a wanted histogram is missing
};

struct MissingMetric {
  std::string name;
  std::vector<std::size_t> missing_in;  // variants without it
};

struct Comparison {
  std::vector<std::string> labels;
  std::size_t baseline = 0;
  std::vector<MetricComparison> metrics;  // in the first report's order
  std::vector<Row> scalars;               // in name order
  std::vector<Direction> scalar_directions;
  std::vector<MissingMetric> missing_metrics, missing_scalars;
  std::vector<std::size_t> wins;  // per variant: rows where it is best
  std::size_t marked_rows = 0;    // rows with a best mark
};

// Two elements' values are the same when they differ by at most this.
double same_value_tolerance(double a, double b);

// Throws std::invalid_argument for fewer than two reports, a null report or an
// unknown baseline (empty: the first variant).
Comparison compare_variants(const LabelledReports& variants, const std::string& baseline = {});

}  // namespace basinmesh::compare
