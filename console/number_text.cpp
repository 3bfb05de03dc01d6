#include "console/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace fidseek::console {

bool format_fixed_width(double value, int width, int max_decimals, char* out,
                        std::size_t out_size) {
  if (out_size == 0) {
    return false;
  }
  if (width < 1 || static_cast<std::size_t>(width) >= out_size) {
    out[0] = '\0';
    return false;
  }
  if (std::isfinite(value)) {
    for (int decimals = max_decimals; decimals >= 0; --decimals) {
      const int written = std::snprintf(out, out_size, "%*.*f", width, decimals, value);
      if (written == width) {
        return true;
      }
    }
  }
  for (int i = 0; i < width; ++i) {
    out[i] = '#';
  }
  out[width] = '\0';
  return false;
}

}  // namespace fidseek::console
