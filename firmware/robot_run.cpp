#include "firmware/robot_run.hpp"

#include <array>
#include <ctime>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>

#include "algorithms/common/version.hpp"
#include "console/console_model.hpp"
#include "console/console_screen.hpp"
#include "drivers/sensor/sensor_input.hpp"
#include "firmware/console_operator.hpp"
#include "firmware/control_cycle.hpp"
#include "firmware/control_loop.hpp"
#include "firmware/cyton_arm.hpp"
#include "firmware/loop_clock.hpp"
#include "firmware/pioneer_base.hpp"
#include "firmware/run_log.hpp"
#include "firmware/run_summary.hpp"
#include "firmware/stop_signal.hpp"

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
};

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
BringUp bring_up(const FirmwareConfig& config, RobotDevices& d) {
  std::fprintf(stderr, "fidseek: connecting to the base on %s\n", config.pioneer.port.c_str());
  if (!d.base.connect(config.control.startup_timeout_s)) {
    return {"base", d.base.message()};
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
  return {};
}

void emit_summary(const RunSummary& summary, RunLog* log, std::FILE* out) {
  static std::array<char, kMaxSummaryLength> text;
  const std::size_t n = format_summary_json(summary, text.data(), text.size());
  if (n == 0) {
    std::fprintf(stderr, "fidseek: the summary does not fit its buffer\n");
    return;
  }
  if (log != nullptr && !log->write_summary(text.data(), n)) {
    std::fprintf(stderr, "fidseek: cannot write the summary: %s\n", log->last_error());
  }
  if (out != nullptr) {
    std::fwrite(text.data(), 1, n, out);
    std::fflush(out);
  }
}

std::unique_ptr<RunLog> open_run_log(const FirmwareConfig& config) {
  auto log = std::make_unique<RunLog>(config.log.dir, mission::to_string(config.mission.method),
                                      std::time(nullptr));
  if (!config.source.empty() && !log->copy_config(config.source)) {
    std::fprintf(stderr, "fidseek: %s\n", log->last_error());
  }
  // The header: what a replay needs beside config.toml (the command line's overrides).
  std::array<char, kMaxRecordLength> line{};
  std::array<char, 512> text{};
  std::snprintf(text.data(), text.size(),
                "fidseek %s run log v1: method %s speed_m_s %.17g heading_rad %.17g seed %llu "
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

// One run with devices that are up: the mission, the loop, the summary. The devices stay up.
RunOutcome run_one(const FirmwareConfig& config, const kinematics::ReachLimits* reach,
                   RobotDevices& d, RunLog& log, OperatorConsole* console, std::FILE* out) {
  mission::FiducialSearchMission mission =
      reach != nullptr ? mission::FiducialSearchMission(config.mission, *reach)
                       : mission::FiducialSearchMission(config.mission);
  MonotonicClock clock;
  const double epoch = clock.now();
  const OdometryFrame frame{config.mission.start_position, config.start_heading};
  const CycleDevices devices{d.base, *d.arm, d.sensor->source()};
  ControlCycle cycle(devices, mission, &log, frame, epoch);
  ControlLoop loop(cycle, config.control, clock, console, &log, &stop_requested);
  std::fprintf(stderr, "fidseek: running (%s at %.2f cm/s, %.0f Hz), log %s\n",
               mission::to_string(config.mission.method), config.mission.base_speed * 100.0,
               config.control.rate_hz, log.folder().c_str());
  const RunOutcome outcome = loop.run();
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
  emit_summary(summary, &log, out);
  std::fprintf(stderr, "fidseek: %s%s%s\n", to_string(outcome),
               cycle.stop_reason()[0] != '\0' ? ": " : "", cycle.stop_reason());
  return outcome;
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
  kinematics::ReachLimits reach;
  try {
    devices = std::make_unique<RobotDevices>(config);
    // The reach (thousands of IK solves) before the devices come up: once the base's link is
    // open the loop must start within the client's stall bound, or the base is stopped.
    reach = mission::FiducialSearchMission(config.mission).reach();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s: %s\n", config.source.c_str(), e.what());
    return kExitConfiguration;
  }
  std::unique_ptr<RunLog> log;
  try {
    log = open_run_log(config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s\n", e.what());
    return kExitStartup;
  }
  std::fprintf(stderr, "fidseek: run log %s\n", log->folder().c_str());
  const BringUp up = bring_up(config, *devices);
  if (up.device != nullptr) {
    std::fprintf(stderr, "fidseek: %s: %s\n", up.device, up.message);
    log_startup_fault(*log, up.device, up.message);
    devices->shutdown();
    std::array<char, 512> reason{};
    std::snprintf(reason.data(), reason.size(), "start-up: %s: %s", up.device, up.message);
    RunSummary summary;
    summary.outcome = RunOutcome::kDeviceFault;
    summary.reason = reason.data();
    summary.run_folder = log->folder().c_str();
    summary.method = mission::to_string(config.mission.method);
    summary.speed_m_s = config.mission.base_speed;
    emit_summary(summary, log.get(), summary_out);
    return kExitStartup;
  }
  RunOutcome outcome = RunOutcome::kDeviceFault;
  try {
    outcome = run_one(config, &reach, *devices, *log, console, summary_out);
  } catch (const std::exception& e) {  // the mission refused its configuration (start-up)
    std::fprintf(stderr, "fidseek: %s\n", e.what());
    devices->shutdown();
    return kExitConfiguration;
  }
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
  const BringUp up = bring_up(config, *devices);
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
  model->note("devices up: r starts a run, SPACE is the e-stop");

  int exit_code = kExitCompleted;
  MonotonicClock clock;
  const double session_start = clock.now();
  double next = session_start;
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
    link_status(base_link, !base.fault, devices->base.message());
    ArmReading arm;
    link_status(arm_link, devices->arm->read(arm) == DeviceStatus::kOk, devices->arm->message());
    const drivers::SensorPoll poll =
        devices->sensor->source().poll(edges.data(), edges.size(), now);
    link_status(sensor_link, poll.health == drivers::SensorHealth::kOk,
                devices->sensor->source().message());
    const console::OperatorIntent intent = op.poll_idle(now - session_start, base_link, arm_link,
                                                        sensor_link, config.mission.fiducials);
    if (intent.kind == console::IntentKind::kEmergencyStop) {
      static_cast<void>(devices->base.emergency_stop());
      op.set_emergency_stopped(true);
      model->note("e-stop: E_STOP sent");
    }
    if (intent.kind != console::IntentKind::kStartRun) {
      continue;
    }
    FirmwareConfig run_config = config;
    run_config.mission.method = intent.method;
    run_config.mission.base_speed = intent.speed;
    if (!devices->base.prepare_run(config.control.startup_timeout_s)) {
      model->note(devices->base.message());
      continue;
    }
    op.set_emergency_stopped(false);
    try {
      std::unique_ptr<RunLog> log = open_run_log(run_config);
      const RunOutcome outcome = run_one(run_config, &probe->reach(), *devices, *log, &op, nullptr);
      model->note(to_string(outcome));
      if (outcome == RunOutcome::kEmergencyStop) {
        op.set_emergency_stopped(true);
      }
      if (outcome == RunOutcome::kSignalled) {
        exit_code = kExitNotCompleted;
      }
    } catch (const std::exception& e) {
      model->note(e.what());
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
