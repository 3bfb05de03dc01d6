#include "console/console_model.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <stdexcept>

#include "console/console_keys.hpp"
#include "console/display_units.hpp"
#include "console/event_text.hpp"

namespace fidseek::console {
namespace {

// The method after `m` in mission::kAllSearchMethods, wrapping round: m cycles them all.
mission::SearchMethod next_method(mission::SearchMethod m) {
  constexpr std::size_t kCount = std::size(mission::kAllSearchMethods);
  for (std::size_t i = 0; i < kCount; ++i) {
    if (mission::kAllSearchMethods[i] == m) {
      return mission::kAllSearchMethods[(i + 1) % kCount];
    }
  }
  return mission::kAllSearchMethods[0];
}

using mission::SearchMethod;

// A speed given in m/s as a whole number of steps; false when it is not one (to 1e-6 of a
// step, far below any speed the base can tell apart).
bool whole_steps(double speed, double step, int& steps) {
  const double ratio = speed / step;
  const double rounded = std::round(ratio);
  if (std::fabs(ratio - rounded) > 1e-6 || std::fabs(rounded) > 1e6) {
    return false;
  }
  steps = static_cast<int>(rounded);
  return true;
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

// Appends `text` to the NUL-terminated `out`, cutting it at out_size - 1 characters.
void append_text(char* out, std::size_t out_size, const char* text) {
  std::size_t n = std::strlen(out);
  for (; *text != '\0' && n + 1 < out_size; ++text, ++n) {
    out[n] = *text;
  }
  out[n] = '\0';
}

const char* method_name(SearchMethod method) { return mission::to_string(method); }

}  // namespace

const char* to_string(LinkState state) {
  switch (state) {
    case LinkState::kConnecting:
      return "connecting";
    case LinkState::kConnected:
      return "connected";
    case LinkState::kLost:
      return "lost";
    case LinkState::kFault:
      return "fault";
  }
  return "?";
}

const char* to_string(IntentKind kind) {
  switch (kind) {
    case IntentKind::kNone:
      return "none";
    case IntentKind::kEmergencyStop:
      return "emergency_stop";
    case IntentKind::kAbort:
      return "abort";
    case IntentKind::kQuit:
      return "quit";
    case IntentKind::kStartRun:
      return "start_run";
    case IntentKind::kResetEmergencyStop:
      return "reset_emergency_stop";
    case IntentKind::kParkArm:
      return "park_arm";
  }
  return "?";
}

void copy_text(char* out, std::size_t size, const char* text) {
  if (size == 0) {
    return;
  }
  out[0] = '\0';
  if (text != nullptr) {
    append_text(out, size, text);
  }
}

bool LinkStatus::set_message(const char* text) {
  if (text == nullptr) {
    message[0] = '\0';
    return true;
  }
  const std::size_t length = std::strlen(text);
  const std::size_t kept = length < kLinkMessageCapacity - 1 ? length : kLinkMessageCapacity - 1;
  std::memcpy(message, text, kept);
  message[kept] = '\0';
  return kept == length;
}

ConsoleModel::ConsoleModel(const ConsoleConfig& config) : config_(config) {
  if (!positive_finite(config.speed_step)) {
    throw std::invalid_argument("console: speed_step must be positive and finite");
  }
  if (!positive_finite(config.min_speed) || !positive_finite(config.max_speed) ||
      config.min_speed > config.max_speed) {
    throw std::invalid_argument("console: need 0 < min_speed <= max_speed, both finite (m/s)");
  }
  if (!whole_steps(config.min_speed, config.speed_step, min_speed_steps_) ||
      !whole_steps(config.max_speed, config.speed_step, max_speed_steps_)) {
    throw std::invalid_argument("console: min_speed and max_speed must be multiples of speed_step");
  }
  if (!std::isfinite(config.initial_speed)) {
    throw std::invalid_argument("console: initial_speed must be finite");
  }
  if (!positive_finite(config.base_length) || !positive_finite(config.base_width) ||
      !positive_finite(config.cell_aspect) || !positive_finite(config.search_view_half_size)) {
    throw std::invalid_argument(
        "console: base_length, base_width, cell_aspect and search_view_half_size must be "
        "positive");
  }
  const double initial = std::round(config.initial_speed / config.speed_step);
  const double clamped = std::fmin(std::fmax(initial, static_cast<double>(min_speed_steps_)),
                                   static_cast<double>(max_speed_steps_));
  speed_steps_ = static_cast<int>(clamped);
  selected_method_ = config.initial_method;
}

double ConsoleModel::selected_speed() const { return speed_steps_ * config_.speed_step; }

bool ConsoleModel::run_active() const {
  return snapshot_.phase == mission::MissionPhase::kRunning || start_pending_;
}

void ConsoleModel::update(const ConsoleSnapshot& snapshot) {
  const bool first = !has_snapshot_;
  // Compare the links before the copy overwrites the previous states.
  if (!first) {
    log_link_change(snapshot.time, "base", snapshot_.base_link, snapshot.base_link);
    log_link_change(snapshot.time, "arm", snapshot_.arm_link, snapshot.arm_link);
    log_link_change(snapshot.time, "sensor", snapshot_.sensor_link, snapshot.sensor_link);
  }
  const bool was_stopped = snapshot_.emergency_stopped;
  snapshot_ = snapshot;
  has_snapshot_ = true;
  if (first) {
    const LinkStatus none;  // the first snapshot reports every link as a change
    log_link_change(snapshot.time, "base", none, snapshot.base_link, true);
    log_link_change(snapshot.time, "arm", none, snapshot.arm_link, true);
    log_link_change(snapshot.time, "sensor", none, snapshot.sensor_link, true);
  }
  if (snapshot.emergency_stopped && !was_stopped) {
    log_line(snapshot.time, "E-STOP: base stopped, arm held");
  } else if (!snapshot.emergency_stopped && was_stopped) {
    log_line(snapshot.time, "e-stop released");
  }
  for (const mission::MissionEvent& event : snapshot.events) {
    log_event(event);
  }
  if (snapshot.events_overflowed) {
    log_line(snapshot.time, "events lost: >%zu in a cycle", mission::kMaxEventsPerStep);
  }
}

void ConsoleModel::log_link_change(double time, const char* name, const LinkStatus& before,
                                   const LinkStatus& now, bool always) {
  if (before.state == now.state && !always) {
    return;
  }
  if (now.message[0] != '\0') {
    log_line(time, "%s %s: %s", name, to_string(now.state), now.message);
  } else {
    log_line(time, "%s %s", name, to_string(now.state));
  }
}

void ConsoleModel::log_event(const mission::MissionEvent& event) {
  if (event.kind == mission::EventKind::kPointReached && !config_.log_points_reached) {
    return;
  }
  char text[kLogLineLength];
  format_event(event, snapshot_, text, sizeof text);  // a truncated line is still shown
  log_line(snapshot_.time, "%s", text);               // the session clock: one clock in the pane
}

KeyOutcome ConsoleModel::handle_key(int key) {
  // The e-stop first: it must act in every state of the screen.
  if (key == keys::kEmergencyStop || key == keys::kEmergencyStopAlt || key == 'E') {
    return request_emergency_stop();
  }
  if (reset_confirmation_) {
    reset_confirmation_ = false;
    if (key == keys::kConfirm || key == 'Y') {
      reset_pending_ = true;
      log_line(snapshot_.time, "e-stop reset confirmed");
      set_notice("e-stop reset: motors on, nothing moves; r starts a run");
      return KeyOutcome::kAccepted;
    }
    set_notice("e-stop reset cancelled: still latched");
    return KeyOutcome::kAccepted;
  }
  if (quit_confirmation_) {
    quit_confirmation_ = false;
    if (key == keys::kConfirm || key == 'Y') {
      quit_pending_ = true;
      log_line(snapshot_.time, "quit key, run active");
      set_notice("quitting: the run is stopped first");
      return KeyOutcome::kAccepted;
    }
    set_notice("quit cancelled");
    return KeyOutcome::kAccepted;
  }
  switch (key) {
    case keys::kStartRun:
    case 'R':
      return request_start();
    case keys::kToggleMethod:
    case 'M':
      selected_method_ = next_method(selected_method_);
      set_notice("next run: %s", method_name(selected_method_));
      return KeyOutcome::kAccepted;
    case keys::kFaster:
    case '=':
      return change_speed(+1);
    case keys::kSlower:
    case '_':
      return change_speed(-1);
    case keys::kAbort:
    case 'A':
      abort_pending_ = true;
      start_pending_ = false;  // an abort wins over a start typed just before it
      log_line(snapshot_.time, "abort key");
      set_notice(run_active() ? "abort sent" : "abort sent (no run seems active)");
      return KeyOutcome::kAccepted;
    case keys::kQuit:
    case 'Q':
      return request_quit();
    case keys::kResetEmergencyStop:
    case 'X':
      return request_reset();
    case keys::kParkArm:
    case 'P':
      return request_park();
    case keys::kHelp:
    case '?':
      help_visible_ = !help_visible_;
      return KeyOutcome::kAccepted;
    case keys::kEscape:
      help_visible_ = false;
      return KeyOutcome::kAccepted;
    case keys::kZoom:
    case 'Z':
      view_mode_ = view_mode_ == ViewMode::kLayout ? ViewMode::kSearch : ViewMode::kLayout;
      set_notice(view_mode_ == ViewMode::kLayout ? "view: whole layout"
                                                 : "view: around the current fiducial");
      return KeyOutcome::kAccepted;
    default:
      break;
  }
  if (key > 32 && key < 127) {
    set_notice("key '%c' does nothing: h shows the keys", key);
  } else {
    set_notice("that key does nothing: h shows the keys");
  }
  return KeyOutcome::kUnknown;
}

KeyOutcome ConsoleModel::request_emergency_stop() {
  emergency_stop_pending_ = true;
  quit_confirmation_ = false;
  reset_confirmation_ = false;
  reset_pending_ = false;
  park_pending_ = false;
  if (start_pending_) {
    start_pending_ = false;
    log_line(snapshot_.time, "E-STOP key, start cancelled");
  } else {
    log_line(snapshot_.time, "E-STOP key");
  }
  set_notice("E-STOP sent");
  return KeyOutcome::kAccepted;
}

KeyOutcome ConsoleModel::request_reset() {
  if (!snapshot_.emergency_stopped || run_active()) {
    set_notice("no e-stop latched: nothing to reset");
    return KeyOutcome::kRefused;
  }
  reset_confirmation_ = true;
  set_notice("RESET E-STOP? y turns the motors on (nothing moves), any other key cancels");
  return KeyOutcome::kAccepted;
}

KeyOutcome ConsoleModel::request_park() {
  if (run_active()) {
    set_notice("a run is active: the mission moves the arm (a aborts the run)");
    return KeyOutcome::kRefused;
  }
  if (snapshot_.emergency_stopped) {
    set_notice("E-STOP LATCHED: nothing moves until x resets it");
    return KeyOutcome::kRefused;
  }
  park_pending_ = true;
  log_line(snapshot_.time, "park key");
  set_notice("parking the arm: straight up, away from the tubes");
  return KeyOutcome::kAccepted;
}

KeyOutcome ConsoleModel::request_start() {
  if (run_active()) {
    set_notice("a run is active: a aborts it");
    return KeyOutcome::kRefused;
  }
  if (snapshot_.emergency_stopped || reset_pending_) {
    set_notice("E-STOP LATCHED: x resets it (asks first), then r starts a run");
    return KeyOutcome::kRefused;
  }
  start_intent_.kind = IntentKind::kStartRun;
  start_intent_.method = selected_method_;
  start_intent_.speed = selected_speed();
  start_pending_ = true;
  log_line(snapshot_.time, "start: %s %.2f cm/s", method_name(selected_method_),
           metres_per_second_to_cm_per_second(selected_speed()));
  set_notice("start requested: %s at %.2f cm/s", method_name(selected_method_),
             metres_per_second_to_cm_per_second(selected_speed()));
  return KeyOutcome::kAccepted;
}

KeyOutcome ConsoleModel::change_speed(int steps) {
  const int wanted = speed_steps_ + steps;
  if (wanted > max_speed_steps_) {
    set_notice("speed already at the maximum, %.2f cm/s",
               metres_per_second_to_cm_per_second(selected_speed()));
    return KeyOutcome::kRefused;
  }
  if (wanted < min_speed_steps_) {
    set_notice("speed already at the minimum, %.2f cm/s",
               metres_per_second_to_cm_per_second(selected_speed()));
    return KeyOutcome::kRefused;
  }
  speed_steps_ = wanted;
  set_notice("next run: %.2f cm/s", metres_per_second_to_cm_per_second(selected_speed()));
  return KeyOutcome::kAccepted;
}

KeyOutcome ConsoleModel::request_quit() {
  if (run_active()) {
    quit_confirmation_ = true;
    set_notice("A RUN IS ACTIVE: y quits (the run is stopped), any other key stays");
    return KeyOutcome::kAccepted;
  }
  quit_pending_ = true;
  log_line(snapshot_.time, "quit key");
  set_notice("quitting");
  return KeyOutcome::kAccepted;
}

OperatorIntent ConsoleModel::poll_intent() {
  OperatorIntent intent;
  if (emergency_stop_pending_) {
    emergency_stop_pending_ = false;
    intent.kind = IntentKind::kEmergencyStop;
  } else if (abort_pending_) {
    abort_pending_ = false;
    intent.kind = IntentKind::kAbort;
  } else if (quit_pending_) {
    quit_pending_ = false;
    intent.kind = IntentKind::kQuit;
  } else if (reset_pending_) {
    reset_pending_ = false;
    intent.kind = IntentKind::kResetEmergencyStop;
  } else if (park_pending_) {
    park_pending_ = false;
    intent.kind = IntentKind::kParkArm;
  } else if (start_pending_) {
    start_pending_ = false;
    intent = start_intent_;
  }
  return intent;
}

bool ConsoleModel::note(const char* text) {
  log_line(snapshot_.time, "%s", text);
  return std::strlen(text) + 8 < kLogLineLength;  // "%6.1f " and the NUL
}

void ConsoleModel::set_notice(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(notice_, sizeof notice_, format, args);
  va_end(args);
}

void ConsoleModel::log_line(double time, const char* format, ...) {
  char body[kLogLineLength];
  va_list args;
  va_start(args, format);
  std::vsnprintf(body, sizeof body, format, args);
  va_end(args);
  // A line like the one before (a plan retried every cycle) is counted, not repeated, so it
  // cannot push everything else out of the pane.
  const bool repeated = !log_.empty() && std::strcmp(body, last_body_) == 0;
  repeats_ = repeated ? repeats_ + 1 : 1;
  if (!repeated) {
    std::memcpy(last_body_, body, sizeof body);
  }
  char line[kLogLineLength];
  std::snprintf(line, sizeof line, "%6.1f ", time);
  append_text(line, sizeof line, body);
  if (repeated) {
    char count[24];
    std::snprintf(count, sizeof count, " (x%d)", repeats_);
    append_text(line, sizeof line, count);
    log_.replace_newest(line);
  } else {
    log_.push(line);
  }
}

}  // namespace fidseek::console
