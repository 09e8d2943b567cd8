#pragma once
// Small value types shared by the data model. Plain arrays keep the layout
// contiguous and the ABI simple.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace basinmesh {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

// A named array of values attached to points, cells or faces: `components`
// values per entity (1 for a scalar, 3 for a vector), stored entity by entity.
struct NamedArray {
  std::string name;
  int components = 1;
  std::vector<double> values;

  [[nodiscard]] std::size_t size() const {
    return components > 0 ? values.size() / static_cast<std::size_t>(components) : 0;
  }
};

// Coordinate reference and units, carried as found: nothing is converted silently.
struct CoordinateSystem {
  std::string name;        // e.g. "Default"
  std::string projection;  // e.g. "Unknown", "UTM31"
  std::string datum;       // e.g. "WGS84"
  std::array<std::string, 3> axis_names{"X", "Y", "Z"};
  std::array<std::string, 3> axis_units{"m", "m", "m"};
  bool z_was_depth = false;  // the source stored depth (positive down); z is negated here
  // Eclipse MAPAXES: a point on the map Y axis, the origin, a point on the X axis; empty when absent.
  std::vector<double> map_axes;

  bool operator==(const CoordinateSystem&) const = default;
};

}  // namespace basinmesh
