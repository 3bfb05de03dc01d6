#include "firmware/robot_run.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <ctime>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "algorithms/common/version.hpp"
#include "console/console_model.hpp"
#include "console/console_screen.hpp"
#include "console/survey_text.hpp"
#include "drivers/sensor/sensor_input.hpp"
#include "firmware/console_operator.hpp"
#include "firmware/control_cycle.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/cyton_arm.hpp"
#include "firmware/device_identity.hpp"
#include "firmware/device_paths.hpp"
#include "firmware/loop_clock.hpp"
#include "firmware/pioneer_base.hpp"
#include "firmware/realtime.hpp"
#include "firmware/run_log.hpp"
#include "firmware/run_summary.hpp"
#include "firmware/stop_signal.hpp"
#include "firmware/tool_over_tube.hpp"

namespace fidseek::firmware {

namespace {

// The three devices, built from the configuration (start-up; throws on a bad configuration).
struct RobotDevices {
  explicit RobotDevices(const FirmwareConfig& config)
      : base(config.pioneer),
        arm(std::make_unique<CytonArm>(config.cyton)),
        sensor(std::make_unique<drivers::SensorInput>(config.sensor)) {}

  void shutdown() {
    base.shutdown();
    arm->shutdown();
  }

  PioneerBase base;
  std::unique_ptr<CytonArm> arm;
  std::unique_ptr<drivers::SensorInput> sensor;
  DeviceIdentity identity;  // what bring_up() found (device_identity.hpp)
};

// What the devices say they are, after bring_up(): on stderr here, in events.log and
// summary.json by the caller.
void take_identity(const FirmwareConfig& config, RobotDevices& d) {
  d.identity.base = base_identity(d.base.client());
  d.identity.servos.clear();
  for (const drivers::cyton::ServoInfo& s : d.arm->servos().found) {
    static_cast<void>(d.identity.servos.push_back(ServoIdentity{s.id, s.model, s.firmware}));
  }
  describe_sensor(config.sensor, d.identity.sensor.data(), d.identity.sensor.size());
  std::array<char, 1024> line{};
  static_cast<void>(format_identity_line(d.identity, line.data(), line.size()));
  std::fprintf(stderr, "fidseek: devices: %s\n", line.data());
}

void log_identity(const DeviceIdentity& identity, RunLog& log) {
  std::array<char, 1024> text{};
  std::array<char, kMaxRecordLength> line{};
  const std::size_t length = format_identity_line(identity, text.data() + 9, text.size() - 9);
  static_cast<void>(length);
  std::memcpy(text.data(), "devices: ", 9);
  const std::size_t n = format_note(0, 0.0, text.data(), line.data(), line.size());
  static_cast<void>(log.append(line.data(), n, true));
}

// Polls the sensor until it reports healthy (the socket input waits for the server's line
// state) or the time is up.
bool wait_for_sensor(drivers::EdgeSource& sensor, double timeout_s) {
  MonotonicClock clock;
  const double start = clock.now();
  std::array<drivers::SensorEdge, mission::kMaxEdgesPerStep> edges{};
  static_cast<void>(sensor.start(start));
  double next = start;
  while (clock.now() - start < timeout_s && !stop_requested()) {
    const drivers::SensorPoll poll = sensor.poll(edges.data(), edges.size(), clock.now());
    if (poll.health == drivers::SensorHealth::kOk) {
      return true;
    }
    next += 0.01;
    clock.sleep_until(next);
  }
  return false;
}

// Brings the devices up; on failure returns the device at fault and its message.
struct BringUp {
  const char* device = nullptr;  // null: all up
  const char* message = "";
};
// The device paths' permanent problems (device_paths.hpp), before any retry; static text so
// BringUp can point at it.
BringUp check_device_paths(const FirmwareConfig& config) {
  static std::string problem;
  const bool socket = config.sensor.kind == drivers::SensorInputKind::kSocket;
  const struct {
    const char* device;
    const std::string& path;
    DeviceKind kind;
  } devices[] = {
      {"base", config.pioneer.port, DeviceKind::kSerialPort},
      {"arm", config.cyton.device, DeviceKind::kSerialPort},
      {"sensor", socket ? config.sensor.socket.socket_path : config.sensor.gpio.chip_path,
       socket ? DeviceKind::kUnixSocket : DeviceKind::kGpioChip},
  };
  for (const auto& d : devices) {
    problem = permanent_device_problem(d.path, d.kind);
    if (!problem.empty()) {
      return {d.device, problem.c_str()};
    }
  }
  return {};
}

// The base comes up last: from its first step on, the Pioneer client's host-stall guard
// (pioneer.host_stall_s) expects a step at least that often, and only the loop steps it after
// start-up, so nothing slow (arm start-up, the sensor wait, building the mission) may sit
// between the base's connection and the loop's first cycle.
BringUp bring_up(const FirmwareConfig& config, RobotDevices& d) {
  if (const BringUp permanent = check_device_paths(config); permanent.device != nullptr) {
    return permanent;
  }
  std::fprintf(stderr, "fidseek: connecting to the arm on %s\n", config.cyton.device.c_str());
  if (!d.arm->connect()) {
    return {"arm", d.arm->message()};
  }
  std::fprintf(stderr, "fidseek: waiting for the sensor\n");
  if (!wait_for_sensor(d.sensor->source(), config.control.startup_timeout_s)) {
    return {"sensor",
            stop_requested() ? "start-up interrupted by a signal" : d.sensor->source().message()};
  }
  std::fprintf(stderr, "fidseek: connecting to the base on %s\n", config.pioneer.port.c_str());
  if (!d.base.connect(config.control.startup_timeout_s)) {
    return {"base", d.base.message()};
  }
  return {};
}

// Where a run's messages go: stderr when headless; under the console its log pane, since stderr
// is the console's own terminal and a line written there lands in the middle of the ncurses
// screen. A long message goes to the pane in pieces, split after "; ", so nothing is cut.
struct MessageSink {
  console::ConsoleModel* console = nullptr;

