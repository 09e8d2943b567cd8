// unfolders.harmonic: each horizon's fault lips sewn, then a mean-value flattening onto the model's box.
#include "harmonic_unfolding.hpp"

#include <basinmesh/plugin.hpp>

#include <chrono>

namespace basinmesh::unfolding {

enum class FaultPaths : std::uint8_t { shared, own };
const EnumChoices<FaultPaths>& fault_path_choices() {
  static const EnumChoices<FaultPaths> choices{{"shared", FaultPaths::shared}, {"own", FaultPaths::own}};
  return choices;
}

class HarmonicUnfolder final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("unfolders.harmonic", "Each horizon sewn along its faults and flattened one-to-one")
        .describe(
            "The two lips of every fault on a horizon are matched by normalised arc length (a vertex is "
            "inserted on one lip wherever only the other has one) and merged, so the horizon is one disk "
            "whose fault traces are interior paths. The disk is then flattened by Floater's mean-value "
            "embedding (positive weights from the 3D triangles) with its border on the model's xy box: the "
            "border vertices nearest the box corners go to the corners, the rest by 3D arc length between "
            "them. With a convex border and positive weights the map is one-to-one; every unfolded triangle "
            "is checked to keep its orientation. fault_paths: shared lays every trace of a fault on one curve, "
            "the mean of its free traces, the same on every horizon, so that one grid line follows the fault "
            "through the stack (the grid leans with a dipping fault, few cut cells); own keeps each horizon's "
            "free trace (columns stay vertical, the matcher places each horizon on its own). Faults that end "
            "inside a horizon are sewn from their tip, a fault that ends on another to it; holes are refused.")
        .input<BasinModel>("model", "horizons with every border edge tagged with its fault or boundary")
        .output<UnfoldedModel>("model", "every horizon in 2D, with its fault paths and its border")
        .choice_param("fault_paths", fault_path_choices(), FaultPaths::own,
                      "where each horizon's fault traces go in the unfolded plane");
  }

  void run(RunContext& ctx) override {
    const auto start = std::chrono::steady_clock::now();
    HarmonicSettings settings;
    settings.threads = ctx.threads();
    settings.shared_fault_paths = ctx.params().choice("fault_paths", fault_path_choices()) == FaultPaths::shared;
    const auto model = ctx.in<BasinModel>("model");
    auto unfolded = unfold_harmonic(model, settings, [&](double f) {
      ctx.check_cancelled();
      ctx.progress(f);
    });
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ctx.info(std::to_string(unfolded.horizons.size()) + " horizons unfolded (" + counts(unfolded) + ") in " +
             std::to_string(static_cast<long>(ms)) + " ms");
    ctx.out("model", std::move(unfolded));
  }
};

}  // namespace basinmesh::unfolding

BASINMESH_PLUGIN(unfolders_harmonic, "1.0", basinmesh::unfolding::HarmonicUnfolder)
