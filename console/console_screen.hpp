#pragma once
// The ncurses side of the console: the only file that talks to the terminal. It reads keys
// without ever waiting (nodelay) and copies the TextGrid that render_console() lays out to the
// screen, so the control loop is never blocked by the console on input.
//
//   ConsoleScreen screen;             // start-up: takes over the terminal, may throw
//   loop: screen.poll_keys(model);    // every cycle: keys -> model.handle_key
//         screen.draw(model, now);    // redraws every redraw_period (and after a key)
//   ~ConsoleScreen                    // gives the terminal back (endwin)
//
// Output is ordinary terminal writes: over a slow link a redraw can take a while, which is
// why redraws are rate-limited (and why a firmware with a hard deadline may want to run the
// screen in a thread of its own, handing the model over under a lock).

#include <ncurses.h>

#include "console/console_model.hpp"
#include "console/text_grid.hpp"

namespace fidseek::console {

struct ScreenOptions {
  double redraw_period = 0.1;  // s: 10 frames per second is plenty for a person
  int max_keys_per_poll = 32;  // a key flood cannot hold the loop up
};

class ConsoleScreen {
 public:
  // Throws std::runtime_error when stdin/stdout is not a terminal or curses cannot start.
  explicit ConsoleScreen(const ScreenOptions& options = ScreenOptions{});
  ~ConsoleScreen();
  ConsoleScreen(const ConsoleScreen&) = delete;
  ConsoleScreen& operator=(const ConsoleScreen&) = delete;

  // Hands every waiting key to model.handle_key, without waiting for one; handles terminal
  // resizes (KEY_RESIZE) itself. Returns the number of keys read.
  int poll_keys(ConsoleModel& model);

  // Redraws if redraw_period has passed since the last redraw (now: any monotonic clock, s),
  // or a key or resize came in since.
  void draw(const ConsoleModel& model, double now);
  // Redraws now.
  void redraw(const ConsoleModel& model);

  [[nodiscard]] const TextGrid& grid() const { return grid_; }

 private:
  void follow_terminal_size();
  void copy_to_terminal();

  ScreenOptions options_;
  SCREEN* screen_ = nullptr;
  bool colours_ = false;
  bool dirty_ = true;
  double last_draw_ = 0.0;
  bool drawn_once_ = false;
  TextGrid grid_;
};

}  // namespace fidseek::console
