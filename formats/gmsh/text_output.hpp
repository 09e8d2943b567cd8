#pragma once
// Buffered text output for the mesh writers: numbers through std::to_chars
// (shortest round-trip form for doubles, so a reader gets the same bits back),
// written in large chunks with stdio. Errors name the file the user asked for.
#include <basinmesh/parallel.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh {

// Text and numbers into memory: TextOutput's buffer, and a chunk of a file formatted on its own thread.
class alignas(64) TextBuffer {  // a cache line each: the buffers of one batch are written side by side
 public:
  TextBuffer& text(std::string_view s) {
    std::memcpy(room(s.size()), s.data(), s.size());
    used_ += s.size();
    return *this;
  }
  TextBuffer& put(char c) {
    *room(1) = c;
    ++used_;
    return *this;
  }
  TextBuffer& integer(std::int64_t v) { return number(v); }
  TextBuffer& real(double v) { return number(v); }
  [[nodiscard]] std::string_view view() const { return {data_.get(), used_}; }
  [[nodiscard]] std::size_t size() const { return used_; }
  void clear() { used_ = 0; }

 private:
  // Where the next n bytes go: the digits are written in place, and the memory is kept for the next chunk.
  char* room(std::size_t n) {
    if (used_ + n > capacity_) {
      const std::size_t capacity = std::max(2 * capacity_, used_ + n + (std::size_t{1} << 16U));
      auto grown = std::make_unique_for_overwrite<char[]>(capacity);
      if (used_ > 0) std::memcpy(grown.get(), data_.get(), used_);
      data_ = std::move(grown);
      capacity_ = capacity;
    }
    return data_.get() + used_;
  }
  template <class T>
  TextBuffer& number(T v) {
    char* begin = room(32);
    used_ += static_cast<std::size_t>(std::to_chars(begin, begin + 32, v).ptr - begin);
    return *this;
  }
  std::unique_ptr<char[]> data_;
  std::size_t capacity_ = 0, used_ = 0;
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
    buffer_.put(c);
    return flushed_when_full();
  }
  TextOutput& integer(std::int64_t v) {
    buffer_.integer(v);
    return flushed_when_full();
  }
  TextOutput& real(double v) {
    buffer_.real(v);
    return flushed_when_full();
  }
  // Raw bytes of a value (binary formats).
  TextOutput& bytes(const void* data, std::size_t size);
  // Items [0, n), item i written by format(TextBuffer&, i): formatted in chunks side by side on `threads`
  // threads, written in order, so the bytes are those of formatting them one after another.
  template <class Format>
  TextOutput& items(std::size_t n, int threads, const Format& format) {
    constexpr std::size_t kChunk = std::size_t{1} << 15U;
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    batch_.resize(2 * static_cast<std::size_t>(std::max(threads, 1)));
    for (std::size_t first = 0; first < chunks; first += batch_.size()) {
      const std::size_t count = std::min(batch_.size(), chunks - first);
      parallel_for(count, threads, [&](std::size_t k) {
        TextBuffer& b = batch_[k];
        b.clear();
        for (std::size_t i = (first + k) * kChunk, end = std::min(n, i + kChunk); i < end; ++i) format(b, i);
      });
      for (std::size_t k = 0; k < count; ++k) text(batch_[k].view());
    }
    return *this;
  }
  [[nodiscard]] std::uint64_t written() const { return flushed_ + buffer_.size(); }
  // Flushes and closes; throws std::runtime_error when anything failed.
  void close();

 private:
  static constexpr std::size_t kCapacity = std::size_t{1} << 20;  // bytes buffered before a write
  TextOutput& flushed_when_full() {
    if (buffer_.size() >= kCapacity) flush();
    return *this;
  }
  void flush();
  [[noreturn]] void fail(const std::string& what);

  std::FILE* file_ = nullptr;
  std::filesystem::path shown_;
  TextBuffer buffer_;
  std::uint64_t flushed_ = 0;
  std::vector<TextBuffer> batch_;  // items()' chunks, kept from one call to the next
};

}  // namespace basinmesh
