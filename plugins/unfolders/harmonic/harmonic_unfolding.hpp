#pragma once
// unfolders.harmonic: every horizon sewn along its faults, then flattened by a
// mean-value embedding onto the model's xy box, its border by arc length
// between the box corners. With shared fault paths every fault's trace is
// laid on one curve (the mean of its traces), the same on every horizon, so
// one grid line can follow it through the whole stack.
#include <basinmesh/data/unfolded_model.hpp>

#include <functional>
#include <memory>
#include <string>

namespace basinmesh::unfolding {

struct HarmonicSettings {
  bool shared_fault_paths = false;
  // unfolders.projection: each horizon's plan view, its fault gaps closed (projected_embedding.hpp),
  // its border where it stands on the box, instead of the mean-value flattening.
  bool projection = false;
  int threads = 1;  // horizons flattened at once
};

using Progress = std::function<void(double)>;

UnfoldedModel unfold_harmonic(const std::shared_ptr<const BasinModel>& model, const HarmonicSettings& settings,
                              const Progress& progress = {});

// "T triangles, P fault paths" over every horizon, for the stages' logs.
std::string counts(const UnfoldedModel& unfolded);

}  // namespace basinmesh::unfolding
