// The bad-input corpus (tests/corpus/gocad/cases.yaml): every case is a ParseError whose text is exactly
// the case's `expected`, with the case's file name as the display name; read from a file, the message
// names the file.
#include "gocad_reader.hpp"
#include "parse_error.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string file, expected, content;
};

std::vector<Case> corpus() {
  const YAML::Node doc = YAML::LoadFile((fs::path(BASINMESH_SOURCE_DIR) / "tests/corpus/gocad/cases.yaml").string());
  std::vector<Case> cases;
  for (const auto& c : doc["cases"]) {
    std::string content;
    if (c["bytes"]) {
      const auto bytes = c["bytes"].as<YAML::Binary>();
      content.assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    } else {
      content = c["text"].as<std::string>();
    }
    cases.push_back({c["file"].as<std::string>(), c["expected"].as<std::string>(), std::move(content)});
  }
  return cases;
}

TEST(GocadCorpus, EveryCaseFailsWithItsExpectedMessage) {
  std::set<std::string> seen;
  for (const Case& c : corpus()) {
    EXPECT_TRUE(seen.insert(fs::path(c.file).stem().string()).second) << c.file << " twice";
    try {
      (void)gocad::parse_gocad(c.content, c.file);
      ADD_FAILURE() << c.file << " was read without error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.what(), c.expected) << c.file;
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.file << ": not a ParseError: " << e.what();
    }
  }
  EXPECT_GE(seen.size(), 35U);
  // The cases the brief names, at least.
  for (const auto* name : {"truncated", "missing_vertex", "letter_in_coordinate", "nan_coordinate", "inf_coordinate",
                           "atom_missing_vertex", "empty", "random_bytes", "unterminated_header"})
    EXPECT_TRUE(seen.count(name)) << name;
}

TEST(GocadCorpus, ReadingFromDiskNamesTheFile) {
  const test::TempDir dir("gocad-corpus");
  for (const Case& c : corpus()) {
    const fs::path path = dir / c.file;  // named as in the corpus
    test::write_text(path, c.content);
    try {
      (void)gocad::read_gocad(path);
      ADD_FAILURE() << c.file << ": no error";
    } catch (const ParseError& e) {
      // The same message, the display name replaced by the path.
      EXPECT_EQ(e.what(), path.string() + c.expected.substr(c.file.size())) << c.file;
    }
  }
  EXPECT_THROW((void)gocad::read_gocad(dir / "no such file.ts"), std::runtime_error);
}

}  // namespace
}  // namespace basinmesh
