#include "text_output.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace basinmesh {

TextOutput::TextOutput(const std::filesystem::path& file, std::filesystem::path shown)
    : file_(std::fopen(file.c_str(), "wb")), shown_(std::move(shown)) {
  if (file_ == nullptr) fail(std::strerror(errno));
}

TextOutput::~TextOutput() {
  if (file_ != nullptr) std::fclose(file_);
}

TextOutput& TextOutput::text(std::string_view s) {
  if (s.size() > kCapacity) {  // a large block goes to the file as it is
    flush();
    if (std::fwrite(s.data(), 1, s.size(), file_) != s.size()) fail(std::strerror(errno));
    flushed_ += s.size();
    return *this;
  }
  buffer_.text(s);
  return flushed_when_full();
}

TextOutput& TextOutput::bytes(const void* data, std::size_t size) {
  return text(std::string_view(static_cast<const char*>(data), size));
}

void TextOutput::flush() {
  const std::string_view pending = buffer_.view();
  if (pending.empty()) return;
  if (std::fwrite(pending.data(), 1, pending.size(), file_) != pending.size()) fail(std::strerror(errno));
  flushed_ += pending.size();
  buffer_.clear();
}

void TextOutput::close() {
  flush();
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail(std::strerror(errno));
}

void TextOutput::fail(const std::string& what) {
  throw std::runtime_error("cannot write " + shown_.string() + ": " + what);
}

}  // namespace basinmesh
