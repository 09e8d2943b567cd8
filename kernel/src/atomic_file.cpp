#include <basinmesh/atomic_file.hpp>

#include <atomic>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace basinmesh {
namespace {
std::atomic<unsigned> counter{0};
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  // A missing folder is made (out/report.html in a fresh checkout); failing that, writing fails.
  std::error_code ec;
  if (!target_.parent_path().empty()) std::filesystem::create_directories(target_.parent_path(), ec);
  // Hidden, and unique per process and writer, so concurrent writers never collide.
  temporary_ = target_.parent_path() / ("." + target_.filename().string() + ".tmp" + std::to_string(::getpid()) + "." +
                                        std::to_string(counter++));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw std::runtime_error("cannot write " + target_.string() + ": " + ec.message());
  committed_ = true;
}

}  // namespace basinmesh
