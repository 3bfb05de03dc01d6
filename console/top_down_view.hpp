#pragma once
// The live top-down view of W: the base (footprint and heading), the fiducials with their
// state, the current plan's search points (planned and visited) and the tool's ground point,
// drawn into a rectangle of a TextGrid.
//
// Mapping (x of W to the right, y of W up the screen): a cell (column c, row r) covers
//   x in [x_left + c w, x_left + (c + 1) w),   y in (y_top - (r + 1) h, y_top - r h],
// w = cell_width, h = cell_height = cell_aspect * w, so metres keep their proportions on a
// terminal whose cells are cell_aspect times taller than wide. fit_view picks the smallest w
// that shows the content bounds whole and centres them.
//
// Symbols, later ones drawn over earlier ones:
//   # base footprint   . planned point   o visited point   + tool   > ^ < v / \ base heading
//   O pending fiducial   @ the one being worked on   * found   X missed

#include <cstddef>

#include "algorithms/common/geometry.hpp"
#include "console/console_config.hpp"
#include "console/console_snapshot.hpp"
#include "console/text_grid.hpp"

namespace fidseek::console {

struct ViewBounds {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
};

struct ViewMapping {
  double x_left = 0.0;       // W x of column 0's left edge, m
  double y_top = 0.0;        // W y of row 0's top edge, m
  double cell_width = 1.0;   // m per column
  double cell_height = 1.0;  // m per row
  std::size_t columns = 0;
  std::size_t rows = 0;

  // The cell holding p; false when p is outside the view (or not finite).
  [[nodiscard]] bool cell_of(const Vec2& p, std::size_t& column, std::size_t& row) const;
  // The W point at the centre of a cell.
  [[nodiscard]] Vec2 centre_of(std::size_t column, std::size_t row) const;
};

// Bounds of zero extent (one point) are widened to 1 mm so the scale stays finite.
[[nodiscard]] ViewMapping fit_view(const ViewBounds& bounds, std::size_t columns, std::size_t rows,
                                   double cell_aspect);

// What the view shows in each mode, with a margin of kViewMargin around the content in
// kLayout. kLayout: fiducials, base footprint corners, plan points and tool point; a 1 m
// square about the origin when there is nothing. kSearch: a square of side
// 2 search_view_half_size about the current fiducial (or the tool, or the base, or the origin).
inline constexpr double kViewMargin = 0.05;  // m
[[nodiscard]] ViewBounds layout_bounds(const ConsoleSnapshot& snapshot,
                                       const ConsoleConfig& config);
[[nodiscard]] ViewBounds search_bounds(const ConsoleSnapshot& snapshot,
                                       const ConsoleConfig& config);

// The rectangle of the grid the view is drawn in.
struct GridRect {
  std::size_t column = 0;
  std::size_t row = 0;
  std::size_t width = 0;
  std::size_t height = 0;
};

// Draws the view of `snapshot` through `mapping` (sized to `area`) into `area` of `grid`.
void draw_top_down_view(const ConsoleSnapshot& snapshot, const ConsoleConfig& config,
                        const ViewMapping& mapping, const GridRect& area, TextGrid& grid);

// The heading arrow for theta (rad): > for 0, ^ for pi/2, < for pi, v for -pi/2, / and \ between.
[[nodiscard]] char heading_arrow(double theta);

}  // namespace fidseek::console
