// analyzers.compare's core on reports with known values: best marks, paired deltas, P95, refusals, output.
#include "variant_comparison.hpp"
#include "comparison_html.hpp"
#include "comparison_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace basinmesh::compare {
namespace {

void add_metric(QualityReport& r, const std::string& name, std::vector<double> values, int bins = 10) {
  Metric m{name, "", std::move(values), {}};
  m.summary = QualityReport::summarize(m.values, 0.0, 1.0, bins);
  r.metrics.push_back(std::move(m));
}

std::vector<double> ramp(int n, double step) {
  std::vector<double> v;
  for (int k = 1; k <= n; ++k) v.push_back(step * k);
  return v;
}

// Variant a is the baseline; b is better in orthogonality's upper half and
// tilt, worse in one element and in the hex fraction.
QualityReport report_a() {
  QualityReport r;
  add_metric(r, "orthogonality", {0.5, 0.6, 0.7, 0.8, 0.9});
  add_metric(r, "column_tilt", ramp(20, 1.0));
  add_metric(r, "scaled_jacobian.hexahedron", {0.9, 0.8, 0.7});
  add_metric(r, "mystery", {1, 2});
  r.scalars = {{"cells", 10}, {"inverted_cells", 2}, {"hex_fraction_by_count", 0.9}, {"volume", 5}};
  return r;
}

QualityReport report_b() {
  QualityReport r;
  add_metric(r, "orthogonality", {0.5, 0.7, 0.6, 0.9, 0.95});
  add_metric(r, "column_tilt", ramp(20, 0.5));
  add_metric(r, "scaled_jacobian.hexahedron", {0.9, 0.8, 0.7, 0.6});
  add_metric(r, "xy_angle_deviation", {3, 4});
  add_metric(r, "mystery", {2, 1});
  r.scalars = {{"cells", 10}, {"inverted_cells", 0}, {"hex_fraction_by_count", 0.8}};
  return r;
}

const MetricComparison& metric(const Comparison& c, const std::string& name) {
  const auto it = std::find_if(c.metrics.begin(), c.metrics.end(), [&](const auto& m) { return m.name == name; });
  if (it == c.metrics.end()) throw std::runtime_error("no metric " + name);
  return *it;
}

const Row& row(const MetricComparison& m, Statistic s) {
  return m.rows[static_cast<std::size_t>(std::find(std::begin(kStatistics), std::end(kStatistics), s) -
                                         std::begin(kStatistics))];
}

const Row& scalar(const Comparison& c, const std::string& name) {
  for (const auto& r : c.scalars)
    if (r.name == name) return r;
  throw std::runtime_error("no scalar " + name);
}

using Best = std::vector<std::size_t>;

class CompareTwoVariants : public ::testing::Test {
 protected:
  QualityReport a = report_a(), b = report_b();
  Comparison c = compare_variants({{"a", &a}, {"b", &b}});
};

TEST(CompareDirection, FollowsTheMetricsOfAnalyzersQuality) {
  for (const auto* name : {"orthogonality", "scaled_jacobian.wedge", "hex_fraction_by_volume"})
    EXPECT_EQ(direction_of(name), Direction::higher_is_better) << name;
  for (const auto* name : {"column_tilt", "xy_angle_deviation", "node_to_horizon_distance",
                           "cells_with_scaled_jacobian_below_0.3", "face_non_orthogonality", "inverted_cells"})
    EXPECT_EQ(direction_of(name), Direction::lower_is_better) << name;
  for (const auto* name : {"cells.hexahedron", "volume", "mystery"})
    EXPECT_EQ(direction_of(name), Direction::neutral) << name;
}

TEST_F(CompareTwoVariants, MarksTheBestVariantInTheMetricsDirection) {
  const auto& q = metric(c, "orthogonality");
  EXPECT_EQ(row(q, Statistic::count).best, Best{});  // a count is no quality
  EXPECT_EQ(row(q, Statistic::min).best, Best{});    // 0.5 both: a tie of all is no win
  EXPECT_EQ(row(q, Statistic::max).best, Best{1});
  EXPECT_EQ(row(q, Statistic::mean).best, Best{1});
  const auto& tilt = metric(c, "column_tilt");  // lower is better: b's half tilt wins everywhere
  for (const Statistic s : {Statistic::min, Statistic::p1, Statistic::p5, Statistic::median, Statistic::mean,
                            Statistic::p95, Statistic::max})
    EXPECT_EQ(row(tilt, s).best, Best{1}) << to_string(s);
  for (const auto& r : metric(c, "mystery").rows) EXPECT_EQ(r.best, Best{}) << r.name;
  EXPECT_EQ(scalar(c, "inverted_cells").best, Best{1});
  EXPECT_EQ(scalar(c, "hex_fraction_by_count").best, Best{0});
  EXPECT_EQ(scalar(c, "cells").best, Best{});
}

TEST_F(CompareTwoVariants, CountsTheWinsOfEveryVariant) {
  // a: scaled_jacobian's min, P1, P5, median, mean (b has an extra 0.6 cell) and the hex fraction.
  // b: orthogonality's mean, P95 and max, every statistic of the tilt but the count, inverted_cells.
  EXPECT_EQ(c.wins, (std::vector<std::size_t>{5 + 1, 3 + 7 + 1}));
  EXPECT_EQ(c.marked_rows, 17u);
}

TEST(CompareThreeVariants, MarksEveryVariantTiedForBest) {
  QualityReport x, y, z;
  add_metric(x, "orthogonality", {0.9, 0.9});
  add_metric(y, "orthogonality", {0.5, 0.5});
  add_metric(z, "orthogonality", {0.9, 0.9});
  const auto c = compare_variants({{"x", &x}, {"y", &y}, {"z", &z}});
  EXPECT_EQ(row(c.metrics.front(), Statistic::min).best, (Best{0, 2}));
  EXPECT_EQ(c.wins, (std::vector<std::size_t>{7, 0, 7}));
}

TEST_F(CompareTwoVariants, TakesP95FromThePerElementValues) {
  // Nearest rank: ceil(0.95 * 20) = 19th of 1..20.
  EXPECT_EQ(row(metric(c, "column_tilt"), Statistic::p95).values, (std::vector<double>{19.0, 9.5}));
  EXPECT_EQ(row(metric(c, "column_tilt"), Statistic::p5).values, (std::vector<double>{1.0, 0.5}));
}

TEST_F(CompareTwoVariants, AgreesWithTheSummaryOfTheReport) {
  for (const auto& m : a.metrics) {
    const MetricStats s = statistics_of(m);
    EXPECT_EQ(s.min, m.summary.min);
    EXPECT_EQ(s.p1, m.summary.p1);
    EXPECT_EQ(s.p5, m.summary.p5);
    EXPECT_EQ(s.median, m.summary.median);
    EXPECT_EQ(s.mean, m.summary.mean);
    EXPECT_EQ(s.max, m.summary.max);
  }
}

TEST(CompareStatistics, WithoutValuesFallBackToTheSummary) {
  Metric m{"orthogonality", "", {0.2, 0.4}, {}};
  m.summary = QualityReport::summarize(m.values, 0, 1, 10);
  m.values.clear();
  const MetricStats s = statistics_of(m);
  EXPECT_EQ(s.count, 2);
  EXPECT_EQ(s.max, 0.4);
  EXPECT_EQ(s.p95, 0.4);
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "n/a");
}

