// The bad-input corpus: every tests/corpus/{irap,zmap,polygons}/<case>.<ext>
// gives exactly the ParseError in <case>.expected (the case's file name as the
// display name), and nothing else: no crash, no other exception.
#include "grid_test_support.hpp"

#include <algorithm>
#include <set>
#include <vector>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

// The parser a case goes to: by folder, then extension. Grids are triangulated too.
void parse_case(const fs::path& file, std::string_view bytes) {
  const auto folder = file.parent_path().filename().string();
  const auto ext = file.extension().string();
  const fs::path name = file.filename();
  if (folder == "irap" && ext == ".gri") {
    (void)triangulate_grid(parse_irap_binary(bytes, name));
  } else if (folder == "irap" && ext == ".fgr") {
    (void)triangulate_grid(parse_irap_ascii(bytes, name));
  } else if (folder == "zmap" && ext == ".zmap") {
    (void)triangulate_grid(parse_zmap(bytes, name));
  } else if (folder == "polygons" && ext == ".xyz") {
    (void)parse_polygons_xyz(bytes, name);
  } else if (folder == "polygons" && ext == ".csv") {
    (void)parse_polygons_csv(bytes, name);
  } else if (folder == "polygons" && ext == ".zmap") {
    (void)parse_zmap_polygons(bytes, name);
  } else {
    FAIL() << file << ": no reader for this folder and extension";
  }
}

std::vector<fs::path> cases() {
  std::vector<fs::path> result;
  for (const char* folder : {"irap", "zmap", "polygons"})
    for (const auto& entry : fs::directory_iterator(test::kSourceDir / "tests" / "corpus" / folder))
      if (entry.path().extension() != ".expected") result.push_back(entry.path());
  std::sort(result.begin(), result.end());
  return result;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

TEST(SurfaceGridCorpus, EveryCaseGivesItsExpectedMessage) {
  const auto all = cases();
  ASSERT_GE(all.size(), 60U);
  for (const auto& file : all) {
    SCOPED_TRACE(file.string());
    auto expected_file = file;
    expected_file.replace_extension(file.extension().string() + ".expected");
    ASSERT_TRUE(fs::exists(expected_file)) << "missing " << expected_file;
    const auto expected = trimmed(test::contents(expected_file));
    const auto bytes = test::contents(file);
    try {
      parse_case(file, bytes);
      ADD_FAILURE() << "no error; expected: " << expected;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.what(), expected);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ParseError: " << e.what();
    }
  }
}

TEST(SurfaceGridCorpus, EveryExpectedFileHasItsCase) {
  for (const char* folder : {"irap", "zmap", "polygons"})
    for (const auto& entry : fs::directory_iterator(test::kSourceDir / "tests" / "corpus" / folder)) {
      if (entry.path().extension() != ".expected") continue;
      auto input = entry.path();
      input.replace_extension();
      EXPECT_TRUE(fs::exists(input)) << entry.path() << " has no case";
    }
}

// Each cut of a valid file is either a valid file or a ParseError: never a crash or another exception.
TEST(SurfaceGridCorpus, EveryPrefixOfAValidFileFailsCleanly) {
  const std::string gri = test::contents(test::kSourceDir / "tests" / "corpus" / "irap" / "trailing_bytes.gri");
  const std::string valid = gri.substr(0, gri.size() - 3);
  ASSERT_NO_THROW((void)parse_irap_binary(valid, "valid.gri"));
  for (std::size_t n = 0; n < valid.size(); ++n) {
    try {
      (void)triangulate_grid(parse_irap_binary(std::string_view(valid).substr(0, n), "cut.gri"));
      ADD_FAILURE() << "a cut at " << n << " bytes parsed";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.gri:byte "), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace basinmesh
