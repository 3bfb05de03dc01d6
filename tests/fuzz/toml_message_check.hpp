#pragma once
// Both TOML fuzz targets check that a refusal starts with "FILE:LINE:COLUMN: ".

#include <cctype>
#include <cstddef>
#include <string>

namespace fidseek::fuzz {

inline bool names_file_line_column(const std::string& message, const std::string& file) {
  if (message.rfind(file + ":", 0) != 0) {
    return false;
  }
  std::size_t i = file.size() + 1;
  for (int number = 0; number < 2; ++number) {
    const std::size_t first = i;
    while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])) != 0) {
      ++i;
    }
    if (i == first || i >= message.size() || message[i] != ':' || message[first] == '0') {
      return false;
    }
    ++i;
  }
  return message.compare(i, 1, " ") == 0;
}

}  // namespace fidseek::fuzz
