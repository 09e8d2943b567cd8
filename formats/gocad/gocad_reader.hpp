#pragma once
// readers.gocad as plain functions: a GOCAD TSurf (.ts, one or several
// objects) or Model3d (.ml) file -> BasinModel, z up, roles from the model,
// horizons top to bottom, every border edge tagged with what it lies on.
#include "border_tags.hpp"

#include <basinmesh/data/basin_model.hpp>
#include <basinmesh/stage_descriptor.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh::gocad {

// What was read, for ctx.info() and for tests.
struct GocadReadReport {
  bool model3d = false;
  std::size_t objects = 0, vertices = 0, atoms = 0, triangles = 0, parts = 0;
  std::size_t model_faces = 0, key_triangles_found = 0, regions = 0, layers = 0;
  // Vertices copied so that a triangle OpenMesh could not attach (a non-manifold edge or
  // vertex, a flipped neighbour) still enters the surface; 0 on the ringmesh models.
  std::size_t split_vertices = 0;
  std::vector<std::string> promoted;  // box top and bottom made the first and last horizons
  BorderTagCounts borders;
  std::vector<std::string> warnings;
};

// A surface's role from a GOCAD geological type: *fault* -> fault, *boundary* -> boundary,
// anything else (top, none, unconformity, intraformational, ...) -> horizon.
SurfaceRole role_of_geological_type(std::string_view type);

// contact_tolerance as tag_borders() takes it.
BasinModel parse_gocad(std::string_view text, const std::filesystem::path& name, GocadReadReport* report = nullptr,
                       double contact_tolerance = kContactTolerance);
BasinModel read_gocad(const std::filesystem::path& path, GocadReadReport* report = nullptr,
                      double contact_tolerance = kContactTolerance);

// A model with boundary surfaces has its horizons' borders on a fault or on the box everywhere: a horizon
// border edge on no surface is a gap or a missing surface, refused here (std::runtime_error naming the
// horizon and the place) rather than left to the unfolding, which cannot close such a border.
void check_contacts(const BasinModel& model, const GocadReadReport& report, const std::filesystem::path& path,
                    double contact_tolerance = kContactTolerance);

// One paragraph for the "read PATH: ..." line: counts per role, border tags, units and CRS.
std::string describe_read(const BasinModel& model, const GocadReadReport& report);

// The cheap look at the first bytes: yes on a TSurf or Model3d signature, no on another
// GOCAD object (PLine, VSet, TSolid, ...), unknown otherwise (the extension decides).
Identification identify_gocad(const std::filesystem::path& path, std::string_view head);

}  // namespace basinmesh::gocad
