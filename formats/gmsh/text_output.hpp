#pragma once
// Buffered text output for the mesh writers: numbers through std::to_chars
// (shortest round-trip form for doubles, so a reader gets the same bits back),
// written in large chunks with stdio. Errors name the file the user asked for.
#include <basinmesh/parallel.hpp>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh {

// The same numbers as TextOutput's, into memory: a chunk of a file formatted on its own thread.
class TextBuffer {
 public:
  TextBuffer& text(std::string_view s) {
    data_.append(s);
    return *this;
  }
  TextBuffer& put(char c) {
    data_.push_back(c);
    return *this;
  }
  TextBuffer& integer(std::int64_t v) { return number(v); }
  TextBuffer& real(double v) { return number(v); }
  [[nodiscard]] std::string_view view() const { return data_; }
  void clear() { data_.clear(); }

 private:
  template <class T>
  TextBuffer& number(T v) {
    char digits[32];
    return text(std::string_view(digits, static_cast<std::size_t>(std::to_chars(digits, digits + 32, v).ptr - digits)));
  }
  std::string data_;
};

class TextOutput {
 public:
  // Opens `file` for writing; `shown` is the name used in error messages (the target, not the temporary).
  TextOutput(const std::filesystem::path& file, std::filesystem::path shown);
  TextOutput(const TextOutput&) = delete;
  TextOutput& operator=(const TextOutput&) = delete;
  ~TextOutput();

  TextOutput& text(std::string_view s);
  TextOutput& put(char c) {
    room(1);
    buffer_[used_++] = c;
    return *this;
  }
  TextOutput& integer(std::int64_t v);
  TextOutput& real(double v);
  // Raw bytes of a value (binary formats).
  TextOutput& bytes(const void* data, std::size_t size);
  // Items [0, n), item i written by format(TextBuffer&, i): formatted in chunks side by side on `threads`
  // threads, written in order, so the bytes are those of formatting them one after another.
  template <class Format>
  TextOutput& items(std::size_t n, int threads, const Format& format) {
    constexpr std::size_t kChunk = std::size_t{1} << 15U;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<TextBuffer> batch(2 * static_cast<std::size_t>(std::max(threads, 1)));
    for (std::size_t first = 0; first < chunks; first += batch.size()) {
      const std::size_t count = std::min(batch.size(), chunks - first);
      parallel_for(count, threads, [&](std::size_t k) {
        TextBuffer& b = batch[k];
        b.clear();
        for (std::size_t i = (first + k) * kChunk, end = std::min(n, i + kChunk); i < end; ++i) format(b, i);
      });
      for (std::size_t k = 0; k < count; ++k) text(batch[k].view());
    }
    return *this;
  }
  [[nodiscard]] std::uint64_t written() const { return flushed_ + used_; }
  // Flushes and closes; throws std::runtime_error when anything failed.
  void close();

 private:
  static constexpr std::size_t kCapacity = std::size_t{1} << 20;
  void room(std::size_t n) {
    if (used_ + n > kCapacity) flush();
  }
  void flush();
  [[noreturn]] void fail(const std::string& what);

  std::FILE* file_ = nullptr;
  std::filesystem::path shown_;
  std::string buffer_;
  std::size_t used_ = 0;
  std::uint64_t flushed_ = 0;
};

}  // namespace basinmesh
