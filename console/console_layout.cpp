#include "console/console_layout.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "console/display_units.hpp"
#include "console/fiducial_table.hpp"
#include "console/number_text.hpp"
#include "console/wrap_text.hpp"

namespace fidseek::console {
namespace {

using mission::MissionPhase;

constexpr std::size_t kHeaderRows = 7;
constexpr std::size_t kDetailRow = 5;  // and the row below it
constexpr std::size_t kMinMapBoxRows = 6;
constexpr std::size_t kLogIndent = 7;  // "%6.1f ": a log line's time stamp
constexpr std::size_t kSeparatorColumn = kTableColumn + kFiducialRowWidth + 1;

// Writes segments left to right on one row, two spaces apart, clipped at the row's end.
class RowWriter {
 public:
  RowWriter(TextGrid& grid, std::size_t row, std::size_t column = 0)
      : grid_(grid), row_(row), column_(column) {}
  void add(const char* text, Style style = Style::kNormal) {
    if (column_ != start_) {
      column_ += 2;
    }
    if (column_ < grid_.columns()) {
      column_ += grid_.text(column_, row_, text, style);
    }
  }

 private:
  TextGrid& grid_;
  std::size_t row_;
  std::size_t column_;
  std::size_t start_ = column_;
};

const char* phase_label(MissionPhase phase) {
  switch (phase) {
    case MissionPhase::kIdle:
      return "IDLE";
    case MissionPhase::kRunning:
      return "RUNNING";
    case MissionPhase::kFinished:
      return "FINISHED";
    case MissionPhase::kAborted:
      return "ABORTED";
    case MissionPhase::kFaulted:
      return "FAULTED";
  }
  return "?";
}

Style phase_style(MissionPhase phase) {
  switch (phase) {
    case MissionPhase::kRunning:
    case MissionPhase::kFinished:
      return Style::kGood;
    case MissionPhase::kAborted:
      return Style::kWarning;
    case MissionPhase::kFaulted:
      return Style::kAlarm;
    case MissionPhase::kIdle:
      break;
  }
  return Style::kNormal;
}

Style link_style(LinkState state) {
  switch (state) {
    case LinkState::kConnected:
      return Style::kGood;
    case LinkState::kConnecting:
      return Style::kWarning;
    case LinkState::kLost:
    case LinkState::kFault:
      return Style::kAlarm;
  }
  return Style::kNormal;
}

// `value` in at most `width` characters (format_fixed_width), without its leading padding.
const char* fixed_field(double value, int width, int max_decimals, char (&out)[16]) {
  format_fixed_width(value, width, max_decimals, out, sizeof out);
  const char* shown = out;
  while (*shown == ' ') {
    ++shown;
  }
  return shown;
}

std::size_t found_count(const ConsoleSnapshot& s) {
  std::size_t found = 0;
  for (const mission::FiducialRecord& r : s.records) {
    found += r.state == mission::FiducialState::kIntercepted ? 1 : 0;
  }
  return found;
}

// Writes `path` in at most `width` columns, keeping its end (the file name) when it is cut.
void path_text(TextGrid& grid, std::size_t column, std::size_t row, const char* label,
               const char* path, std::size_t width) {
  const std::size_t used = grid.text(column, row, label, Style::kTitle, width);
  if (used >= width) {
    return;
  }
  const std::size_t room = width - used;
  const char* shown = path[0] != '\0' ? path : "-";
  const std::size_t length = std::strlen(shown);
  if (length <= room) {
    grid.text(column + used, row, shown, Style::kNormal, room);
  } else if (room > 3) {
    grid.text(column + used, row, "...", Style::kDim, 3);
    grid.text(column + used + 3, row, shown + (length - (room - 3)), Style::kNormal, room - 3);
  }
}

// Rows 5 and 6: why the robot is stopped, in full (wrapped over both rows), or what to do.
void draw_detail(const ConsoleModel& model, TextGrid& grid) {
  const ConsoleSnapshot& s = model.snapshot();
  char text[kDetailCapacity + 96];
  Style style = Style::kNormal;
  if (s.emergency_stopped) {
    std::snprintf(text, sizeof text,
                  "E-STOP LATCHED: motors held off, no run starts. x then y resets (nothing "
                  "moves).%s%s",
                  s.fault[0] != '\0' ? " Cause: " : "", s.fault);
    style = Style::kAlarm;
  } else if (s.fault[0] != '\0') {
    std::snprintf(text, sizeof text, "FAULT %s", s.fault);
    style = Style::kAlarm;
  } else if (s.phase == MissionPhase::kRunning) {
    std::snprintf(text, sizeof text, "running: SPACE/e is the e-stop, a aborts");
  } else {
    std::snprintf(text, sizeof text, "ready: r starts a run");
  }
  // Wrapped at spaces over both rows, so a cause reads in whole words.
  const std::size_t width = grid.columns();
  std::array<TextPiece, 2> pieces{};
  const std::size_t rows = wrap_text(text, width, width, pieces.data(), pieces.size());
  for (std::size_t r = 0; r < rows && r < pieces.size(); ++r) {
    char piece[sizeof text];
    std::memcpy(piece, text + pieces[r].offset, pieces[r].length);
    piece[pieces[r].length] = '\0';
    grid.text(0, kDetailRow + r, piece, style, width);
  }
}

const char* state_label(const ConsoleSnapshot& s) {
  if (s.emergency_stopped) {
    return "E-STOP LATCHED";
  }
  if (s.fault[0] != '\0') {
    return "FAULT";
  }
  return phase_label(s.phase);
}

void draw_header(const ConsoleModel& model, TextGrid& grid) {
  const ConsoleSnapshot& s = model.snapshot();
  char text[128];
  char speed[16];
  // Row 0: the state, found / total, the run's clock and time left, the session clock.
  RowWriter top(grid, 0);
  top.add("fidseek", Style::kTitle);
  const bool alarm = s.emergency_stopped || s.fault[0] != '\0';
  top.add(state_label(s), alarm ? Style::kAlarm : phase_style(s.phase));
  std::snprintf(text, sizeof text, "found %zu/%zu", found_count(s), s.fiducials.size());
  top.add(text);
  if (s.run_started) {
    std::snprintf(text, sizeof text, "run t %.1f s", s.run_time);
    top.add(text);
  }
  // Time left only while a run goes on and nothing stops it (the alarm takes the room).
  if (!alarm && s.phase == MissionPhase::kRunning && s.run_time_left >= 0.0) {
    std::snprintf(text, sizeof text, "left ~%.0f s", s.run_time_left);
    top.add(text);
  }
  std::snprintf(text, sizeof text, "session %.1f s", s.time);
  top.add(text);

  // Row 3: this run and the next; row 4: the configuration file and the run folder.
  RowWriter runs(grid, 3);
  if (s.run_started) {
    std::snprintf(text, sizeof text, "run %s %.2f cm/s", mission::to_string(s.method),
                  metres_per_second_to_cm_per_second(s.commanded_speed));
    runs.add(text);
  }
  std::snprintf(text, sizeof text, "next %s %.2f cm/s", mission::to_string(model.selected_method()),
                metres_per_second_to_cm_per_second(model.selected_speed()));
  runs.add(text);
  // The measured speed beside the commanded ones (a stopped base reads 0.00 here).
  std::snprintf(text, sizeof text, "base %s cm/s",
                fixed_field(metres_per_second_to_cm_per_second(s.base_speed), 5, 2, speed));
  runs.add(text);
  const std::size_t half = grid.columns() / 2;
  path_text(grid, 0, 4, "config ", s.config_file, half - 1);
  path_text(grid, half, 4, "log ", s.run_folder, grid.columns() - half);
  draw_detail(model, grid);

  // Row 1: the links, a third of the width each.
  const std::size_t slot = grid.columns() / 3;
  const char* names[3] = {"base", "arm", "sensor"};
  const LinkStatus* links[3] = {&s.base_link, &s.arm_link, &s.sensor_link};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t column = k * slot;
    std::size_t used = grid.text(column, 1, names[k], Style::kTitle, slot - 1);
    std::snprintf(text, sizeof text, " %s", to_string(links[k]->state));
    used += grid.text(column + used, 1, text, link_style(links[k]->state), slot - 1 - used);
    if (links[k]->message[0] != '\0' && used + 1 < slot) {
      std::snprintf(text, sizeof text, " %s", links[k]->message);
      grid.text(column + used, 1, text, Style::kNormal, slot - 1 - used);
    }
  }

