#include "console/console_screen.hpp"

#include <unistd.h>

#include <clocale>
#include <cstdio>
#include <stdexcept>

#include "console/console_layout.hpp"
#include "console/terminal_mode.hpp"

namespace fidseek::console {
namespace {

enum ColourPair : short { kGreen = 1, kYellow = 2, kRed = 3, kCyan = 4 };

chtype terminal_glyph(char c) {
  switch (c) {
    case glyph::kHorizontal:
      return ACS_HLINE;
    case glyph::kVertical:
      return ACS_VLINE;
    case glyph::kUpperLeft:
      return ACS_ULCORNER;
    case glyph::kUpperRight:
      return ACS_URCORNER;
    case glyph::kLowerLeft:
      return ACS_LLCORNER;
    case glyph::kLowerRight:
      return ACS_LRCORNER;
    default:
      break;
  }
  return static_cast<chtype>(static_cast<unsigned char>(ascii_of(c)));
}

chtype attributes(Style style, bool colours) {
  const auto pair = [colours](ColourPair p) -> chtype {
    return colours ? static_cast<chtype>(COLOR_PAIR(p)) : 0;
  };
  switch (style) {
    case Style::kNormal:
      return A_NORMAL;
    case Style::kTitle:
      return A_BOLD;
    case Style::kGood:
      return pair(kGreen) | (colours ? A_NORMAL : A_BOLD);
    case Style::kWarning:
      return pair(kYellow) | A_BOLD;
    case Style::kAlarm:
      return pair(kRed) | A_BOLD | (colours ? A_NORMAL : A_REVERSE);
    case Style::kDim:
      return colours ? pair(kCyan) : A_DIM;
    case Style::kHighlight:
      return A_REVERSE;
  }
  return A_NORMAL;
}

}  // namespace

ConsoleScreen::ConsoleScreen(const ScreenOptions& options) : options_(options) {
  if (isatty(STDIN_FILENO) == 0 || isatty(STDOUT_FILENO) == 0) {
    throw std::runtime_error("console: stdin and stdout must be a terminal (or use --headless)");
  }
  // Line-drawing characters follow the terminal's character set; only LC_CTYPE, so numbers in
  // logs keep their '.' whatever the locale.
  std::setlocale(LC_CTYPE, "");
  // newterm, not initscr: initscr exits the program when the terminal is unknown.
  screen_ = newterm(nullptr, stdout, stdin);
  if (screen_ == nullptr) {
    throw std::runtime_error("console: curses cannot drive this terminal (is TERM set?)");
  }
  set_term(screen_);
  cbreak();  // keys without Enter; Ctrl-C still raises SIGINT for the firmware to handle
  // Ctrl-S must not stop the terminal taking output: a redraw would block the control loop
  // (terminal_mode.hpp). curses keeps this as the program's mode; endwin restores the shell's.
  if (disable_flow_control(STDIN_FILENO)) {
    def_prog_mode();
  }
  noecho();
  nodelay(stdscr, TRUE);  // getch() never waits: the control loop is never blocked
  keypad(stdscr, TRUE);
  set_escdelay(25);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(kGreen, COLOR_GREEN, -1);
    init_pair(kYellow, COLOR_YELLOW, -1);
    init_pair(kRed, COLOR_RED, -1);
    init_pair(kCyan, COLOR_CYAN, -1);
    colours_ = true;
  }
  follow_terminal_size();
}

ConsoleScreen::~ConsoleScreen() {
  if (screen_ != nullptr) {
    endwin();
    delscreen(screen_);
  }
}

void ConsoleScreen::follow_terminal_size() {
  int rows = 0;
  int columns = 0;
  getmaxyx(stdscr, rows, columns);
  const std::size_t c = columns > 0 ? static_cast<std::size_t>(columns) : 0;
  const std::size_t r = rows > 0 ? static_cast<std::size_t>(rows) : 0;
  if (c != grid_.columns() || r != grid_.rows()) {
    grid_.resize(c, r);
    clearok(stdscr, TRUE);
    dirty_ = true;
  }
}

int ConsoleScreen::poll_keys(ConsoleModel& model) {
  int read = 0;
  while (read < options_.max_keys_per_poll) {
    const int key = getch();
    if (key == ERR) {
      break;
    }
    ++read;
    dirty_ = true;
    if (key == KEY_RESIZE) {
      follow_terminal_size();
      continue;
    }
    static_cast<void>(model.handle_key(key));  // the notice line shows the outcome
  }
  return read;
}

void ConsoleScreen::draw(const ConsoleModel& model, double now) {
  if (!drawn_once_ || dirty_ || now - last_draw_ >= options_.redraw_period) {
    redraw(model);
    last_draw_ = now;
    drawn_once_ = true;
  }
}

void ConsoleScreen::redraw(const ConsoleModel& model) {
  follow_terminal_size();
  render_console(model, grid_);
  copy_to_terminal();
  dirty_ = false;
}

void ConsoleScreen::copy_to_terminal() {
  erase();
  for (std::size_t r = 0; r < grid_.rows(); ++r) {
    for (std::size_t c = 0; c < grid_.columns(); ++c) {
      const Cell& cell = grid_.at(c, r);
      // The bottom-right cell of a terminal scrolls it when written: leave it out.
      if (r + 1 == grid_.rows() && c + 1 == grid_.columns()) {
        continue;
      }
      mvaddch(static_cast<int>(r), static_cast<int>(c),
              terminal_glyph(cell.glyph) | attributes(cell.style, colours_));
    }
  }
  refresh();  // curses sends only the cells that changed
}

}  // namespace fidseek::console
