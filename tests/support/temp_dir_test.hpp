#pragma once
// A GoogleTest fixture base with a TempDir of its own for each test, named after the test.
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

namespace basinmesh::test {

// "<suite>-<test>" of the test that runs now ("test" outside one).
inline std::string current_test_label() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return info == nullptr ? "test" : std::string(info->test_suite_name()) + "-" + info->name();
}

class TempDirTest : public ::testing::Test {
 protected:
  // The names of the files and folders directly in dir_.
  [[nodiscard]] std::set<std::string> files() const { return temp_.file_names(); }

  TempDir temp_{current_test_label()};
  const std::filesystem::path dir_ = temp_.path();
};

}  // namespace basinmesh::test
