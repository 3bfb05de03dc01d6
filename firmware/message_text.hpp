#pragma once
// printf into a fixed buffer, cut (never overrun) when the text is longer: device messages
// that quote another message can be long, and a cut message is better than none. No heap.

#include <cstdarg>
#include <cstddef>
#include <cstdio>

namespace fidseek::firmware {

[[gnu::format(printf, 3, 4)]] inline void format_message(char* buffer, std::size_t size,
                                                         const char* format, ...) {
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, size, format, args);
  va_end(args);
  if (n < 0 && size > 0) {
    buffer[0] = '\0';
  }
}

}  // namespace fidseek::firmware