  // Row 2: loop timing (ms) and the believed pose; every field has a fixed maximum width
  // (fixed_field), so the row fits 80 columns whatever the values: at most 44 + 2 + 32.
  char period[16];
  char jitter[16];
  char p99[16];
  char worst[16];
  format_fixed_width(seconds_to_milliseconds(s.loop.period), 5, 2, period, sizeof period);
  format_fixed_width(seconds_to_milliseconds(s.loop.jitter), 4, 2, jitter, sizeof jitter);
  format_fixed_width(seconds_to_milliseconds(s.loop.jitter_p99), 4, 2, p99, sizeof p99);
  format_fixed_width(seconds_to_milliseconds(s.loop.worst_case), 5, 2, worst, sizeof worst);
  RowWriter timing(grid, 2);
  std::snprintf(text, sizeof text, "loop %s ms jitter %s p99 %s max %s", period, jitter, p99,
                worst);
  timing.add(text);
  if (s.base_valid) {
    char x[16];
    char y[16];
    char heading[16];
    std::snprintf(text, sizeof text, "base (%s, %s) m %s deg",
                  fixed_field(s.base_position.x(), 6, 3, x),
                  fixed_field(s.base_position.y(), 6, 3, y),
                  fixed_field(radians_to_degrees(s.base_heading), 4, 0, heading));
    timing.add(text);
  } else {
    timing.add("base pose unknown", Style::kWarning);
  }
}

void draw_map(const ConsoleModel& model, const ConsoleLayout& layout, TextGrid& grid) {
  const ConsoleSnapshot& s = model.snapshot();
  const ConsoleConfig& config = model.config();
  const GridRect& box = layout.map_box;
  grid.frame(box.column, box.row, box.width, box.height, Style::kDim);
  const bool search = model.view_mode() == ViewMode::kSearch;
  const ViewBounds bounds = search ? search_bounds(s, config) : layout_bounds(s, config);
  const ViewMapping mapping =
      fit_view(bounds, layout.map.width, layout.map.height, config.cell_aspect);
  draw_top_down_view(s, config, mapping, layout.map, grid);

  char text[96];
  std::snprintf(text, sizeof text, " top-down, %s, %.1f cm per column (z) ",
                search ? "current fiducial" : "whole layout", 100.0 * mapping.cell_width);
  grid.text(box.column + 2, box.row, text, Style::kTitle, box.width - 4);
  grid.text(box.column + 2, box.row + box.height - 1,
            " O pending @ active * found X missed . planned o visited + tool # base ", Style::kDim,
            box.width - 4);
}

void draw_table(const ConsoleSnapshot& s, const ConsoleLayout& layout, TextGrid& grid) {
  const std::size_t top = layout.lower.row;
  grid.text(kTableColumn, top, kFiducialTableHeader, Style::kTitle);
  const std::size_t visible = layout.lower.height - 1;
  const std::size_t n = s.fiducials.size();
  if (n == 0) {
    grid.text(kTableColumn, top + 1, "no fiducials configured", Style::kWarning);
    return;
  }
  // Keep the fiducial being worked on in sight when they do not all fit.
  std::size_t first = 0;
  if (n > visible && s.current_fiducial >= 0) {
    const std::size_t current = static_cast<std::size_t>(s.current_fiducial);
    first = current + 1 > visible ? current + 1 - visible : 0;
  }
  char row[kFiducialRowWidth + 8];
  for (std::size_t k = 0; k < visible && first + k < n; ++k) {
    const std::size_t i = first + k;
    if (!format_fiducial_row(s, i, row, sizeof row)) {
      continue;
    }
    Style style = Style::kNormal;
    if (static_cast<int>(i) == s.current_fiducial) {
      style = Style::kHighlight;
    } else if (i < s.records.size() && s.records[i].state == mission::FiducialState::kMissed) {
      style = Style::kAlarm;
    } else if (i < s.records.size() && s.records[i].state == mission::FiducialState::kIntercepted) {
      style = Style::kGood;
    }
    grid.text(kTableColumn, top + 1 + k, row, style);
  }
}

void draw_log(const ConsoleModel& model, const ConsoleLayout& layout, TextGrid& grid) {
  const std::size_t top = layout.lower.row;
  for (std::size_t r = top; r < top + layout.lower.height; ++r) {
    grid.put(kSeparatorColumn, r, glyph::kVertical, Style::kDim);
  }
  const std::size_t width = grid.columns() > kLogColumn ? grid.columns() - kLogColumn : 0;
  const ConsoleLog& log = model.log();
  char heading[64];
  if (log.dropped() > 0) {
    std::snprintf(heading, sizeof heading, "log (%llu older lines dropped)",
                  static_cast<unsigned long long>(log.dropped()));
  } else {
    std::snprintf(heading, sizeof heading, "log");
  }
  grid.text(kLogColumn, top, heading, Style::kTitle, width);
  // The newest lines that fit, each wrapped over as many rows as it needs (continuation rows
  // indented under its "%6.1f " time stamp), so a refusal or a fault reads in full at 80x24.
  const std::size_t visible = layout.lower.height - 1;
  if (width <= kLogIndent + 1 || log.empty()) {
    return;
  }
  std::size_t rows = 0;
  std::size_t first = log.size();
  while (first > 0) {
    const std::size_t need = wrap_text(log.line(first - 1), width, width - kLogIndent, nullptr, 0);
    if (rows + need > visible && first < log.size()) {
      break;
    }
    rows += need;
    --first;
  }
  std::size_t row = top + 1;
  for (std::size_t k = first; k < log.size() && row < top + 1 + visible; ++k) {
    const char* line = log.line(k);
    std::array<TextPiece, kLogLineLength> pieces{};
    const std::size_t count =
        wrap_text(line, width, width - kLogIndent, pieces.data(), pieces.size());
    for (std::size_t p = 0; p < count && row < top + 1 + visible; ++p, ++row) {
      const std::size_t column = p == 0 ? kLogColumn : kLogColumn + kLogIndent;
      char piece[kLogLineLength];
      std::memcpy(piece, line + pieces[p].offset, pieces[p].length);
      piece[pieces[p].length] = '\0';
      grid.text(column, row, piece, Style::kNormal, p == 0 ? width : width - kLogIndent);
    }
  }
}

void draw_notice_and_keys(const ConsoleModel& model, const ConsoleLayout& layout, TextGrid& grid) {
  if (model.quit_confirmation_pending() || model.reset_confirmation_pending()) {
    grid.fill(0, layout.notice_row, grid.columns(), 1, ' ', Style::kHighlight);
    grid.text(1, layout.notice_row, model.notice(), Style::kHighlight);
  } else {
    grid.text(1, layout.notice_row, model.notice());
  }
  RowWriter keys(grid, layout.keys_row);
  keys.add("SPACE/e E-STOP", Style::kAlarm);
  keys.add("r run  a abort  x reset  p park  m +/- next run  h help  q quit");
}

void draw_help(const ConsoleModel& model, TextGrid& grid) {
  const ConsoleConfig& config = model.config();
  char speed_line[96];
  std::snprintf(speed_line, sizeof speed_line,
                " + / -        speed in %.2f cm/s steps, %.2f to %.2f cm/s",
                metres_per_second_to_cm_per_second(config.speed_step),
                metres_per_second_to_cm_per_second(config.min_speed),
                metres_per_second_to_cm_per_second(config.max_speed));
  char start_line[96];
  std::snprintf(start_line, sizeof start_line, " r            start a run: %s at %.2f cm/s",
                mission::to_string(model.selected_method()),
                metres_per_second_to_cm_per_second(model.selected_speed()));
  const char* lines[] = {
      " SPACE or e   E-STOP: base stopped, arm holding",
      start_line,
      " m            next run's method: stochastic, spiral, bayesian, spiral-filter",
      speed_line,
      " x            reset e-stop latch (asks y; nothing moves)",
      " p            park the arm: straight up, away from the tubes",
      " a            abort the run",
      " z            view: whole layout / current fiducial",
      " q            quit (y confirms while a run is active)",
      " h ? ESC      close this help",
  };
  const std::size_t count = sizeof lines / sizeof lines[0];
  const std::size_t width = grid.columns() > 66 ? 64 : grid.columns() - 2;
  const std::size_t height = count + 2;
  if (grid.rows() < height + 2) {
    return;
  }
  const std::size_t column = (grid.columns() - width) / 2;
  const std::size_t row = (grid.rows() - height) / 2;
  grid.fill(column, row, width, height, ' ');
  grid.frame(column, row, width, height, Style::kTitle);
  grid.text(column + 2, row, " keys ", Style::kTitle);
  for (std::size_t k = 0; k < count; ++k) {
    grid.text(column + 1, row + 1 + k, lines[k], k == 0 ? Style::kAlarm : Style::kNormal,
              width - 2);
  }
}

void draw_too_small(TextGrid& grid) {
  char text[64];
  std::snprintf(text, sizeof text, "terminal too small: need %zux%zu", kMinColumns, kMinRows);
  grid.text(0, 0, text, Style::kWarning);
  if (grid.rows() > 1) {
    grid.text(0, 1, "SPACE/e: E-STOP", Style::kAlarm);
  }
}

}  // namespace

