#pragma once
// unfolders.harmonic: every horizon sewn along its faults, then flattened by a
// mean-value embedding onto the model's xy box, its border by arc length
// between the box corners. With shared fault paths every fault's trace is
// laid on one curve (the mean of its traces), the same on every horizon, so
// one grid line can follow it through the whole stack.
#include <basinmesh/data/unfolded_model.hpp>

#include <functional>
#include <memory>

namespace basinmesh::unfolding {

struct HarmonicSettings {
  bool shared_fault_paths = false;
};

using Progress = std::function<void(double)>;

UnfoldedModel unfold_harmonic(const std::shared_ptr<const BasinModel>& model, const HarmonicSettings& settings,
                              const Progress& progress = {});

}  // namespace basinmesh::unfolding
