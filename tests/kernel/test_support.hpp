#pragma once
// Shared helpers of the kernel tests: the test plugins' folders; the temporary folder (TempDir) and
// contents() come from tests/support/temp_dir.hpp.
#include "temp_dir.hpp"

#include <basinmesh/session.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace basinmesh::test {

// Folders fixed when the tests were configured (see tests/CMakeLists.txt).
inline const std::filesystem::path kSourceDir = BASINMESH_SOURCE_DIR;
inline const std::filesystem::path kSharedDir = BASINMESH_SHARED_DIR;

inline std::filesystem::path test_plugins(const std::string& folder) {
  return std::filesystem::path(BASINMESH_TEST_PLUGIN_DIR) / folder;
}

}  // namespace basinmesh::test
