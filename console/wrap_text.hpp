#pragma once
// A line of text over several screen rows without the heap: where each row's piece starts and
// how long it is. Breaks after the last space that fits (the space ends the row), or inside a
// word longer than a row; the first row has `first_width` columns, the rest `next_width` (room
// for an indent under a time stamp).

#include <cstddef>

namespace fidseek::console {

struct TextPiece {
  std::size_t offset = 0;  // into the text
  std::size_t length = 0;  // characters shown on this row
};

// Splits `text` into at most `max_pieces` rows in `out` and returns how many rows the whole
// text needs (may exceed max_pieces: only the first max_pieces are written). An empty text
// needs one (empty) row. Widths of 0 count as 1.
std::size_t wrap_text(const char* text, std::size_t first_width, std::size_t next_width,
                      TextPiece* out, std::size_t max_pieces);

}  // namespace fidseek::console
