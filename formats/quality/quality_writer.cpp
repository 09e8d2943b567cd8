// writers.quality: a quality report as JSON (every summary with its histogram) or CSV (a row per metric).
#include <basinmesh/atomic_file.hpp>
#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>

namespace basinmesh {

StageDescriptor quality_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.quality", "A quality report as JSON or CSV",
             "JSON: the report's scalars and every metric's summary (count, min, max, mean, P1, P5, median, P95 and "
             "its fixed-bin histogram). CSV: one row per metric summary, for diffing two runs. The format follows "
             "the extension (.json or .csv).",
             "the .json or .csv file", {"basinmesh quality report", {".json", ".csv"}, nullptr})
      .input<QualityReport>("report", "the report to write");
}

std::string quality_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  const auto report = ctx.in<QualityReport>("report");
  const std::string ext = path.extension().string();
  if (ext != ".json" && ext != ".csv")
    throw std::invalid_argument(path.string() + ": expected a .json or .csv extension, found '" + ext + "'");
  AtomicFile::write(path, ext == ".json" ? report->to_json() : report->to_csv());
  return std::to_string(report->metrics.size()) + " metrics";
}

using QualityWriter = WriterOf<quality_writer_descriptor, quality_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(quality_report, "1.0", basinmesh::QualityWriter)
