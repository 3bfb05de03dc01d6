#include "console/wrap_text.hpp"

#include <cstring>

namespace fidseek::console {

std::size_t wrap_text(const char* text, std::size_t first_width, std::size_t next_width,
                      TextPiece* out, std::size_t max_pieces) {
  const std::size_t length = std::strlen(text);
  std::size_t rows = 0;
  std::size_t at = 0;
  do {
    std::size_t width = rows == 0 ? first_width : next_width;
    width = width == 0 ? 1 : width;
    std::size_t shown = length - at;  // what is left fits on this row
    std::size_t next = length;
    if (shown > width) {
      // The last space within the row's width + 1 (a space right after the row also ends it).
      std::size_t space = width;
      while (space > 0 && text[at + space] != ' ') {
        --space;
      }
      if (space > 0) {
        shown = space;
        next = at + space + 1;
      } else {  // one word longer than the row
        shown = width;
        next = at + width;
      }
    }
    if (rows < max_pieces) {
      out[rows] = TextPiece{at, shown};
    }
    ++rows;
    at = next;
  } while (at < length);
  return rows;
}

}  // namespace fidseek::console
