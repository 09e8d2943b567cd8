#pragma once
// Gmsh MSH 4.1 (ASCII or binary) for volume meshes: what formats/gmsh/README.md
// describes. Layers become volume entities with physical groups `layer_<v>`,
// tagged faces surface entities with physical groups named after
// face_tag_names; other cell and point arrays $ElementData / $NodeData.
#include <basinmesh/data/volume_mesh.hpp>
#include <basinmesh/stage_descriptor.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh {

// The surface physical group of faces without a tag (face_tag -1): Gmsh and meshio
// expect every element in a group, so they get one, and reading maps it back.
inline constexpr std::string_view kUntaggedFaces = "untagged_faces";

struct MshWriteOptions {
  bool data = true;     // point and cell arrays as $NodeData / $ElementData
  bool binary = false;  // binary MSH 4.1 (little-endian, 8-byte size_t), as Gmsh writes it
  int threads = 1;      // ASCII numbers formatted side by side (the same bytes)
};

struct MshWriteSummary {
  std::size_t volume_entities = 0, surface_entities = 0, physical_groups = 0;
  std::uint64_t bytes = 0;
};

// Writes a temporary beside `path` and renames it. An inconsistent mesh throws
// std::invalid_argument before anything is written; an I/O failure
// std::runtime_error naming the file. Either way no file is left behind.
MshWriteSummary write_msh(const VolumeMesh& mesh, const std::filesystem::path& path,
                          const MshWriteOptions& options = {});

// What the reader saw beyond the mesh itself, for the stage's log.
struct MshReadNotes {
  std::size_t skipped_points = 0, skipped_lines = 0;  // 0D and 1D elements (not part of a VolumeMesh)
  std::vector<std::string> messages;                  // sections ignored and why
};

// MSH 4.1 ASCII or binary text -> VolumeMesh. Volume physical groups named `layer_<v>`
// give the cell array `layer`; other volume groups the cell array `physical`
// (the group's tag, 0 for none). Surface elements give the tagged faces.
// Throws ParseError ("name:line: expected X, found Y").
VolumeMesh parse_msh(std::string_view text, const std::filesystem::path& name, MshReadNotes* notes = nullptr);
VolumeMesh read_msh(const std::filesystem::path& path, MshReadNotes* notes = nullptr);

Identification identify_msh(const std::filesystem::path& path, std::string_view head);

}  // namespace basinmesh
