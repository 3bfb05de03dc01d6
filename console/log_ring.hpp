#pragma once
// The console's log: the last Capacity lines of text, each at most LineLength - 1 characters,
// in fixed storage. When full, a new line replaces the oldest; how many were replaced is kept
// (dropped()) so the screen can say that older lines are gone rather than hide it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fidseek::console {

template <std::size_t Capacity, std::size_t LineLength>
class LogRing {
  static_assert(Capacity > 0 && LineLength > 1, "a log needs room for one character");

 public:
  static constexpr std::size_t kCapacity = Capacity;
  static constexpr std::size_t kLineLength = LineLength;

  // Appends a copy of `text` (truncated to LineLength - 1 characters). Returns false when the
  // line had to be truncated.
  bool push(const char* text) {
    char* slot = lines_[(first_ + count_) % Capacity].data();
    if (count_ == Capacity) {
      first_ = (first_ + 1) % Capacity;
      ++dropped_;
    } else {
      ++count_;
    }
    const std::size_t length = std::strlen(text);
    const std::size_t kept = length < LineLength - 1 ? length : LineLength - 1;
    std::memcpy(slot, text, kept);
    slot[kept] = '\0';
    ++total_;
    return kept == length;
  }

  // Replaces the newest line (pushes when empty). Returns false when truncated.
  bool replace_newest(const char* text) {
    if (count_ == 0) {
      return push(text);
    }
    char* slot = lines_[(first_ + count_ - 1) % Capacity].data();
    const std::size_t length = std::strlen(text);
    const std::size_t kept = length < LineLength - 1 ? length : LineLength - 1;
    std::memcpy(slot, text, kept);
    slot[kept] = '\0';
    return kept == length;
  }

  void clear() {
    first_ = 0;
    count_ = 0;
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] bool empty() const { return count_ == 0; }
  // Line i, 0 the oldest kept, size() - 1 the newest.
  [[nodiscard]] const char* line(std::size_t i) const {
    return lines_[(first_ + i) % Capacity].data();
  }
  [[nodiscard]] const char* newest() const { return count_ == 0 ? "" : line(count_ - 1); }
  // Lines pushed since construction, and how many of them were replaced because the ring was
  // full.
  [[nodiscard]] std::uint64_t total() const { return total_; }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }

 private:
  std::array<std::array<char, LineLength>, Capacity> lines_{};
  std::size_t first_ = 0;
  std::size_t count_ = 0;
  std::uint64_t total_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace fidseek::console
