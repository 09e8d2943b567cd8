#pragma once
// A volume mesh with cavities left for a filler (fillers.*): what an assembler could not fill
// with its own cells, bounded by facets, polygons of the mesh's points (the faces of the cells
// around, the horizons, the faults and the box sides there). A filler meshes each cavity with
// cells whose faces on the facets it may subdivide but whose boundary it must keep, so that the
// result is conforming; the assembler has checked its own cells, the filler checks its own.
#include <basinmesh/data/volume_mesh.hpp>

#include <array>
#include <memory>

namespace basinmesh {

struct CavityFacet {
  std::vector<std::int64_t> polygon;  // point ids; a horizon facet counter-clockwise seen from above
  std::int32_t tag = -1;              // its face tag (horizon, fault, box side); -1 on a face shared with a cell
  bool emit = false;                  // whether the filler writes its tagged faces (else a cell beside it does)
  std::int32_t horizon = -1;          // a horizon facet with a cavity below it: that layer (= horizon index), and
  std::int32_t block = -1;            // the fault block there: the cells below it take both as their labels
  // The layers whose cavities it bounds (-1: none): each layer's cavities alone are closed by the
  // facets that name it, a smaller surface a filler may fall back to.
  std::array<std::int32_t, 2> layers{-1, -1};
};

class BASINMESH_API UnfilledMesh : public DataOf<UnfilledMesh> {
 public:
  static constexpr std::string_view kTypeName = "basinmesh.UnfilledMesh@1";

  std::shared_ptr<const VolumeMesh> mesh;  // every cell outside the cavities, cell arrays layer and block first
  std::vector<CavityFacet> facets;         // empty: nothing to fill
};

}  // namespace basinmesh
