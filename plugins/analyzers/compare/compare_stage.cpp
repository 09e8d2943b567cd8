// analyzers.compare: the quality reports of a workflow's variants side by side, as an HTML page and its JSON twin.
#include "comparison_html.hpp"
#include "comparison_json.hpp"
#include "variant_comparison.hpp"

#include <basinmesh/atomic_file.hpp>
#include <basinmesh/plugin.hpp>

#include <filesystem>

namespace basinmesh::compare {
namespace {

bool is_html(const std::filesystem::path& path) { return path.extension() == ".html" || path.extension() == ".htm"; }

}  // namespace

class CompareAnalyzer final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("analyzers.compare", "Quality reports of two or more variants side by side")
        .describe(
            "Compares the variants of one workflow (the same mesh smoothed with other weights, say) so a person "
            "sees which wins: a table of every metric present in all reports (count, min, P1, P5, median, mean, "
            "P95, max) and every scalar, the best variant of each row marked in the metric's direction (higher "
            "for orthogonality, scaled Jacobian and hex fractions; lower for column tilt, corner-angle "
            "deviation, face non-orthogonality, node-to-horizon distance, inverted cells and cells under a "
            "scaled-Jacobian bound; none for other counts and volumes); per-element "
            "deltas against the baseline where the element counts agree (improved, worsened, unchanged, mean "
            "and largest gain and loss); and SVG histograms of orthogonality, scaled Jacobian and column tilt on "
            "the same bins for every variant. Writes one self-contained HTML page and, beside it, a JSON twin "
            "with the same stem. Variants are labelled by their producers: 'quality@cot.report' is 'cot', "
            "'quality_cot.report' is 'quality_cot', unless `labels` says otherwise.")
        .list_input<QualityReport>("reports", "the variants' reports, two or more")
        .path_param("path", "the .html page to write; the JSON twin goes beside it (same stem, .json)")
        .param<std::vector<std::string>>("labels", {},
                                         "a label per report, in the order of `reports` (empty: "
                                         "from the producers' names)")
        .param<std::string>("baseline", "", "the variant the paired deltas are measured against (empty: the first)");
  }

  void configure(const Params& params, ConfigureContext& ctx) override {
    if (params.has("path") && !is_html(params.path("path")))
      ctx.error("path", "expected an .html file, found '" + params.path("path").filename().string() + "'",
                "the page is HTML; its JSON twin is written beside it");
  }

  void run(RunContext& ctx) override {
    const auto reports = ctx.in_list<QualityReport>("reports");
    const auto labels = variant_labels(ctx.input_sources("reports"), ctx.params().strings("labels"));
    LabelledReports variants;
    for (std::size_t v = 0; v < reports.size(); ++v) variants.emplace_back(labels[v], reports[v].get());
    const Comparison c = compare_variants(variants, ctx.params().string("baseline"));

    const auto path = ctx.params().path("path");
    if (!is_html(path)) throw std::invalid_argument(path.string() + ": expected an .html extension");
    auto json_path = path;
    json_path.replace_extension(".json");
    AtomicFile::write(path, comparison_html(c, "Comparison of " + std::to_string(labels.size()) + " variants (" +
                                                   std::string(ctx.stage_id()) + ")"));
    AtomicFile::write(json_path, comparison_json(c));

    for (std::size_t v = 0; v < labels.size(); ++v)
      ctx.info(labels[v] + (v == c.baseline ? " (baseline)" : "") + ": best in " + std::to_string(c.wins[v]) + " of " +
               std::to_string(c.marked_rows) + " rows with a winner");
    ctx.info("wrote " + path.string() + " and " + json_path.filename().string() + ": " +
             std::to_string(c.metrics.size()) + " metrics, " + std::to_string(c.scalars.size()) + " scalars");
  }
};

}  // namespace basinmesh::compare

BASINMESH_PLUGIN(analyzers_compare, "1.0", basinmesh::compare::CompareAnalyzer)
