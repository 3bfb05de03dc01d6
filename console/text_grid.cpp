#include "console/text_grid.hpp"

namespace fidseek::console {

char ascii_of(char cell_glyph) {
  switch (cell_glyph) {
    case glyph::kHorizontal:
      return '-';
    case glyph::kVertical:
      return '|';
    case glyph::kUpperLeft:
    case glyph::kUpperRight:
    case glyph::kLowerLeft:
    case glyph::kLowerRight:
      return '+';
    default:
      break;
  }
  return (cell_glyph >= ' ' && cell_glyph <= '~') ? cell_glyph : '?';
}

void TextGrid::resize(std::size_t columns, std::size_t rows) {
  columns_ = columns < kMaxColumns ? columns : kMaxColumns;
  rows_ = rows < kMaxRows ? rows : kMaxRows;
  clear();
}

void TextGrid::clear() {
  for (std::size_t i = 0; i < columns_ * rows_; ++i) {
    cells_[i] = Cell{};
  }
}

void TextGrid::put(std::size_t column, std::size_t row, char c, Style style) {
  if (column < columns_ && row < rows_) {
    cells_[row * columns_ + column] = Cell{c, style};
  }
}

std::size_t TextGrid::text(std::size_t column, std::size_t row, const char* text, Style style,
                           std::size_t max_width) {
  std::size_t written = 0;
  while (text[written] != '\0' && written < max_width && column + written < columns_) {
    put(column + written, row, text[written], style);
    ++written;
  }
  return written;
}

void TextGrid::fill(std::size_t column, std::size_t row, std::size_t width, std::size_t height,
                    char c, Style style) {
  for (std::size_t r = row; r < row + height && r < rows_; ++r) {
    for (std::size_t k = column; k < column + width && k < columns_; ++k) {
      put(k, r, c, style);
    }
  }
}

void TextGrid::frame(std::size_t column, std::size_t row, std::size_t width, std::size_t height,
                     Style style) {
  if (width < 2 || height < 2) {
    return;
  }
  const std::size_t right = column + width - 1;
  const std::size_t bottom = row + height - 1;
  for (std::size_t k = column + 1; k < right; ++k) {
    put(k, row, glyph::kHorizontal, style);
    put(k, bottom, glyph::kHorizontal, style);
  }
  for (std::size_t r = row + 1; r < bottom; ++r) {
    put(column, r, glyph::kVertical, style);
    put(right, r, glyph::kVertical, style);
  }
  put(column, row, glyph::kUpperLeft, style);
  put(right, row, glyph::kUpperRight, style);
  put(column, bottom, glyph::kLowerLeft, style);
  put(right, bottom, glyph::kLowerRight, style);
}

const Cell& TextGrid::at(std::size_t column, std::size_t row) const {
  static const Cell kOutside{};
  if (column < columns_ && row < rows_) {
    return cells_[row * columns_ + column];
  }
  return kOutside;
}

void TextGrid::copy_row(std::size_t row, char* out, std::size_t out_size) const {
  if (out_size == 0) {
    return;
  }
  std::size_t n = 0;
  if (row < rows_) {
    for (; n < columns_ && n + 1 < out_size; ++n) {
      out[n] = ascii_at(n, row);
    }
  }
  out[n] = '\0';
}

bool TextGrid::write(std::FILE* out) const {
  char line[kMaxColumns + 2];
  for (std::size_t r = 0; r < rows_; ++r) {
    copy_row(r, line, sizeof line - 1);
    if (std::fputs(line, out) == EOF || std::fputc('\n', out) == EOF) {
      return false;
    }
  }
  return true;
}

}  // namespace fidseek::console
