#pragma once
// A vector with a compile-time capacity and no heap: std::array storage plus a count.
// push_back reports overflow through its return value; nothing is dropped silently.

#include <array>
#include <cassert>
#include <cstddef>

namespace fidseek {

template <typename T, std::size_t Capacity>
class FixedVector {
 public:
  static constexpr std::size_t kCapacity = Capacity;

  [[nodiscard]] bool push_back(const T& value) {
    if (count_ == Capacity) {
      return false;
    }
    items_[count_++] = value;
    return true;
  }
  void pop_back() {
    assert(count_ > 0);
    --count_;
  }
  void clear() { count_ = 0; }
  // Shrinks to n elements (n <= size()); growing is not allowed.
  void truncate(std::size_t n) {
    assert(n <= count_);
    count_ = n;
  }
  // Removes element i, keeping the order of the rest.
  void erase(std::size_t i) {
    assert(i < count_);
    for (std::size_t k = i + 1; k < count_; ++k) {
      items_[k - 1] = items_[k];
    }
    --count_;
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] static constexpr std::size_t capacity() { return Capacity; }
  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] bool full() const { return count_ == Capacity; }

  T& operator[](std::size_t i) {
    assert(i < count_);
    return items_[i];
  }
  const T& operator[](std::size_t i) const {
    assert(i < count_);
    return items_[i];
  }
  T& back() { return (*this)[count_ - 1]; }
  const T& back() const { return (*this)[count_ - 1]; }

  T* begin() { return items_.data(); }
  T* end() { return items_.data() + count_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + count_; }
  T* data() { return items_.data(); }
  const T* data() const { return items_.data(); }

 private:
  std::array<T, Capacity> items_{};
  std::size_t count_ = 0;
};

}  // namespace fidseek
