#pragma once
// The operator console's view model: everything the screen shows and everything the operator
// asked for, with no terminal in it. The firmware drives it once per control cycle:
//
//   ConsoleModel console(config);            // start-up: checks the config, may throw
//   loop:
//     console.update(snapshot);              // what the robot and the mission are doing
//     screen.poll_keys(console);             // or console.handle_key(k) from anywhere
//     for (OperatorIntent i = console.poll_intent(); i.kind != IntentKind::kNone;
//          i = console.poll_intent()) { ...act on i... }
//     screen.draw(console, now);             // renders at its own rate
//
// No heap after construction: the snapshot is copied into fixed storage, text goes through
// snprintf into char arrays, the log is a fixed ring.
//
// Keys (console_keys.hpp), and what they do in every state:
//   SPACE, e, E  e-stop: always, also with the help shown or a quit waiting for confirmation
//                (which it cancels); a start typed in the same cycle is discarded.
//   r            start a run with the selected method and speed, unless a run is active or
//                the e-stop is latched (the notice says x resets it).
//   x, X         reset a latched e-stop: asks first, only y/Y confirms; the firmware turns
//                the motors on and commands no motion.
//   p, P         park the arm (straight up, away from the tubes) between runs; refused during
//                a run and while the e-stop is latched.
//   m            toggle the selected method (stochastic / spiral) for the next run.
//   + = / - _    selected speed one step up / down, within [min_speed, max_speed].
//   a            abort the run (sent even if none seems active: the firmware ignores it then).
//   q, Q         quit; while a run is active it asks first, and only y/Y confirms.
//   h ? ESC      show / hide the help overlay (h and ? toggle, ESC hides).
//   z            top-down view: whole layout / around the current fiducial.

#include <cstddef>
#include <cstdint>

#include "console/console_config.hpp"
#include "console/console_snapshot.hpp"
#include "console/log_ring.hpp"
#include "console/operator_intent.hpp"

namespace fidseek::console {

inline constexpr std::size_t kLogCapacity = 128;
inline constexpr std::size_t kLogLineLength = 192;  // a fault or refusal with its cause, whole
inline constexpr std::size_t kNoticeLength = 96;

using ConsoleLog = LogRing<kLogCapacity, kLogLineLength>;

enum class KeyOutcome : std::uint8_t {
  kAccepted,  // the key did what it says
  kRefused,   // a known key that cannot act now (speed at a limit, run already active); the
              // notice line says why
  kUnknown,   // not a console key
};

enum class ViewMode : std::uint8_t {
  kLayout,  // everything: fiducials, base, plan, tool
  kSearch,  // a square around the current fiducial (or the tool, or the base)
};

class ConsoleModel {
 public:
  // Throws std::invalid_argument naming the bad setting.
  explicit ConsoleModel(const ConsoleConfig& config);

  // Once per control cycle: takes the snapshot, turns its events and link changes into log
  // lines.
  void update(const ConsoleSnapshot& snapshot);

  // One key press (console_keys.hpp). The outcome is informational: the notice line tells the
  // operator the same.
  KeyOutcome handle_key(int key);

  // The next intent to act on, most urgent first (e-stop, abort, quit, reset, park, start
  // run), or kNone.
  // Each intent is returned once.
  [[nodiscard]] OperatorIntent poll_intent();

  // A line from the firmware for the log pane ("config loaded", "e-stop: base stopped"),
  // stamped with the last snapshot's time. Returns false when it was truncated.
  bool note(const char* text);

  [[nodiscard]] const ConsoleConfig& config() const { return config_; }
  [[nodiscard]] const ConsoleSnapshot& snapshot() const { return snapshot_; }
  [[nodiscard]] const ConsoleLog& log() const { return log_; }
  // The last key's feedback ("speed 2.25 cm/s", "run already active: a aborts it").
  [[nodiscard]] const char* notice() const { return notice_; }

  // What 'r' starts next.
  [[nodiscard]] mission::SearchMethod selected_method() const { return selected_method_; }
  [[nodiscard]] double selected_speed() const;  // m/s

  // A run is in progress, or a start is waiting to be polled.
  [[nodiscard]] bool run_active() const;
  [[nodiscard]] bool help_visible() const { return help_visible_; }
  [[nodiscard]] bool quit_confirmation_pending() const { return quit_confirmation_; }
  [[nodiscard]] bool reset_confirmation_pending() const { return reset_confirmation_; }
  [[nodiscard]] ViewMode view_mode() const { return view_mode_; }

 private:
  KeyOutcome request_emergency_stop();
  KeyOutcome request_start();
  KeyOutcome request_reset();
  KeyOutcome request_park();
  KeyOutcome change_speed(int steps);
  KeyOutcome request_quit();
  void set_notice(const char* format, ...) __attribute__((format(printf, 2, 3)));
  void log_line(double time, const char* format, ...) __attribute__((format(printf, 3, 4)));
  void log_link_change(double time, const char* name, const LinkStatus& before,
                       const LinkStatus& now, bool always = false);
  void log_event(const mission::MissionEvent& event);

  ConsoleConfig config_;
  int min_speed_steps_ = 0;
  int max_speed_steps_ = 0;
  int speed_steps_ = 0;  // selected speed = speed_steps_ * speed_step
  mission::SearchMethod selected_method_ = mission::SearchMethod::kStochastic;

  ConsoleSnapshot snapshot_;
  bool has_snapshot_ = false;

  bool emergency_stop_pending_ = false;
  bool abort_pending_ = false;
  bool quit_pending_ = false;
  bool start_pending_ = false;
  bool reset_pending_ = false;
  bool park_pending_ = false;
  OperatorIntent start_intent_;

  bool help_visible_ = false;
  bool quit_confirmation_ = false;
  bool reset_confirmation_ = false;
  ViewMode view_mode_ = ViewMode::kLayout;

  ConsoleLog log_;
  char last_body_[kLogLineLength] = {};  // the newest line without its time stamp
  int repeats_ = 0;
  char notice_[kNoticeLength] = {};
};

}  // namespace fidseek::console
