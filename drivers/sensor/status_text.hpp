#pragma once
// A status message in a fixed buffer, formatted with printf rules, so a source can describe a
// failure from the control loop without allocating. Text longer than the buffer is cut, never
// overrun.

#include <cstdarg>
#include <cstddef>
#include <cstdio>

namespace fidseek::drivers {

class StatusText {
 public:
  static constexpr std::size_t kCapacity = 224;

  [[gnu::format(printf, 2, 3)]] void set(const char* format, ...) {
    va_list args;
    va_start(args, format);
    const int length = std::vsnprintf(text_, sizeof text_, format, args);
    va_end(args);
    if (length < 0) {
      std::snprintf(text_, sizeof text_, "%s", "(unformattable status message)");
    }
  }
  void clear() { text_[0] = '\0'; }
  [[nodiscard]] const char* c_str() const { return text_; }
  [[nodiscard]] bool empty() const { return text_[0] == '\0'; }

 private:
  char text_[kCapacity] = {};
};

}  // namespace fidseek::drivers