TEST_F(CompareTwoVariants, PairsElementsWhenTheCountsAgree) {
  // b - a = 0, +0.1, -0.1, +0.1, +0.05.
  const auto& d = metric(c, "orthogonality").deltas;
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].paired);
  EXPECT_EQ(d[0].variant, 1u);
  EXPECT_EQ(d[0].improved, 3u);
  EXPECT_EQ(d[0].worsened, 1u);
  EXPECT_EQ(d[0].unchanged, 1u);
  EXPECT_NEAR(d[0].mean_gain, 0.25 / 3, 1e-12);
  EXPECT_NEAR(d[0].largest_gain, 0.1, 1e-12);
  EXPECT_NEAR(d[0].mean_loss, 0.1, 1e-12);
  EXPECT_NEAR(d[0].largest_loss, 0.1, 1e-12);
  EXPECT_EQ(d[0].largest_loss_element, 2u);
  // Lower is better: every tilt of b is half of a's.
  const auto& t = metric(c, "column_tilt").deltas[0];
  EXPECT_EQ(t.improved, 20u);
  EXPECT_EQ(t.worsened, 0u);
  EXPECT_EQ(t.largest_gain, 10.0);
}

TEST_F(CompareTwoVariants, MeasuresAgainstTheChosenBaseline) {
  const auto against_b = compare_variants({{"a", &a}, {"b", &b}}, "b");
  EXPECT_EQ(against_b.baseline, 1u);
  const auto& d = metric(against_b, "orthogonality").deltas[0];
  EXPECT_EQ(d.variant, 0u);
  EXPECT_EQ(d.improved, 1u);
  EXPECT_EQ(d.worsened, 3u);
  EXPECT_EQ(d.largest_loss_element, 1u);  // the first of the two 0.1 losses
}

