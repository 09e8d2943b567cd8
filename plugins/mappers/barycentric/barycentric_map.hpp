#pragma once
// mappers.barycentric: every grid node back to 3D through its horizon's
// unfolding: point location, then barycentric interpolation of the located
// triangle's own 3D corners. A node that fault walls cut gets one copy per
// side, each evaluated in a triangle of its side, so each lip gets its own.
#include <basinmesh/data/grid_stack.hpp>

namespace basinmesh::mapping {

struct MapSettings {
  bool align_pillars = true;  // slide split copies along their lips onto one pillar line per node
  int threads = 1;            // horizons mapped at once
};

struct MapReport {
  std::size_t nodes = 0;
  std::size_t split = 0;    // extra copies
  std::size_t aligned = 0;  // copies slid onto their node's pillar
  double largest_slide = 0;
};

// Throws std::invalid_argument naming a node that lies outside its horizon.
GridStack map_to_3d(const GridStack& grids, const MapSettings& settings, MapReport& report);

}  // namespace basinmesh::mapping
