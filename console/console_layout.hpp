#pragma once
// The console's screen, laid out into a TextGrid: the one layout code path behind the ncurses
// screen, the tests and --headless text dumps.
//
//   row 0          fidseek, the state (IDLE, RUNNING, FINISHED, ABORTED, FAULTED, FAULT when a
//                  cause is set, E-STOP LATCHED), found / total, the run's clock ("run t",
//                  mission time) and time left, the session clock
//   row 1          base / arm / sensor links, a third of the width each
//   row 2          loop period, jitter and worst case; the believed base pose and speed
//   row 3          the run's method and speed, the next run's
//   row 4          the configuration file (left half), the run folder (right half); a path
//                  too long keeps its end
//   rows 5-6       detail: the fault's cause or the e-stop latch with how to reset it, in full
//                  (wrapped over both rows), else what the operator can do
//   map box        the top-down view (top_down_view.hpp) in a frame; the scale on the top
//                  edge, the legend on the bottom edge
//   lower section  fiducial table (columns 1..39) | log pane (from column 43), with headings
//   row H-2        notice: the last key's feedback, or the quit confirmation prompt
//   row H-1        the keys, the e-stop key first
//
// The body (rows 7..H-3, R = H - 9 rows) is split: the lower section gets
// L = min(max(fiducials + 1, R / 2), R - 6) rows, the map box the R - L rows above it.
// The help overlay ('h') is drawn over the middle. Below kMinColumns x kMinRows the screen
// only says "terminal too small: need 64x20" and names the e-stop key.

#include <cstddef>

#include "console/console_model.hpp"
#include "console/text_grid.hpp"
#include "console/top_down_view.hpp"

namespace fidseek::console {

inline constexpr std::size_t kMinColumns = 64;
inline constexpr std::size_t kMinRows = 20;
inline constexpr std::size_t kTableColumn = 1;
inline constexpr std::size_t kLogColumn = 43;

struct ConsoleLayout {
  bool too_small = false;
  GridRect map_box;  // the frame
  GridRect map;      // inside the frame: the top-down view
  GridRect lower;    // fiducial table and log, heading row included
  std::size_t notice_row = 0;
  std::size_t keys_row = 0;
};

[[nodiscard]] ConsoleLayout compute_layout(std::size_t columns, std::size_t rows,
                                           std::size_t fiducial_count);

// Draws the whole screen for the grid's current size. No heap.
void render_console(const ConsoleModel& model, TextGrid& grid);

}  // namespace fidseek::console