TEST_F(CompareTwoVariants, SaysWhyElementsAreNotPaired) {
  const auto& d = metric(c, "scaled_jacobian.hexahedron").deltas[0];
  EXPECT_FALSE(d.paired);
  EXPECT_EQ(d.reason, "not paired (counts differ: 3 vs 4)");
  EXPECT_FALSE(metric(c, "mystery").deltas[0].paired);
}

TEST_F(CompareTwoVariants, ListsWhatIsMissingInSomeVariant) {
  ASSERT_EQ(c.missing_metrics.size(), 1u);
  EXPECT_EQ(c.missing_metrics[0].name, "xy_angle_deviation");
  EXPECT_EQ(c.missing_metrics[0].missing_in, Best{0});
  ASSERT_EQ(c.missing_scalars.size(), 1u);
  EXPECT_EQ(c.missing_scalars[0].name, "volume");
  EXPECT_EQ(c.missing_scalars[0].missing_in, Best{1});
  // The first report's order.
  ASSERT_EQ(c.metrics.size(), 4u);
  EXPECT_EQ(c.metrics[0].name, "orthogonality");
  EXPECT_EQ(c.metrics[3].name, "mystery");
}

TEST_F(CompareTwoVariants, RefusesFewerThanTwoReportsAndAnUnknownBaseline) {
  try {
    (void)compare_variants({{"a", &a}});
    FAIL() << "one report was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("two or more reports"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)compare_variants({}), std::invalid_argument);
  EXPECT_THROW((void)compare_variants({{"a", &a}, {"b", &b}}, "c"), std::invalid_argument);
}

TEST(CompareLabels, ComeFromTheProducersOrTheParameter) {
  EXPECT_EQ(variant_labels({"quality@uniform.report", "quality@cotangent.report"}, {}),
            (std::vector<std::string>{"uniform", "cotangent"}));
  EXPECT_EQ(variant_labels({"quality_uniform.report", "quality_cot.report"}, {}),
            (std::vector<std::string>{"quality_uniform", "quality_cot"}));
  EXPECT_EQ(variant_labels({"q1.report", "q2.report"}, {"u", "c"}), (std::vector<std::string>{"u", "c"}));
  EXPECT_THROW((void)variant_labels({"q1.report", "q2.report"}, {"u"}), std::invalid_argument);
  EXPECT_THROW((void)variant_labels({"a@x.report", "b@x.report"}, {}), std::invalid_argument);
}

TEST(CompareHistogram, UsesTheSummaryBinsWhenTheyAgreeAndRebinsOtherwise) {
  QualityReport x, y;
  add_metric(x, "orthogonality", {0.05, 0.15, 0.95}, 10);
  add_metric(y, "orthogonality", {0.05, 0.15, 0.95}, 10);
  const auto same = compare_variants({{"x", &x}, {"y", &y}});
  ASSERT_TRUE(same.metrics[0].histogram);
  EXPECT_EQ(same.metrics[0].histogram->counts[1], x.metrics[0].summary.histogram);

  QualityReport z;
  add_metric(z, "orthogonality", {0.05, 0.15, 0.95}, 5);
  const auto rebinned = compare_variants({{"x", &x}, {"z", &z}});
  ASSERT_TRUE(rebinned.metrics[0].histogram);
  const auto& h = *rebinned.metrics[0].histogram;
  ASSERT_EQ(h.counts[1].size(), 10u);  // the finest of the two
  EXPECT_EQ(h.counts[1], x.metrics[0].summary.histogram);
}

TEST_F(CompareTwoVariants, DrawsOneSeriesPerVariant) {
  QualityReport third = report_b();
  const auto c3 = compare_variants({{"a", &a}, {"b", &b}, {"c", &third}});
  const std::string svg = histogram_svg(metric(c3, "orthogonality"), c3.labels);
  std::size_t series = 0;
  for (auto at = svg.find("class=\"series\""); at != std::string::npos; at = svg.find("class=\"series\"", at + 1))
    ++series;
  EXPECT_EQ(series, 3u);
  for (const char* label : {"a", "b", "c"})
    EXPECT_NE(svg.find("data-variant=\"" + std::string(label) + "\""), std::string::npos) << label;
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
}

TEST_F(CompareTwoVariants, EscapesLabelsInTheHtml) {
  const auto tricky = compare_variants({{"<script>&", &a}, {"b\"q", &b}});
  const std::string html = comparison_html(tricky, "t<1>");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;&amp;"), std::string::npos);
  EXPECT_NE(html.find("b&quot;q"), std::string::npos);
  EXPECT_NE(html.find("<title>t&lt;1&gt;</title>"), std::string::npos);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
}

TEST(CompareHtml, ShowsEnoughDigitsToSeeAWin) {
  QualityReport x, y;
  x.scalars["hex_fraction_by_volume"] = 0.8958301;
  y.scalars["hex_fraction_by_volume"] = 0.8958302;  // the same at %.6g
  const auto c = compare_variants({{"x", &x}, {"y", &y}});
  ASSERT_EQ(c.scalars.at(0).best, Best{1});
  const std::string html = comparison_html(c, "t");
  EXPECT_NE(html.find("<td>0.8958301</td><td class=\"best\">0.8958302</td>"), std::string::npos) << html;
}

TEST_F(CompareTwoVariants, WritesTheSameBytesEveryTime) {
  const QualityReport a2 = report_a(), b2 = report_b();
  const auto again = compare_variants({{"a", &a2}, {"b", &b2}});
  EXPECT_EQ(comparison_html(c, "x"), comparison_html(again, "x"));
  EXPECT_EQ(comparison_json(c), comparison_json(again));
}

TEST_F(CompareTwoVariants, JsonNamesTheBestAndTheDeltas) {
  const std::string json = comparison_json(c);
  EXPECT_NE(json.find("\"baseline\": \"a\""), std::string::npos);
  EXPECT_NE(json.find("\"best\": [\n"), std::string::npos);
  EXPECT_NE(json.find("\"improved\": 3"), std::string::npos);
  EXPECT_NE(json.find("\"reason\": \"not paired (counts differ: 3 vs 4)\""), std::string::npos);
}

}  // namespace
}  // namespace basinmesh::compare
