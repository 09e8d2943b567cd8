#pragma once
// A comparison as JSON, the HTML page's twin for tests and scripts: variants,
// per metric the statistics per variant with the best variants of each
// statistic, the scalars, the paired deltas and the histograms' counts.
#include "variant_comparison.hpp"

#include <string>

namespace basinmesh::compare {

std::string comparison_json(const Comparison& comparison);

}  // namespace basinmesh::compare
