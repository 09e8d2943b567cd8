#pragma once
// Shared by the surface_grids tests: where the real data and the corpus are,
// and the temporary folder (TempDir, from tests/support).
#include "irap.hpp"
#include "parse_error.hpp"
#include "polygons.hpp"
#include "zmap.hpp"

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace basinmesh::test {

inline const std::filesystem::path kSourceDir = BASINMESH_SOURCE_DIR;
inline const std::filesystem::path kXtgeoDir = std::filesystem::path(BASINMESH_SHARED_DIR) / "data" / "xtgeo";

#define SKIP_WITHOUT_SHARED_DATA()                                                    \
  if (!std::filesystem::exists(::basinmesh::test::kXtgeoDir / "01_topreek_rota.gri")) \
  GTEST_SKIP() << "needs ../shared/data: absent"

}  // namespace basinmesh::test
