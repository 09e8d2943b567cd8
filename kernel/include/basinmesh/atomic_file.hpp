#pragma once
// Writes a file so that a failure never leaves half of it: the data goes to a
// temporary beside the target, which replaces the target only on commit().
// A missing target folder is created, and removed again when nothing is committed.
#include <basinmesh/export.hpp>

#include <filesystem>
#include <string_view>
#include <vector>

namespace basinmesh {

class BASINMESH_API AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary unless committed

  // Where to write (in the target's folder, so the rename stays on one file system).
  [[nodiscard]] const std::filesystem::path& temporary() const { return temporary_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  // Renames the temporary onto the target; throws when the temporary is missing.
  void commit();
  // The whole of `text` as the target, through a temporary; throws "PATH: cannot write".
  static void write(const std::filesystem::path& target, std::string_view text);

 private:
  std::filesystem::path target_, temporary_;
  std::vector<std::filesystem::path> created_;  // folders this writer made, innermost first
  bool committed_ = false;
};

}  // namespace basinmesh
