// AtomicFile: the target appears whole on commit or not at all, and a folder it had to make for
// the target does not outlive a failed write.
#include "test_support.hpp"

#include <basinmesh/atomic_file.hpp>

namespace basinmesh {
namespace {

TEST(AtomicFile, MakesTheMissingFolderAndCommitsWhole) {
  test::TempDir scratch;
  const auto target = scratch.path() / "new" / "sub" / "report.txt";
  {
    AtomicFile file(target);
    std::ofstream(file.temporary()) << "whole\n";
    EXPECT_FALSE(std::filesystem::exists(target));
    file.commit();
  }
  EXPECT_EQ(test::contents(target), "whole\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(target.parent_path()), {}), 1);  // no temporary
}

TEST(AtomicFile, AFailedWriteLeavesNeitherFileNorTheFoldersItMade) {
  test::TempDir scratch;
  std::filesystem::create_directories(scratch.path() / "kept");
  std::ofstream(scratch.path() / "kept" / "other.txt") << "a concurrent writer's\n";
  {
    AtomicFile file(scratch.path() / "new" / "sub" / "report.txt");
    std::ofstream(file.temporary()) << "half";
  }  // never committed
  {
    AtomicFile file(scratch.path() / "kept" / "report.txt");
    std::ofstream(file.temporary()) << "half";
  }
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "new"));
  EXPECT_EQ(test::contents(scratch.path() / "kept" / "other.txt"), "a concurrent writer's\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.path() / "kept"), {}), 1);
}

TEST(AtomicFile, BelowAFileTheCommitFailsNamingThePath) {
  test::TempDir scratch;
  std::ofstream(scratch.path() / "plain") << "a file, not a folder";
  AtomicFile file(scratch.path() / "plain" / "report.txt");
  std::ofstream(file.temporary()) << "lost";
  try {
    file.commit();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plain/report.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace basinmesh
