#pragma once
// GoogleTest helpers shared by the mesh-file tests: bit-exact mesh comparison and the bad-input
// corpus runner; the temporary folder per test (TempDirTest) comes from tests/support.
#include "temp_dir_test.hpp"

#include <gtest/gtest.h>
#include <basinmesh/data/volume_mesh.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace basinmesh::test {

namespace fs = std::filesystem;

// Captures stdout and stderr while it lives (gtest's capture), restoring them even when a test
// fails or throws in between: what a reader printed, which should be nothing.
class CapturedOutput {
 public:
  CapturedOutput() {
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
  }
  CapturedOutput(const CapturedOutput&) = delete;
  CapturedOutput& operator=(const CapturedOutput&) = delete;
  ~CapturedOutput() {
    if (!done_) (void)finish();
  }
  // stdout and stderr joined.
  std::string finish() {
    done_ = true;
    auto out = ::testing::internal::GetCapturedStdout();
    return out + ::testing::internal::GetCapturedStderr();
  }

 private:
  bool done_ = false;
};

// Same bits (NaN equals NaN of the same pattern): what "bit-exact" means for a round trip.
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

inline void expect_same_arrays(const std::vector<NamedArray>& a, const std::vector<NamedArray>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name) << what;
    EXPECT_EQ(a[i].components, b[i].components) << what << " " << a[i].name;
    EXPECT_TRUE(same_bits(a[i].values, b[i].values)) << what << " " << a[i].name;
  }
}

// Connectivity identical, points and arrays bit for bit, faces and their tags identical.
inline void expect_same_mesh(const VolumeMesh& got, const VolumeMesh& want, bool arrays = true) {
  EXPECT_TRUE(same_bits(got.points, want.points)) << "points differ";
  EXPECT_EQ(got.cell_types, want.cell_types);
  EXPECT_EQ(got.offsets, want.offsets);
  EXPECT_EQ(got.connectivity, want.connectivity);
  EXPECT_EQ(got.face_offsets, want.face_offsets);
  EXPECT_EQ(got.face_connectivity, want.face_connectivity);
  EXPECT_EQ(got.face_tag, want.face_tag);
  EXPECT_EQ(got.face_tag_names, want.face_tag_names);
  if (arrays) {
    expect_same_arrays(got.point_data, want.point_data, "point data");
    expect_same_arrays(got.cell_data, want.cell_data, "cell data");
  }
}

inline fs::path corpus_dir(const std::string& format) {
  return fs::path(BASINMESH_SOURCE_DIR) / "tests/corpus" / format;
}

inline std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// Runs `read` on every case of tests/corpus/<format> with extension `ext`: each must throw
// an exception whose message is the case's .expected text. Returns the number of cases.
inline std::size_t run_corpus(const std::string& format, const std::string& ext,
                              const std::function<void(const fs::path&)>& read) {
  std::vector<fs::path> cases;
  for (const auto& entry : fs::directory_iterator(corpus_dir(format)))
    if (entry.path().extension() == ext) cases.push_back(entry.path());
  std::sort(cases.begin(), cases.end());
  for (const auto& c : cases) {
    const auto expected_file = fs::path(c).replace_extension(".expected");
    SCOPED_TRACE(c.filename().string());
    if (!fs::exists(expected_file)) {
      ADD_FAILURE() << "missing " << expected_file;
      continue;
    }
    const auto expected = trimmed(contents(expected_file));
    try {
      read(c);
      ADD_FAILURE() << c.filename() << " was read without an error; expected: " << expected;
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  return cases.size();
}

}  // namespace basinmesh::test