ConsoleLayout compute_layout(std::size_t columns, std::size_t rows, std::size_t fiducial_count) {
  ConsoleLayout layout;
  if (columns < kMinColumns || rows < kMinRows) {
    layout.too_small = true;
    return layout;
  }
  const std::size_t body = rows - kHeaderRows - 2;  // R
  std::size_t lower = fiducial_count + 1 > body / 2 ? fiducial_count + 1 : body / 2;
  if (lower > body - kMinMapBoxRows) {
    lower = body - kMinMapBoxRows;
  }
  const std::size_t map_rows = body - lower;
  layout.map_box = GridRect{0, kHeaderRows, columns, map_rows};
  layout.map = GridRect{1, kHeaderRows + 1, columns - 2, map_rows - 2};
  layout.lower = GridRect{0, kHeaderRows + map_rows, columns, lower};
  layout.notice_row = rows - 2;
  layout.keys_row = rows - 1;
  return layout;
}

void render_console(const ConsoleModel& model, TextGrid& grid) {
  grid.clear();
  const ConsoleLayout layout =
      compute_layout(grid.columns(), grid.rows(), model.snapshot().fiducials.size());
  if (layout.too_small) {
    draw_too_small(grid);
    return;
  }
  draw_header(model, grid);
  draw_map(model, layout, grid);
  draw_table(model.snapshot(), layout, grid);
  draw_log(model, layout, grid);
  draw_notice_and_keys(model, layout, grid);
  if (model.help_visible()) {
    draw_help(model, grid);
  }
}

}  // namespace fidseek::console
