// writers.quality: a quality report as JSON (every summary with its histogram) or CSV (a row per metric).
#include <basinmesh/atomic_file.hpp>
#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/plugin.hpp>

namespace basinmesh {

class QualityWriter final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("writers.quality", "A quality report as JSON or CSV")
        .describe(
            "JSON: the report's scalars and every metric's summary (count, min, max, mean, P1, P5, median, P95 and "
            "its fixed-bin histogram). CSV: one row per metric summary, for diffing two runs. The format follows "
            "the extension (.json or .csv).")
        .input<QualityReport>("report", "the report to write")
        .path_param("path", "the .json or .csv file to write (replaced whole, never left half-written)")
        .file_format({"basinmesh quality report", {".json", ".csv"}, nullptr});
  }

  void run(RunContext& ctx) override {
    const auto report = ctx.in<QualityReport>("report");
    const auto path = ctx.params().path("path");
    const std::string ext = path.extension().string();
    if (ext != ".json" && ext != ".csv")
      throw std::invalid_argument(path.string() + ": expected a .json or .csv extension, found '" + ext + "'");
    AtomicFile::write(path, ext == ".json" ? report->to_json() : report->to_csv());
    ctx.info("wrote " + path.string() + ": " + std::to_string(report->metrics.size()) + " metrics");
  }
};

}  // namespace basinmesh

BASINMESH_PLUGIN(quality_report, "1.0", basinmesh::QualityWriter)
