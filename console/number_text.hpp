#pragma once
// Numbers into fixed-width screen fields without the heap.

#include <cstddef>

namespace fidseek::console {

// Writes `value` right-aligned into exactly `width` characters (plus NUL; out_size must be
// > width) with at most `max_decimals` decimals, dropping decimals until it fits. A value that
// does not fit even without decimals, or that is not finite, becomes `width` '#' characters,
// never a wider field that would shift the columns after it. Returns false in that case.
bool format_fixed_width(double value, int width, int max_decimals, char* out, std::size_t out_size);

}  // namespace fidseek::console
