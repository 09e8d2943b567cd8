#pragma once
// Checks of a format's identify function on hand-written first bytes: every (file name, head) given
// must get the verdict wanted, the case named in the failure message.
#include <basinmesh/stage_descriptor.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace basinmesh::test {

struct FileHead {
  const char* file;
  std::string_view head;  // the file's first bytes
};

template <class Identify>
void expect_identification(const Identify& identify, Identification want, std::initializer_list<FileHead> cases) {
  for (const auto& c : cases)
    EXPECT_EQ(identify(std::filesystem::path(c.file), c.head), want)
        << c.file << " starting " << ::testing::PrintToString(std::string(c.head));
}

}  // namespace basinmesh::test
