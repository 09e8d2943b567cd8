// The GOCAD stages: readers.gocad (TSurf .ts, Model3d .ml), writers.tsurf and
// builders.model (a model from separately read surfaces with given roles).
#include "gocad_reader.hpp"
#include "model_builder.hpp"
#include "tsurf_writer.hpp"

#include <basinmesh/file_stages.hpp>
#include <basinmesh/plugin.hpp>
#include <basinmesh/strings.hpp>

#include <string>
#include <vector>

namespace basinmesh {

class ModelBuilder final : public Stage {
 public:
  static StageDescriptor describe();
  void configure(const Params& params, ConfigureContext& ctx) override;
  void run(RunContext& ctx) override;
};

enum class UntaggedBorders : std::uint8_t { error, keep };
const EnumChoices<UntaggedBorders>& untagged_border_choices() {
  static const EnumChoices<UntaggedBorders> choices{{"error", UntaggedBorders::error}, {"keep", UntaggedBorders::keep}};
  return choices;
}

StageDescriptor gocad_reader_descriptor() {
  return FileReader::descriptor(
             "readers.gocad", "A GOCAD TSurf (.ts) or Model3d (.ml) file as a basin model, z up",
             "Reads one or several TSurf objects, or a Model3d with its embedded TSurfs. ZPOSITIVE Depth is "
             "negated so that z is elevation (crs.z_was_depth records it); units and CRS are kept as found. "
             "Roles: a Model3d TFACE type containing 'fault' makes a fault, 'boundary' a boundary, anything "
             "else a horizon (a lone .ts uses GEOLOGICAL_TYPE the same way). Boundary parts lying flat at the "
             "model's top or bottom and spanning it become the first or last horizon; horizons are ordered by "
             "area-weighted mean elevation, highest first. Every border edge is tagged with the other surface "
             "it lies on: both end points at its vertices (to 1e-9 of the model's diagonal), else its end points "
             "and middle on its triangles within contact_tolerance of the edge's length (an unsealed contact; "
             "a horizon vertex whose border lies on one surface is then moved onto it, and the largest gap "
             "closed is reported). With boundary surfaces, a horizon border edge on no surface is an error "
             "naming the horizon and the place. PVRTX/PATOM "
             "values become vertex arrays; ATOMs stay distinct vertices; TFACE parts become face_part.",
             "the .ts or .ml file", {"GOCAD TSurf / Model3d", {".ts", ".ml"}, &gocad::identify_gocad})
      .output<BasinModel>("model", "the surfaces: horizons top to bottom, faults, boundaries, border edges tagged")
      .param<double>("contact_tolerance", gocad::kContactTolerance,
                     "how far a border edge may stand off the surface it lies on, times its length")
      .range(0.0, 0.5)
      .choice_param("untagged_borders", untagged_border_choices(), UntaggedBorders::error,
                    "a model with boundary surfaces whose horizon has a border edge on no surface: error "
                    "(the place is named), or keep (a partial model)");
}

std::string gocad_reader_read(RunContext& ctx, const std::filesystem::path& path) {
  gocad::GocadReadReport report;
  const double contact_tolerance = ctx.params().real("contact_tolerance");
  auto model = gocad::read_gocad(path, &report, contact_tolerance);
  if (ctx.params().choice("untagged_borders", untagged_border_choices()) == UntaggedBorders::error)
    gocad::check_contacts(model, report, path, contact_tolerance);
  ctx.check_cancelled();
  for (const auto& w : report.warnings) ctx.warn(w);
  auto summary = gocad::describe_read(model, report);
  ctx.out("model", std::move(model));
  return summary;
}

StageDescriptor t_surf_writer_descriptor() {
  return FileWriter::descriptor(
             "writers.tsurf", "Surfaces of a basin model as GOCAD TSurf 1 objects in one .ts file",
             "One TSurf object per surface (horizons top to bottom, faults, boundaries), or the one named by "
             "'surface'. HEADER name and basinmesh_role/basinmesh_model keys (GOCAD keeps unknown header keys), "
             "the CRS block with ZPOSITIVE as the source had it (depth written as depth again), "
             "GEOLOGICAL_TYPE, PROPERTIES/ESIZES and PVRTX when the surface has vertex arrays, one TFACE per "
             "part, VRTX/TRGL, END. Numbers in shortest round-trip form: readers.gocad reads the file back "
             "with the same vertices bit for bit, triangles, arrays, names, roles and order.",
             "the .ts file", {"GOCAD TSurf", {".ts"}, nullptr})
      .input<BasinModel>("model", "the basin model to write")
      .param<std::string>("surface", "", "the name of the one surface to write; empty: every surface");
}

std::string t_surf_writer_write(RunContext& ctx, const std::filesystem::path& path) {
  auto model = ctx.in<BasinModel>("model");
  const auto& surface = ctx.params().string("surface");
  gocad::write_tsurf(*model, path, surface);
  std::size_t count = 0, vertices = 0, triangles = 0;
  for (auto role : {SurfaceRole::horizon, SurfaceRole::fault, SurfaceRole::boundary})
    for (const auto& s : model->surfaces(role))
      if (surface.empty() || s.name == surface) {
        ++count;
        vertices += s.mesh.n_vertices();
        triangles += s.mesh.n_faces();
      }
  return std::to_string(count) + " TSurf objects, " + std::to_string(vertices) + " vertices, " +
         std::to_string(triangles) + " triangles, ZPOSITIVE " + (model->crs.z_was_depth ? "Depth" : "Elevation");
}

StageDescriptor ModelBuilder::describe() {
  return StageDescriptor("builders.model", "A basin model from separately read surfaces whose roles the workflow gives")
      .describe(
          "Merges the surfaces of every input model (e.g. one readers.gocad per .ts file); roles[i] is the "
          "role of every surface of input i. Horizons keep the order of the inputs, which is top to bottom. "
          "The CRS is the first input's; inputs in other units are an error. Border edges are tagged "
          "geometrically, as readers.gocad does.")
      .list_input<BasinModel>("models", "the inputs, in order")
      .output<BasinModel>("model", "the merged model, border edges tagged")
      .required_param<std::vector<std::string>>("roles", "one role per input, in order")
      .choices({"horizon", "fault", "boundary"})
      .items(1, SIZE_MAX)
      .param<std::string>("name", "", "the model's name; empty: the first input's");
}

void ModelBuilder::configure(const Params& params, ConfigureContext& ctx) {
  if (params.has("roles") && params.strings("roles").empty()) ctx.error("roles", "give one role per input model");
}

void ModelBuilder::run(RunContext& ctx) {
  const auto inputs = ctx.in_list<BasinModel>("models");
  const auto sources = ctx.input_sources("models");
  const auto& role_names = ctx.params().strings("roles");
  if (role_names.size() != inputs.size())
    throw std::runtime_error("roles lists " + std::to_string(role_names.size()) + " roles for " +
                             std::to_string(inputs.size()) + " connected models: one role per input, in order");
  std::vector<const BasinModel*> models;
  std::vector<SurfaceRole> roles;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    models.push_back(inputs[i].get());
    roles.push_back(gocad::parse_role(role_names[i]));
  }
  gocad::BuildReport report;
  auto model = gocad::build_model(models, roles, ctx.params().string("name"), &report);
  for (const auto& w : report.warnings) ctx.warn(w);
  std::string m = "built '" + model.name + "' from " + std::to_string(inputs.size()) +
                  " inputs: " + std::to_string(model.horizons.size()) + " horizons, " +
                  std::to_string(model.faults.size()) + " faults, " + std::to_string(model.boundaries.size()) +
                  " boundaries; horizon border edges " + std::to_string(report.borders.tagged[0]) + " tagged / " +
                  std::to_string(report.borders.untagged[0]) + " untagged";
  std::vector<std::string> named;
  for (std::size_t i = 0; i < inputs.size() && i < sources.size(); ++i)
    named.push_back(sources[i] + " as " + role_names[i]);
  if (!named.empty()) m += "; " + join(named, ", ");
  ctx.info(m);
  ctx.progress(1.0);
  ctx.out("model", std::move(model));
}

using GocadReader = ReaderOf<gocad_reader_descriptor, gocad_reader_read>;
using TSurfWriter = WriterOf<t_surf_writer_descriptor, t_surf_writer_write>;

}  // namespace basinmesh

BASINMESH_PLUGIN(gocad, "1.0", basinmesh::GocadReader, basinmesh::TSurfWriter, basinmesh::ModelBuilder)