  void say(const char* text) const {
    if (console == nullptr) {
      std::fprintf(stderr, "fidseek: %s\n", text);
      return;
    }
    constexpr std::size_t kPiece = console::kLogLineLength - 8;  // room beside the time stamp
    std::array<char, kPiece> piece{};
    const char* rest = text;
    while (*rest != '\0') {
      std::size_t n = std::strlen(rest);
      if (n >= kPiece) {  // the last "; " that fits, else a hard cut
        n = kPiece - 1;
        for (std::size_t k = kPiece - 1; k > 1; --k) {
          if (rest[k - 2] == ';' && rest[k - 1] == ' ') {
            n = k;
            break;
          }
        }
      }
      std::memcpy(piece.data(), rest, n);
      piece[n] = '\0';
      static_cast<void>(console->note(piece.data()));
      rest += n;
    }
  }
};

void emit_summary(const RunSummary& summary, RunLog* log, std::FILE* out,
                  const MessageSink& sink = MessageSink{}) {
  static std::array<char, kMaxSummaryLength> text;
  const std::size_t n = format_summary_json(summary, text.data(), text.size());
  if (n == 0) {
    sink.say("the summary does not fit its buffer");
    return;
  }
  if (log != nullptr && !log->write_summary(text.data(), n)) {
    std::array<char, 512> message{};
    std::snprintf(message.data(), message.size(), "cannot write the summary: %s",
                  log->last_error());
    sink.say(message.data());
  }
  if (out != nullptr) {
    std::fwrite(text.data(), 1, n, out);
    std::fflush(out);
  }
}

std::unique_ptr<RunLog> open_run_log(const FirmwareConfig& config,
                                     const MessageSink& sink = MessageSink{}) {
  auto log = std::make_unique<RunLog>(config.log.dir, mission::to_string(config.mission.method),
                                      std::time(nullptr));
  if (!config.source.empty() && !log->copy_config(config.source)) {
    sink.say(log->last_error());
  }
  // The header: what a replay needs beside config.toml (the command line's overrides).
  std::array<char, kMaxRecordLength> line{};
  std::array<char, 512> text{};
  std::snprintf(text.data(), text.size(),
                "fidseek %s run log v2: method %s speed_m_s %.17g heading_rad %.17g seed %llu "
                "rate_hz %.17g start_heading_rad %.17g config config.toml",
                version_string(), mission::to_string(config.mission.method),
                config.mission.base_speed, config.mission.base_heading,
                static_cast<unsigned long long>(config.mission.seed), config.control.rate_hz,
                config.start_heading);
  const std::size_t n = format_note(0, 0.0, text.data(), line.data(), line.size());
  static_cast<void>(log->append(line.data(), n, true));
  return log;
}

void log_startup_fault(RunLog& log, const char* device, const char* message) {
  std::array<char, kMaxRecordLength> line{};
  const std::size_t n = format_fault(0, 0.0, device, message, line.data(), line.size());
  static_cast<void>(log.append(line.data(), n, true));
}

// The loop's thread (realtime.hpp): says what real-time settings it got, then runs the loop.
struct LoopThread {
  ControlLoop* loop = nullptr;
  RunLog* log = nullptr;
  RealtimeReport* realtime = nullptr;
  // Run in the loop's thread while the session's thread waits for it: the console is not
  // touched by two threads at once.
  const MessageSink* sink = nullptr;
  RunOutcome outcome = RunOutcome::kDeviceFault;
};

void run_loop_thread(void* p) {
  LoopThread& t = *static_cast<LoopThread*>(p);
  std::array<char, kMaxRecordLength> line{};
  std::array<char, 640> text{};
  // Not durable (no fdatasync here, between the base's last start-up step and the first
  // cycle): the notes reach the medium with the first event's sync.
  std::snprintf(text.data(), text.size(), "realtime: %s", t.realtime->summary.data());
  std::size_t n = format_note(0, 0.0, text.data(), line.data(), line.size());
  static_cast<void>(t.log->append(line.data(), n, false));
  if (t.realtime->warning[0] != '\0') {
    std::snprintf(text.data(), text.size(), "warning: %s", t.realtime->warning.data());
    t.sink->say(text.data());
    std::snprintf(text.data(), text.size(), "realtime warning: %s", t.realtime->warning.data());
    n = format_note(0, 0.0, text.data(), line.data(), line.size());
    static_cast<void>(t.log->append(line.data(), n, false));
  }
  t.outcome = t.loop->run();
}

// One run with devices that are up and its mission built: the loop, the summary. The devices
// stay up. Its messages go to `sink` (MessageSink: stderr, or the console's log pane); its
// start and outcome only headless, since the console shows both already. `arm_held`, when
// given, says whether the stop held the arm at its present position.
RunOutcome run_one(const FirmwareConfig& config, mission::FiducialSearchMission& mission,
                   const RealtimeReport& startup, RobotDevices& d, RunLog& log,
                   OperatorConsole* console, std::FILE* out,
                   const MessageSink& sink = MessageSink{}, bool* arm_held = nullptr) {
  const bool headless = sink.console == nullptr;
  MonotonicClock clock;
  const double epoch = clock.now();
  {
    // The mission clock's origin on CLOCK_MONOTONIC: lines the run up with anything else
    // stamped on that clock on this host (fidseek-sim serve --truth-dir records the simulated
    // world's truth on it). A note, so readers of earlier logs are not affected.
    std::array<char, kMaxRecordLength> line{};
    std::array<char, 96> text{};
    std::snprintf(text.data(), text.size(), "mission clock epoch CLOCK_MONOTONIC %.9f s", epoch);
    const std::size_t n = format_note(0, 0.0, text.data(), line.data(), line.size());
    static_cast<void>(log.append(line.data(), n, true));
  }
  const OdometryFrame frame{config.mission.start_position, config.start_heading};
  const CycleDevices devices{d.base, *d.arm, d.sensor->source()};
  ControlCycle cycle(devices, mission, &log, frame, epoch);
  ControlLoop loop(cycle, config.control, clock, console, &log, &stop_requested);
  log_identity(d.identity, log);
  if (headless) {
    std::fprintf(stderr, "fidseek: running (%s at %.2f cm/s, %.0f Hz), log %s\n",
                 mission::to_string(config.mission.method), config.mission.base_speed * 100.0,
                 config.control.rate_hz, log.folder().c_str());
  }
  RealtimeReport realtime = startup;  // memory locking was done once, at start-up
  LoopThread thread{&loop, &log, &realtime, &sink};
  run_realtime(config.realtime, realtime, &run_loop_thread, &thread);
  const RunOutcome outcome = thread.outcome;
  if (console != nullptr) {  // the last cycle's events and the stop reason
    LoopView view;
    view.time = clock.now() - epoch;
    view.outcome = outcome;
    view.stop_reason = cycle.stop_reason();
    view.mission = &mission;
    view.inputs = &cycle.inputs();
    view.outputs = &cycle.outputs();
    view.statistics = &loop.statistics();
    static_cast<void>(console->poll(view));
  }
  RunSummary summary;
  summary.run_folder = log.folder().c_str();
  summary.mission = &mission;
  summary.outcome = outcome;
  summary.reason = cycle.stop_reason();
  summary.duration_s = clock.now() - epoch;
  summary.cycles = cycle.cycles();
  summary.lost_records = cycle.lost_records() + log.write_failures();
  summary.lost_sensor_edges = cycle.lost_sensor_edges();
  summary.statistics = &loop.statistics();
  summary.scheduling = realtime.summary.data();
  summary.devices = &d.identity;
  emit_summary(summary, &log, out, sink);
  if (headless) {
    std::fprintf(stderr, "fidseek: %s%s%s\n", to_string(outcome),
                 cycle.stop_reason()[0] != '\0' ? ": " : "", cycle.stop_reason());
  }
  if (arm_held != nullptr) {
    *arm_held = cycle.arm_held();
  }
  return outcome;
}

// The park pose: every joint at 0, the arm straight up (reference/cyton-dynamixel.md: ~0.72 m
// from the plate to the tool), the tool far above the 66.7 mm tubes and its beam pointing up,
// so nothing reflects it. Slow (0.3 rad/s per joint): an operator is watching.
constexpr double kParkSpeed = 0.3;  // rad/s

// A run starts from the configured start pose: the base within 2 cm of it (the start-pose
// error the mission expects is 99 % inside 1 cm, DESIGN.md), or the operator confirms it is
// there by pressing r again within 10 s (the odometry may not know it was carried back).
constexpr double kStartTolerance = 0.02;      // m
constexpr double kStartConfirmWindow = 10.0;  // s

// True when the park goal went out (the arm moves).
bool park_arm(CytonArm& arm, console::ConsoleModel& model, bool latched) {
  if (latched) {  // the console refuses too: nothing moves while the e-stop is latched
    model.note("park refused: the e-stop is latched");
    return false;
  }
  const bool sent =
      arm.write_goal(JointVector::Zero(), JointVector::Constant(kParkSpeed)) == DeviceStatus::kOk;
  model.note(sent ? "arm parking: straight up at 0.3 rad/s" : arm.message());
  return sent;
}

void link_status(console::LinkStatus& status, bool ok, const char* message) {
  status.state = ok ? console::LinkState::kConnected : console::LinkState::kFault;
  status.set_message(ok ? "" : message);
}

}  // namespace

int run_on_robot(const FirmwareConfig& config, OperatorConsole* console, std::FILE* summary_out) {
  if (!install_stop_signals()) {
    std::fprintf(stderr, "fidseek: cannot install the SIGINT/SIGTERM handler\n");
    return kExitStartup;
  }
  std::unique_ptr<RobotDevices> devices;
  std::unique_ptr<mission::FiducialSearchMission> mission;
  try {
    devices = std::make_unique<RobotDevices>(config);
    // The mission (its reach: thousands of IK solves) before the devices come up: once the
    // base's link is open the loop must start within the client's stall bound, or the base is
    // stopped.
    mission = std::make_unique<mission::FiducialSearchMission>(config.mission);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s: %s\n", config.source.c_str(), e.what());
    return kExitConfiguration;
  }
  RealtimeReport realtime;
  lock_memory(config.realtime, realtime);
  std::unique_ptr<RunLog> log;
  try {
    log = open_run_log(config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s\n", e.what());  // "run log: cannot create ..."
    return kExitLogFolder;
  }
  std::fprintf(stderr, "fidseek: run log %s\n", log->folder().c_str());
  const BringUp up = bring_up(config, *devices);
  take_identity(config, *devices);
  if (up.device != nullptr) {
    std::fprintf(stderr, "fidseek: %s: %s\n", up.device, up.message);
    log_identity(devices->identity, *log);
    log_startup_fault(*log, up.device, up.message);
    devices->shutdown();
    std::array<char, 512> reason{};
    std::snprintf(reason.data(), reason.size(), "start-up: %s: %s", up.device, up.message);
    RunSummary summary;
    summary.outcome = RunOutcome::kDeviceFault;
    summary.reason = reason.data();
    summary.run_folder = log->folder().c_str();
    summary.devices = &devices->identity;
    summary.method = mission::to_string(config.mission.method);
    summary.speed_m_s = config.mission.base_speed;
    emit_summary(summary, log.get(), summary_out);
    return kExitStartup;
  }
  const RunOutcome outcome =
      run_one(config, *mission, realtime, *devices, *log, console, summary_out);
  // STOP and CLOSE the base; the arm keeps torque on at its held goal.
  devices->shutdown();
  std::array<char, kMaxRecordLength> line{};
  // After a device fault the base may be the device that is gone: say what was attempted.
  const char* closing = outcome == RunOutcome::kDeviceFault
                            ? "closed: base STOP + CLOSE attempted (see the safe-stop record), "
                              "arm port closed"
                            : "closed: base STOP + CLOSE sent, arm port closed";
  const std::size_t n = format_note(0, 0.0, closing, line.data(), line.size());
  static_cast<void>(log->append(line.data(), n, true));
  return outcome == RunOutcome::kFinished ? kExitCompleted : kExitNotCompleted;
}

int run_console_session(const FirmwareConfig& config) {
  if (!install_stop_signals()) {
    std::fprintf(stderr, "fidseek: cannot install the SIGINT/SIGTERM handler\n");
    return kExitStartup;
  }
  std::unique_ptr<RobotDevices> devices;
  std::unique_ptr<console::ConsoleModel> model;
  std::unique_ptr<mission::FiducialSearchMission> probe;
  try {
    devices = std::make_unique<RobotDevices>(config);
    console::ConsoleConfig console_config;
    console_config.initial_method = config.mission.method;
    console_config.initial_speed = config.mission.base_speed;
    model = std::make_unique<console::ConsoleModel>(console_config);
    // The reach, computed once for every run of the session.
    probe = std::make_unique<mission::FiducialSearchMission>(config.mission);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s: %s\n", config.source.c_str(), e.what());
    return kExitConfiguration;
  }
  RealtimeReport realtime;
  lock_memory(config.realtime, realtime);
  const BringUp up = bring_up(config, *devices);
  take_identity(config, *devices);
  if (up.device != nullptr) {
    std::fprintf(stderr, "fidseek: %s: %s\n", up.device, up.message);
    devices->shutdown();
    return kExitStartup;
  }
  std::unique_ptr<console::ConsoleScreen> screen;
  try {
    screen = std::make_unique<console::ConsoleScreen>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s (use --headless --run without a terminal)\n", e.what());
    devices->shutdown();
    return kExitUsage;
  }
  ConsoleOperator op(*model, screen.get());
  const MessageSink sink{model.get()};  // from here on stderr is the screen
  op.set_config_file(config.source.c_str());
  const DeviceLabels labels = device_labels(devices->identity);
  op.set_device_labels(labels.base.data(), labels.arm.data(), labels.sensor.data());
  model->note("devices up: r starts a run, SPACE is the e-stop");
  char leans[console::kLogLineLength - 8];  // note() stamps the time in front
  if (console::format_surveyed_leans(config.mission.tilt.tube_leans, leans, sizeof leans)) {
    model->note(leans);  // what the 6DOF methods will lean each tube's search on
  }

  int exit_code = kExitCompleted;
  MonotonicClock clock;
  double next = clock.now();
  // The e-stop latch (key, signal-free controller e-stop, or a run that ended on one): the
  // base's motors stay off, reconnects do not ENABLE, no run starts, until the operator's reset.
  std::uint64_t e_stop_ignored_until = 0;  // SIP sequence
  double start_confirmed_until = 0.0;      // a second r before this starts anyway
  // A sensor on after a finished run: the tool over a tube, not a stuck sensor, for as long
  // as the arm holds the run's last pose (tool_over_tube.hpp). The first idle cycle's poll
  // after the run gives the line's level.
  ToolOverTube tool_over_tube;
  bool run_just_finished = false;
  bool ended_at_tube = false;  // the run's last fiducial fired and the stop held the arm there
  const auto latch = [&](const char* cause) {
    devices->base.latch_motors_off();
    op.set_emergency_stopped(true);
    op.set_fault(cause);
  };
  std::array<drivers::SensorEdge, mission::kMaxEdgesPerStep> edges{};
  console::LinkStatus base_link;
  console::LinkStatus arm_link;
  console::LinkStatus sensor_link;
  const double period = 1.0 / config.control.rate_hz;
  while (!stop_requested() && !op.quit_requested()) {
    clock.sleep_until(next);
    next += period;
    const double now = clock.now();
    // Idle: keep the base's link alive and show what the devices say.
    const BaseReading base = devices->base.update(now);
    const drivers::PioneerClient& client = devices->base.client();
    const bool controller_e_stop = client.connected() && client.has_odometry() &&
                                   client.odometry().base.e_stop &&
                                   client.odometry().sequence > e_stop_ignored_until;
    link_status(base_link, !base.fault, devices->base.message());
    op.set_idle_base(
        base.has_odometry,
        config.mission.start_position + rotate(config.start_heading, Vec2(base.x, base.y)),
        config.start_heading + base.heading, base.speed);
    if (controller_e_stop && devices->base.motors_latched_off()) {
      link_status(base_link, true, "");  // an e-stop, not a broken link: the header says so
      static_cast<void>(base_link.set_message("motors off (e-stop)"));
    }
    ArmReading arm;
    link_status(arm_link, devices->arm->read(arm) == DeviceStatus::kOk, devices->arm->message());
    const drivers::SensorPoll poll =
        devices->sensor->source().poll(edges.data(), edges.size(), now);
    if (run_just_finished) {
      run_just_finished = false;
      tool_over_tube.run_finished(poll.active, ended_at_tube);
      if (poll.active && ended_at_tube) {
        model->note(
            "the run ended with the sensor on: the tool holds over a tube; p parks the arm");
      }
    }
    const bool held_over_tube = tool_over_tube.update(now, poll.active);
    if (tool_over_tube.came_on()) {
      model->note("sensor on: the tool holds over the last run's tube; p parks the arm");
    }
    if (tool_over_tube.left_tube()) {
      model->note(tool_over_tube.holding()
                      ? "sensor reads off; the arm still holds over the tube, p parks it"
                      : "sensor reads off: the tool has left the tube");
    }
    link_status(sensor_link, poll.health == drivers::SensorHealth::kOk || held_over_tube,
                devices->sensor->source().message());
    if (held_over_tube) {
      static_cast<void>(sensor_link.set_message("on tube"));
    }
    // A sensor that goes unhealthy while idle (stuck on, lost) is a fault with its cause in
    // full on the detail rows (its link slot holds a few words only). It replaces the last
    // run's stop reason (the log keeps that), not a latched e-stop's cause.
    if (poll.health != drivers::SensorHealth::kOk && !held_over_tube &&
        !devices->base.motors_latched_off() && std::strncmp(op.fault(), "sensor:", 7) != 0) {
      std::array<char, console::kDetailCapacity> cause{};
      const char* message = devices->sensor->source().message();
      std::snprintf(cause.data(), cause.size(), "sensor: %s",
                    message[0] != '\0' ? message : drivers::describe(poll.health));
      op.set_fault(cause.data());
      model->note(cause.data());
    }
    // A sensor fault (the driver's stuck line, or the mission's) clears once the sensor is
    // healthy and reads off again: the next run can start.
    if (poll.health == drivers::SensorHealth::kOk && !poll.fired() && !op.snapshot_fault_empty() &&
        (std::strncmp(op.fault(), "sensor:", 7) == 0 ||
         std::strstr(op.fault(), "sensor stuck") != nullptr)) {
      op.set_fault(nullptr);
      model->note("sensor reads off again: sensor fault cleared");
    }
    // The controller's own e-stop (its button, or the E_STOP of a run) latches like the key.
    if (controller_e_stop && !devices->base.motors_latched_off()) {
      latch("base: the controller reports its e-stop");
      model->note("controller e-stop: latched, x resets");
    }
    const console::OperatorIntent intent =
        op.poll_idle(base_link, arm_link, sensor_link, config.mission.fiducials);
    if (intent.kind == console::IntentKind::kEmergencyStop) {
      static_cast<void>(devices->base.emergency_stop());
      latch("operator: e-stop key");
      model->note("e-stop: E_STOP sent, motors held off");
    }
    if (intent.kind == console::IntentKind::kResetEmergencyStop &&
        devices->base.motors_latched_off()) {
      const bool sent = devices->base.reset_emergency_stop();
      // SIPs sent before the controller saw ENABLE still carry its e-stop flag.
      e_stop_ignored_until = client.odometry().sequence + 3;
      op.set_emergency_stopped(false);
      op.set_fault(nullptr);
      model->note(sent ? "e-stop reset: ENABLE sent, no motion commanded"
                       : "e-stop reset: base not connected, motors on at its next connect");
    }
    if (intent.kind == console::IntentKind::kParkArm) {
      if (park_arm(*devices->arm, *model, devices->base.motors_latched_off())) {
        tool_over_tube.parking(now, arm.joints.cwiseAbs().maxCoeff(), kParkSpeed);
      }
    }
    if (intent.kind != console::IntentKind::kStartRun) {
      continue;
    }
    if (devices->base.motors_latched_off()) {  // the console refuses too: belt and braces
      model->note("start refused: the e-stop is latched (x resets it)");
      continue;
    }
    if (held_over_tube) {
      model->note(
          "start refused: the sensor reads on, the tool still over the last run's tube; p parks "
          "the arm");
      continue;
    }
    // The start pose: the odometry counts from the last SETO, which was at the configured
    // start (the session's connect, or the last run's start, itself checked here).
    const double away = client.has_odometry()
                            ? std::hypot(client.odometry().base.x_m, client.odometry().base.y_m)
                            : 0.0;
    if (away > kStartTolerance && now > start_confirmed_until) {
      std::array<char, 160> text{};
      std::snprintf(text.data(), text.size(),
                    "start refused: base %.2f m from the start (> %.2f m); move it back, or r "
                    "again within %.0f s if it is back",
                    away, kStartTolerance, kStartConfirmWindow);
      model->note(text.data());
      start_confirmed_until = now + kStartConfirmWindow;
      continue;
    }
    start_confirmed_until = 0.0;
    FirmwareConfig run_config = config;
    run_config.mission.method = intent.method;
    run_config.mission.base_speed = intent.speed;
    // The log and the mission before the base is prepared: from its last start-up step on,
    // only the loop may keep the base waiting (bring_up()).
    std::unique_ptr<RunLog> log;
    std::unique_ptr<mission::FiducialSearchMission> mission;
    try {
      log = open_run_log(run_config, sink);
      mission =
          std::make_unique<mission::FiducialSearchMission>(run_config.mission, probe->reach());
    } catch (const std::exception& e) {
      model->note(e.what());
      continue;
    }
    if (!devices->base.prepare_run(config.control.startup_timeout_s)) {
      model->note(devices->base.message());
      continue;
    }
    op.set_fault(nullptr);
    op.set_run_folder(log->folder().c_str());
    tool_over_tube = ToolOverTube{};  // the run moves the arm: whatever it held over is gone
    {
      bool arm_held = false;
      const RunOutcome outcome =
          run_one(run_config, *mission, realtime, *devices, *log, &op, nullptr, sink, &arm_held);
      model->note(to_string(outcome));
      run_just_finished = outcome == RunOutcome::kFinished;
      // Held, the tool stays where the last fiducial fired; not held, it keeps its last goal
      // and may be moving off the tube.
      ended_at_tube = arm_held && !mission->records().empty() &&
                      mission->records().back().state == mission::FiducialState::kIntercepted;
      if (outcome == RunOutcome::kEmergencyStop) {
        latch("operator: emergency stop during the run");
      }
      if (outcome == RunOutcome::kSignalled) {
        exit_code = kExitNotCompleted;
      }
    }
    next = clock.now();
  }
  screen.reset();  // the terminal back before the last messages
  devices->shutdown();
  std::fprintf(stderr, "fidseek: session ended (%s)\n",
               op.quit_requested() ? "operator quit" : "signal");
  return stop_requested() ? kExitNotCompleted : exit_code;
}

}  // namespace fidseek::firmware
