#include "firmware/robot_run.hpp"

#include <array>
#include <ctime>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>

#include "algorithms/common/version.hpp"
#include "drivers/sensor/sensor_input.hpp"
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

}  // namespace

int run_on_robot(const FirmwareConfig& config, OperatorConsole* console, std::FILE* summary_out) {
  if (!install_stop_signals()) {
    std::fprintf(stderr, "fidseek: cannot install the SIGINT/SIGTERM handler\n");
    return kExitStartup;
  }
  // Configuration-level objects first: nothing has moved yet if they refuse.
  std::unique_ptr<mission::FiducialSearchMission> mission;
  std::unique_ptr<drivers::SensorInput> sensor;
  std::unique_ptr<CytonArm> arm;
  try {
    mission = std::make_unique<mission::FiducialSearchMission>(config.mission);
    sensor = std::make_unique<drivers::SensorInput>(config.sensor);
    arm = std::make_unique<CytonArm>(config.cyton);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s: %s\n", config.source.c_str(), e.what());
    return kExitConfiguration;
  }
  PioneerBase base(config.pioneer);

  std::unique_ptr<RunLog> log;
  try {
    log = std::make_unique<RunLog>(config.log.dir, mission::to_string(config.mission.method),
                                   std::time(nullptr));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s\n", e.what());
    return kExitStartup;
  }
  if (!config.source.empty() && !log->copy_config(config.source)) {
    std::fprintf(stderr, "fidseek: %s\n", log->last_error());
  }
  std::fprintf(stderr, "fidseek: run log %s\n", log->folder().c_str());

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
  const double header_time = MonotonicClock::monotonic_seconds();
  std::size_t n = format_note(0, 0.0, text.data(), line.data(), line.size());
  static_cast<void>(log->append(line.data(), n, true));

  RunSummary summary;
  summary.run_folder = log->folder().c_str();
  summary.mission = mission.get();
  auto startup_failed = [&](const char* device, const char* message) {
    std::fprintf(stderr, "fidseek: %s: %s\n", device, message);
    n = format_fault(0, MonotonicClock::monotonic_seconds() - header_time, device, message,
                     line.data(), line.size());
    static_cast<void>(log->append(line.data(), n, true));
    base.shutdown();
    arm->shutdown();
    summary.outcome = RunOutcome::kDeviceFault;
    std::snprintf(text.data(), text.size(), "start-up: %s: %s", device, message);
    summary.reason = text.data();
    emit_summary(summary, log.get(), summary_out);
    return kExitStartup;
  };

  std::fprintf(stderr, "fidseek: connecting to the base on %s\n", config.pioneer.port.c_str());
  if (!base.connect(config.control.startup_timeout_s)) {
    return startup_failed("base", base.message());
  }
  std::fprintf(stderr, "fidseek: connecting to the arm on %s\n", config.cyton.device.c_str());
  if (!arm->connect()) {
    return startup_failed("arm", arm->message());
  }
  std::fprintf(stderr, "fidseek: waiting for the sensor\n");
  if (!wait_for_sensor(sensor->source(), config.control.startup_timeout_s)) {
    return startup_failed("sensor", stop_requested() ? "start-up interrupted by a signal"
                                                     : sensor->source().message());
  }

  MonotonicClock clock;
  const double epoch = clock.now();
  const OdometryFrame frame{config.mission.start_position, config.start_heading};
  const CycleDevices devices{base, *arm, sensor->source()};
  ControlCycle cycle(devices, *mission, log.get(), frame, epoch);
  ControlLoop loop(cycle, config.control, clock, console, log.get(), &stop_requested);
  std::fprintf(stderr, "fidseek: running (%s at %.2f cm/s, %.0f Hz)\n",
               mission::to_string(config.mission.method), config.mission.base_speed * 100.0,
               config.control.rate_hz);
  const RunOutcome outcome = loop.run();

  // STOP and CLOSE the base; the arm keeps torque on at its held goal.
  base.shutdown();
  arm->shutdown();
  cycle.note(clock.now(), "closed: base STOP + CLOSE sent, arm port closed with torque on");

  summary.outcome = outcome;
  summary.reason = cycle.stop_reason();
  summary.duration_s = clock.now() - epoch;
  summary.cycles = cycle.cycles();
  summary.lost_records = cycle.lost_records() + log->write_failures();
  summary.lost_sensor_edges = cycle.lost_sensor_edges();
  summary.statistics = &loop.statistics();
  emit_summary(summary, log.get(), summary_out);
  std::fprintf(stderr, "fidseek: %s%s%s\n", to_string(outcome),
               cycle.stop_reason()[0] != '\0' ? ": " : "", cycle.stop_reason());
  return outcome == RunOutcome::kFinished ? kExitCompleted : kExitNotCompleted;
}

}  // namespace fidseek::firmware
