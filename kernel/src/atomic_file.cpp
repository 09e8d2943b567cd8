#include <basinmesh/atomic_file.hpp>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace basinmesh {
namespace {
std::atomic<unsigned> counter{0};
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  // Hidden, and unique per process and writer, so concurrent writers never collide.
  std::string name = ".";  // appended piecewise: gcc 12 -O3 warns falsely (-Wrestrict) on a chain of +
  name += target_.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += ".";
  name += std::to_string(counter++);
  temporary_ = target_.parent_path() / name;
  // A missing folder is made (out/report.html in a fresh checkout) and, if nothing is committed,
  // removed again; failing that, writing the temporary fails and names the path.
  std::error_code ec;
  for (auto folder = target_.parent_path(); !folder.empty() && !std::filesystem::exists(folder, ec);
       folder = folder.parent_path()) {
    created_.push_back(folder);
    if (folder == folder.parent_path()) break;
  }
  std::filesystem::create_directories(target_.parent_path(), ec);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
  // Innermost first, and only while empty: a concurrent writer's files in a shared new folder stay.
  for (const auto& folder : created_)
    if (!std::filesystem::remove(folder, ec)) break;
}

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw std::runtime_error("cannot write " + target_.string() + ": " + ec.message());
  committed_ = true;
}

void AtomicFile::write(const std::filesystem::path& target, std::string_view text) {
  AtomicFile file(target);
  {
    std::ofstream out(file.temporary(), std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(target.string() + ": cannot write");
  }
  file.commit();
}

}  // namespace basinmesh
