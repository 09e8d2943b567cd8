#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/json_writer.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace basinmesh {
namespace {

// Nearest-rank percentile of sorted values.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

}  // namespace

MetricSummary QualityReport::summarize(const std::vector<double>& values, double low, double high, int bins) {
  MetricSummary s;
  s.count = values.size();
  s.histogram_low = low;
  s.histogram_high = high;
  s.histogram.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
  if (values.empty()) return s;
  std::vector<double> sorted(values);
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  double sum = 0;
  for (double v : sorted) sum += v;  // sorted order: the same sum whatever produced the values
  s.mean = sum / static_cast<double>(sorted.size());
  s.p1 = percentile(sorted, 1);
  s.p5 = percentile(sorted, 5);
  s.median = percentile(sorted, 50);
  s.p95 = percentile(sorted, 95);
  const double width = (high - low) / static_cast<double>(s.histogram.size());
  for (double v : sorted) {
    auto bin = static_cast<std::int64_t>(std::floor((v - low) / width));
    bin = std::clamp<std::int64_t>(bin, 0, static_cast<std::int64_t>(s.histogram.size()) - 1);
    ++s.histogram[static_cast<std::size_t>(bin)];
  }
  return s;
}

std::string QualityReport::to_json() const {
  JsonWriter w;
  w.begin_object().key("subject").value(subject).key("scalars").begin_object();
  for (const auto& [k, v] : scalars) w.key(k).value(v);
  w.end_object().key("metrics").begin_array();
  for (const auto& m : metrics) {
    const auto& s = m.summary;
    w.begin_object().key("name").value(m.name).key("unit").value(m.unit);
    w.key("count").value(s.count).key("min").value(s.min).key("max").value(s.max);
    w.key("mean").value(s.mean).key("p1").value(s.p1).key("p5").value(s.p5).key("median").value(s.median);
    w.key("p95").value(s.p95);
    w.key("histogram").begin_object().key("low").value(s.histogram_low).key("high").value(s.histogram_high);
    w.key("counts").begin_array();
    for (auto c : s.histogram) w.value(c);
    w.end_array().end_object().end_object();
  }
  w.end_array().end_object();
  return w.str() + "\n";
}

std::string QualityReport::to_csv() const {
  std::ostringstream out;
  out << "metric,unit,count,min,p1,p5,median,p95,mean,max\n";
  for (const auto& m : metrics) {
    const auto& s = m.summary;
    out << m.name << ',' << m.unit << ',' << s.count << ',' << JsonWriter::number(s.min) << ','
        << JsonWriter::number(s.p1) << ',' << JsonWriter::number(s.p5) << ',' << JsonWriter::number(s.median) << ','
        << JsonWriter::number(s.p95) << ',' << JsonWriter::number(s.mean) << ',' << JsonWriter::number(s.max) << '\n';
  }
  return out.str();
}

}  // namespace basinmesh
