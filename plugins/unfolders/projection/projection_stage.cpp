// unfolders.projection: each horizon's fault lips sewn, then its plan view with the fault gaps closed.
#include <harmonic_unfolding.hpp>

#include <basinmesh/plugin.hpp>

namespace basinmesh::unfolding {

class ProjectionUnfolder final : public Stage {
 public:
  static StageDescriptor describe() {
    return StageDescriptor("unfolders.projection", "Each horizon sewn along its faults and seen from above")
        .describe(
            "For horizons single-valued in xy, as layer-cake basins are. The lips of every fault are sewn as "
            "unfolders.harmonic does; then every triangle edge is laid as close as it can be (least squares) to "
            "its own 3D edge seen from above, the border where it stands on the model's xy box. Where no fault "
            "cuts this is the projection itself, uv = xy: a grid laid in uv stands at the same plan position on "
            "every horizon, so the columns are vertical wherever the box sides are. Across a fault the sewn lips "
            "take one position and the gap (the heave) is closed by stretching the triangles around it, spread "
            "harmonically. Unlike the mean-value flattening the map is not one-to-one by construction: every "
            "unfolded triangle is checked to keep its orientation, and a horizon that folds over itself seen "
            "from above, or a gap too wide for its neighbours to close, is refused with where.")
        .input<BasinModel>("model", "horizons with every border edge tagged with its fault or boundary")
        .output<UnfoldedModel>("model", "every horizon in 2D, with its fault paths and its border");
  }

  void run(RunContext& ctx) override {
    HarmonicSettings settings;
    settings.threads = ctx.threads();
    settings.projection = true;
    auto unfolded = unfold_harmonic(ctx.in<BasinModel>("model"), settings, [&](double f) {
      ctx.check_cancelled();
      ctx.progress(f);
    });
    ctx.info(std::to_string(unfolded.horizons.size()) + " horizons projected (" + counts(unfolded) + ")");
    ctx.out("model", std::move(unfolded));
  }
};

}  // namespace basinmesh::unfolding

BASINMESH_PLUGIN(unfolders_projection, "1.0", basinmesh::unfolding::ProjectionUnfolder)
