#pragma once
// The console's screen as a grid of character cells, with no terminal behind it. The layout
// draws into a TextGrid; the ncurses screen copies the grid to the terminal, tests read it
// back, and --headless logging writes it as plain text: one layout code path for all three.
//
// A cell holds a printable ASCII character or one of the line-drawing glyphs below (ncurses
// draws those with its ACS characters, the text form with - | +), and a style.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace fidseek::console {

enum class Style : std::uint8_t {
  kNormal,
  kTitle,      // headings: bold
  kGood,       // connected, found: green
  kWarning,    // connecting, searching: yellow
  kAlarm,      // e-stop, lost, fault, missed: red, bold
  kDim,        // planned points, the base's footprint
  kHighlight,  // prompts that need an answer, the current fiducial: reverse video
};

// Line-drawing glyphs, stored in a cell's char (control codes never used as text).
namespace glyph {
inline constexpr char kHorizontal = '\x01';
inline constexpr char kVertical = '\x02';
inline constexpr char kUpperLeft = '\x03';
inline constexpr char kUpperRight = '\x04';
inline constexpr char kLowerLeft = '\x05';
inline constexpr char kLowerRight = '\x06';
}  // namespace glyph

// The ASCII a glyph stands for in the text form (printable characters unchanged).
char ascii_of(char cell_glyph);

struct Cell {
  char glyph = ' ';
  Style style = Style::kNormal;
};

class TextGrid {
 public:
  // Larger terminals show the grid in their top-left corner.
  static constexpr std::size_t kMaxColumns = 240;
  static constexpr std::size_t kMaxRows = 90;

  TextGrid() = default;
  TextGrid(std::size_t columns, std::size_t rows) { resize(columns, rows); }

  // Clamped to the maximum; clears every cell.
  void resize(std::size_t columns, std::size_t rows);
  void clear();

  [[nodiscard]] std::size_t columns() const { return columns_; }
  [[nodiscard]] std::size_t rows() const { return rows_; }

  // Drawing; anything outside the grid is clipped, never an error.
  void put(std::size_t column, std::size_t row, char c, Style style = Style::kNormal);
  // Writes `text` from (column, row), at most max_width characters; returns how many it wrote.
  std::size_t text(std::size_t column, std::size_t row, const char* text,
                   Style style = Style::kNormal, std::size_t max_width = kMaxColumns);
  void fill(std::size_t column, std::size_t row, std::size_t width, std::size_t height, char c,
            Style style = Style::kNormal);
  // A frame of line-drawing glyphs around the rectangle (width, height >= 2).
  void frame(std::size_t column, std::size_t row, std::size_t width, std::size_t height,
             Style style = Style::kNormal);

  [[nodiscard]] const Cell& at(std::size_t column, std::size_t row) const;
  [[nodiscard]] char ascii_at(std::size_t column, std::size_t row) const {
    return ascii_of(at(column, row).glyph);
  }
  // Row `row` as ASCII with a NUL (trailing spaces kept); truncated to out_size - 1.
  void copy_row(std::size_t row, char* out, std::size_t out_size) const;
  // Every row as a line of ASCII (for --headless logs). Returns false on a write error.
  bool write(std::FILE* out) const;

 private:
  std::array<Cell, kMaxColumns * kMaxRows> cells_{};
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace fidseek::console
