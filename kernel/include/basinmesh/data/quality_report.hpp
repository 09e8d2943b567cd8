#pragma once
// Per-element metrics and their summaries, serialisable to JSON and CSV.
#include <basinmesh/data/data.hpp>

#include <map>
#include <string>
#include <vector>

namespace basinmesh {

struct MetricSummary {
  std::size_t count = 0;
  double min = 0, max = 0, mean = 0, p1 = 0, p5 = 0, median = 0, p95 = 0;
  double histogram_low = 0, histogram_high = 1;
  std::vector<std::size_t> histogram;  // fixed bins over [histogram_low, histogram_high]
};

struct Metric {
  std::string name;            // e.g. "scaled_jacobian.hexahedron"
  std::string unit;            // "", "deg", "m"
  std::vector<double> values;  // per element
  MetricSummary summary;
};

class BASINMESH_API QualityReport : public DataOf<QualityReport> {
 public:
  static constexpr std::string_view kTypeName = "basinmesh.QualityReport@1";

  std::string subject;                    // what was measured (stage id of the mesh)
  std::map<std::string, double> scalars;  // counts, fractions, volumes
  std::vector<Metric> metrics;

  // Fills metric.summary from metric.values (fixed bins over [low, high]).
  static MetricSummary summarize(const std::vector<double>& values, double low, double high, int bins);
  [[nodiscard]] std::string to_json() const;
  [[nodiscard]] std::string to_csv() const;  // one row per metric summary
};

}  // namespace basinmesh
