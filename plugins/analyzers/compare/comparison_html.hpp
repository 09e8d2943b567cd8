#pragma once
// A comparison as one self-contained HTML5 page: the table of every metric and
// scalar per variant (best cells marked), the paired deltas and an inline SVG
// histogram per distribution metric. No external assets, no timestamps.
#include "variant_comparison.hpp"

#include <string>
#include <string_view>

namespace basinmesh::compare {

// Text safe inside HTML and SVG elements and attribute values.
std::string escape_html(std::string_view text);

// %.6g (or `digits` significant digits), and "n/a" for a value a report could not give (NaN).
std::string format_number(double value, int digits = 6);

// One histogram as an <svg> element: a step outline per variant (class
// "series", data-variant its label), a legend, bin ticks and axis labels.
std::string histogram_svg(const MetricComparison& metric, const std::vector<std::string>& labels);

std::string comparison_html(const Comparison& comparison, std::string_view title);

}  // namespace basinmesh::compare
