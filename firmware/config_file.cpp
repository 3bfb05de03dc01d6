// The firmware's only translation unit that includes toml++ (it is slow to compile).
#include "firmware/config_file.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "drivers/cyton/joint_calibration.hpp"
#include "drivers/toml_input/table_reader.hpp"
#include "drivers/toml_input/toml_input_check.hpp"
#include "firmware/config_limits.hpp"
#include "firmware/config_source.hpp"

namespace fidseek::firmware {

namespace {

using toml_input::Bounds;
using toml_input::kNonNegative;
using toml_input::kPositive;
using toml_input::TableReader;

// [pioneer.limits]: bounds from ARIA's P3-DX parameters (MaxVelocity 2200 mm/s, MaxRVelocity
// 500 deg/s, reference/pioneer-arcos.md "CONFIG packet"); accelerations up to 2 m/s^2, 10 rad/s^2.
void read_pioneer_limits(TableReader& s, PioneerLimitsConfig& out) {
  s.number("max_speed_m_s", out.max_speed_m_s, Bounds{0.0, 2.2, true});
  s.number("max_turn_rate_rad_s", out.max_turn_rate_rad_s, Bounds{0.0, 8.7, true});
  s.number("accel_m_s2", out.accel_m_s2, Bounds{0.0, 2.0, true});
  s.number("decel_m_s2", out.decel_m_s2, Bounds{0.0, 2.0, true});
  s.number("rot_accel_rad_s2", out.rot_accel_rad_s2, Bounds{0.0, 10.0, true});
  s.number("rot_decel_rad_s2", out.rot_decel_rad_s2, Bounds{0.0, 10.0, true});
  s.reject_unknown_keys();
}

void read_pioneer(TableReader& s, PioneerPortConfig& out) {
  s.text("port", out.port, 127);
  s.integer("baud", out.baud, 9600, 115200);
  // Under the controller's 2 s watchdog (reference/pioneer-arcos.md), with room for the STOP.
  s.number("host_stall_s", out.host_stall_s, Bounds{0.02, 1.9});
  if (std::optional<TableReader> limits = s.section("limits")) {
    read_pioneer_limits(*limits, out.limits);
  }
  s.reject_unknown_keys();
}

// [cyton] models: the Model Number register value each servo (ids 0..7) must report (MX-28 29,
// MX-64 310, MX-106 320, reference/cyton-dynamixel.md "Bus"; 0 = any MX). A bus that answers
// with another model is refused at start-up, naming the joint, id, expected and found model.
void read_cyton_models(TableReader& s, drivers::cyton::CytonConfig& out) {
  if (const auto models = s.integers("models", drivers::cyton::kServoCount, 0, 65535)) {
    for (std::size_t id = 0; id < drivers::cyton::kServoCount; ++id) {
      out.expected_models[id] = static_cast<std::uint16_t>((*models)[id]);
    }
  }
}

void read_cyton(TableReader& s, drivers::cyton::CytonConfig& out) {
  read_cyton_models(s, out);
  s.text("port", out.device, 127);
  s.integer("baud", out.baud, 9600, 4500000);
  // The servos' firmware: 1 = protocol 1.0, 2 = MX(2.0); checked in config_limits.cpp.
  s.integer("protocol", out.protocol, 0, 255);
  s.boolean("require_gripper", out.require_gripper);
  s.integer("reply_timeout_ms", out.reply_timeout_ms, 1, 1000);
  s.integer("retries", out.retries, 0, 10);
  if (std::optional<TableReader> cal = s.section("calibration")) {
    using drivers::cyton::kJointCount;
    // Reference "Bus": init / min / max ticks per joint, 0..4095 (MX, 4096 per turn).
    const auto init = cal->integers("init_ticks", kJointCount, 0, 4095);
    const auto low = cal->integers("min_ticks", kJointCount, 0, 4095);
    const auto high = cal->integers("max_ticks", kJointCount, 0, 4095);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (init) {
        out.joints[j].init = static_cast<std::uint16_t>((*init)[j]);
      }
      if (low) {
        out.joints[j].min = static_cast<std::uint16_t>((*low)[j]);
      }
      if (high) {
        out.joints[j].max = static_cast<std::uint16_t>((*high)[j]);
      }
    }
    if (const auto g = cal->integers("gripper_ticks", 3, 0, 4095)) {
      out.gripper = {static_cast<std::uint16_t>((*g)[0]), static_cast<std::uint16_t>((*g)[1]),
                     static_cast<std::uint16_t>((*g)[2])};
    }
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!out.joints[j].valid()) {
        cal->fail(cal->where(), "init_ticks",
                  std::string("joint ") + std::to_string(j) + " (" + drivers::cyton::servo_name(j) +
                      "): expected init between min and max and min != max");
      }
    }
    if (!out.gripper.valid()) {
      cal->fail(cal->where(), "gripper_ticks", "expected init between min and max");
    }
    cal->reject_unknown_keys();
  }
  s.reject_unknown_keys();
}

void read_sensor(TableReader& s, drivers::SensorInputConfig& out) {
  if (const auto kind = s.choice("kind", {"gpio", "socket"})) {
    out.kind = *kind == 0 ? drivers::SensorInputKind::kGpio : drivers::SensorInputKind::kSocket;
  }
  double stuck = out.gpio.stuck_after_s;
  s.number("stuck_after_s", stuck, kPositive);
  out.gpio.stuck_after_s = stuck;
  out.socket.stuck_after_s = stuck;
  if (std::optional<TableReader> gpio = s.section("gpio")) {
    gpio->text("chip", out.gpio.chip_path, 127);
    gpio->integer("line", out.gpio.line_offset, 0, 1023);
    gpio->boolean("active_low", out.gpio.active_low);
    gpio->integer("debounce_us", out.gpio.debounce_us, 0, 1000000);
    gpio->reject_unknown_keys();
  }
  if (std::optional<TableReader> socket = s.section("socket")) {
    socket->text("path", out.socket.socket_path, 107);  // sockaddr_un.sun_path holds 108
    socket->reject_unknown_keys();
  }
  s.reject_unknown_keys();
}

void read_arm(TableReader& s, mission::MissionConfig& m) {
  if (const auto mount = s.numbers("mount_m", 3)) {
    m.arm.mount.x = (*mount)[0];
    m.arm.mount.y = (*mount)[1];
    m.arm.mount.plate_height = (*mount)[2];
    if (m.arm.mount.plate_height <= 0.0) {
      std::ostringstream found;
      found << m.arm.mount.plate_height;
      s.fail(s.location("mount_m"), "mount_m",
             "expected a plate height (third entry) > 0, found " + found.str());
    }
  }
  s.number("mount_yaw_rad", m.arm.mount.yaw, Bounds{-3.15, 3.15});
  s.number("search_height_m", m.planner.search_height, kPositive);
  m.reach.tool_height = m.planner.search_height;
  s.number("settle_time_s", m.planner.settle_time, kNonNegative);
  double speed = m.arm.max_speed(0);
  s.number("joint_speed_rad_s", speed, Bounds{0.0, 6.0, true});
  m.arm.max_speed.setConstant(speed);
  double accel = m.arm.max_accel(0);
  s.number("joint_acceleration_rad_s2", accel, kPositive);
  m.arm.max_accel.setConstant(accel);
  s.reject_unknown_keys();
}

// Each tube's lean as surveyed (mission_config.hpp TiltConfig::tube_leans): the angle its top
// leans toward +x and toward +y of W, rad, one per fiducial; the prior takes their tangents.
void read_surveyed_leans(TableReader& s, std::size_t fiducials, mission::TiltConfig& t) {
  // Past any collimator's acceptance: a typing error (mission_config.hpp).
  constexpr Bounds kLean{-mission::kMaxSurveyedLeanRad, mission::kMaxSurveyedLeanRad};
  // One lean per fiducial, each array checked at its own place (without a layout, any length:
  // the missing layout is the error reported).
  const auto x = s.numbers("lean_x_rad", fiducials, kLean);
  const auto y = s.numbers("lean_y_rad", fiducials, kLean);
  if (!x && !y) {
    return;
  }
  if (!x || !y) {
    const char* given = x ? "lean_x_rad" : "lean_y_rad";
    s.fail(s.location(given), given,
           std::string("expected ") + (x ? "lean_y_rad" : "lean_x_rad") +
               " as well: a survey gives each tube's lean along both axes");
  }
  if (fiducials == 0) {
    return;
  }
  t.tube_leans.clear();
  for (std::size_t i = 0; i < x->size(); ++i) {
    static_cast<void>(t.tube_leans.push_back(Vec2(std::tan((*x)[i]), std::tan((*y)[i]))));
  }
}

void read_fiducials(TableReader& s, mission::MissionConfig& m) {
  const auto x = s.numbers("x_m", 0);
  const auto y = s.numbers("y_m", 0);
  if (x.has_value() != y.has_value() || (x && x->size() != y->size())) {
    s.fail(s.location("x_m"), "x_m", "expected x_m and y_m of the same length");
  }
  if (x) {
    if (x->size() > mission::kMaxFiducials) {
      s.fail(s.location("x_m"), "x_m",
             "expected at most " + std::to_string(mission::kMaxFiducials) + " fiducials, found " +
                 std::to_string(x->size()));
    }
    m.fiducials.clear();
    for (std::size_t i = 0; i < x->size(); ++i) {
      static_cast<void>(m.fiducials.push_back(Vec2((*x)[i], (*y)[i])));  // size checked above
    }
  }
  read_surveyed_leans(s, m.fiducials.size(), m.tilt);
  s.reject_unknown_keys();
}

// The bayesian method's knowledge of the robot (mission_config.hpp BayesianConfig): spec-sheet
// and calibration figures.
void read_bayesian_keys(TableReader& s, mission::BayesianConfig& b) {
  s.number("speed_scale_sigma", b.speed_scale_sigma, Bounds{0.0, 0.5});
  s.number("heading_sigma_rad", b.heading_sigma, Bounds{0.0, 0.5});
  s.number("aim_sigma_m", b.aim_sigma, Bounds{0.0, 0.05});
  s.number("detection_radius_m", b.search.detection_radius, Bounds{0.0, 0.05, true});
  s.number("detection_probability", b.search.detection_probability, Bounds{0.0, 1.0, true});
  double hit_sigma = std::sqrt(b.filter.measurement_noise(0, 0));
  s.number("hit_sigma_m", hit_sigma, Bounds{0.0, 0.05, true});
  s.number("path_observation_spacing", b.path_observation_spacing, Bounds{0.0, 5.0});
  b.filter.measurement_noise = mission::BayesianConfig::hit_noise(hit_sigma);
  if (const auto q = s.numbers("position_noise_per_m", 2, kNonNegative)) {
    b.filter.per_metre.position = Vec2((*q)[0], (*q)[1]);
  }
  if (const auto v = s.numbers("velocity_noise_per_m", 2, kNonNegative)) {
    b.filter.per_metre.velocity = Vec2((*v)[0], (*v)[1]);
  }
}

// The 6DOF methods' knowledge of the artifact (mission_config.hpp TiltConfig): the tubes'
// lean per axis (rad; the prior takes its tangent) and the collimator's height.
void read_tilt_keys(TableReader& s, mission::TiltConfig& t) {
  double lean_sigma = std::atan(t.lean.sigma);
  s.number("tube_tilt_sigma_rad", lean_sigma, Bounds{0.0, 0.5, true});
  t.lean.sigma = std::tan(lean_sigma);
  s.number("tube_height_m", t.lean.tube_height, Bounds{0.0, 0.5, true});
  s.number("spiral_lean", t.spiral_lean, Bounds{0.0, 0.5, true});
}

void read_mission(TableReader& s, FirmwareConfig& c) {
  mission::MissionConfig& m = c.mission;
  if (const auto method = s.choice("method", {"stochastic", "spiral", "bayesian", "spiral-filter",
                                              "bayesian-6dof", "spiral-6dof"})) {
    m.method = mission::kAllSearchMethods[*method];  // the same order as mission_config.hpp
  }
  // The p3dx accepts up to 1 m/s; the paper runs 1 .. 3 cm/s.
  s.number("speed_m_s", m.base_speed, Bounds{0.0, 1.0, true});
  s.number("heading_rad", m.base_heading, Bounds{-3.15, 3.15});
  if (const auto start = s.numbers("start_position_m", 2)) {
    m.start_position = Vec2((*start)[0], (*start)[1]);
  }
  s.number("start_heading_rad", c.start_heading, Bounds{-3.15, 3.15});
  s.number("start_position_sigma_m", m.start_position_sigma, kPositive);
  s.number("start_velocity_sigma_m_s", m.start_velocity_sigma, kPositive);
  if (const auto sampling = s.choice("sampling", {"predicted", "posterior"})) {
    m.sampling = *sampling == 0 ? mission::SamplingCovariance::kPredicted
                                : mission::SamplingCovariance::kPosterior;
  }
  read_bayesian_keys(s, m.bayesian);
  read_tilt_keys(s, m.tilt);
  s.integer("sample_count", m.sample_count, 1,
            static_cast<std::int64_t>(search::kDefaultSampleCapacity));
  s.number("grid_pitch_m", m.grid_pitch, kPositive);
  if (const auto q = s.numbers("process_noise_diag", 4, kPositive)) {
    m.filter.process_noise = estimation::Vec4((*q)[0], (*q)[1], (*q)[2], (*q)[3]).asDiagonal();
  }
  if (const auto r = s.numbers("observation_noise_diag", 2, kPositive)) {
    m.filter.measurement_noise = Vec2((*r)[0], (*r)[1]).asDiagonal();
  }
  s.number("spiral_radius_m", m.spiral.outer_radius, kPositive);
  s.number("spiral_angle_step_rad", m.spiral.angle_step, kPositive);
  s.number("spiral_pitch_m", m.spiral.pitch, kPositive);
  s.integer("planning_iterations", m.retiming.iterations, 0,
            static_cast<std::int64_t>(search::kMaxRetimingIterations));
  s.boolean("compensate_base_motion", m.compensate_base_motion);
  s.number("interception_gate_m", m.interception_gate, kPositive);
  s.number("sensor_stuck_after_s", m.sensor_stuck_after, kPositive);
  s.integer("seed", m.seed, 0, std::numeric_limits<std::int64_t>::max());
  s.reject_unknown_keys();
}

void read_control(TableReader& s, ControlConfig& out) {
  s.number("rate_hz", out.rate_hz, Bounds{1.0, 1000.0});
  s.number("stall_after_s", out.stall_after_s, kPositive);
  s.number("startup_timeout_s", out.startup_timeout_s, kPositive);
  s.number("max_run_s", out.max_run_s, kPositive);
  if (out.stall_after_s <= 1.0 / out.rate_hz) {
    s.fail(s.where(), "stall_after_s", "expected more than one control period");
  }
  s.reject_unknown_keys();
}

// [realtime] (firmware/realtime.hpp): SCHED_FIFO priority 1 .. 99 (sched(7)); a CPU index
// the kernel can name (CPU_SETSIZE is 1024).
void read_realtime(TableReader& s, RealtimeConfig& out) {
  s.boolean("enabled", out.enabled);
  s.integer("priority", out.priority, 1, 99);
  s.boolean("lock_memory", out.lock_memory);
  s.integer("cpu", out.cpu, -1, 1023);
  s.reject_unknown_keys();
}

// Every key of the file with "source:line:column", for config_limits.cpp's messages.
void record_key_sources(const toml::table& table, const std::string& prefix,
                        const std::string& source, std::map<std::string, std::string>& out) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    if (const toml::table* sub = node.as_table()) {
      record_key_sources(*sub, key + ".", source, out);
      continue;
    }
    out[key] = source + ':' + std::to_string(node.source().begin.line) + ':' +
               std::to_string(node.source().begin.column);
  }
}

// load_config_text() with the table reader's errors still TableReadError.
FirmwareConfig read_config_text(std::string_view text, const std::string& source) {
  if (const std::optional<toml_input::TomlInputDefect> d = toml_input::check_toml_input(text)) {
    throw ConfigError(source + ':' + std::to_string(d->line) + ':' + std::to_string(d->column) +
                      ": not valid TOML: " + d->message);
  }
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << source << ':' << e.source().begin.line << ':' << e.source().begin.column
        << ": not valid TOML: " << e.description();
    throw ConfigError(out.str());
  }
  FirmwareConfig config;
  config.source = source;
  // The fiducial layout is the artifact's, not the firmware's: no built-in default (paper table
  // 1 is in the example file).
  config.mission.fiducials.clear();
  record_key_sources(root, "", source, config.key_sources);
  TableReader top(config.source, "", root);
  if (std::optional<TableReader> s = top.section("pioneer")) {
    read_pioneer(*s, config.pioneer);
  }
  if (std::optional<TableReader> s = top.section("cyton")) {
    read_cyton(*s, config.cyton);
  }
  if (std::optional<TableReader> s = top.section("sensor")) {
    read_sensor(*s, config.sensor);
  }
  if (std::optional<TableReader> s = top.section("arm")) {
    read_arm(*s, config.mission);
  }
  // The bayesian plans order their points by the dwell the planner times them with, given or
  // the planner's default.
  config.mission.bayesian.search.settle_time = config.mission.planner.settle_time;
  if (std::optional<TableReader> s = top.section("fiducials")) {
    read_fiducials(*s, config.mission);
  }
  if (std::optional<TableReader> s = top.section("mission")) {
    read_mission(*s, config);
  }
  if (std::optional<TableReader> s = top.section("control")) {
    read_control(*s, config.control);
  }
  if (config.pioneer.host_stall_s <= 1.0 / config.control.rate_hz) {
    throw ConfigError(source + ":1:1: key 'pioneer.host_stall_s': expected more than one control " +
                      "period (1 / control.rate_hz)");
  }
  if (std::optional<TableReader> s = top.section("realtime")) {
    read_realtime(*s, config.realtime);
  }
  if (std::optional<TableReader> s = top.section("log")) {
    s->text("dir", config.log.dir);
    s->reject_unknown_keys();
  }
  top.reject_unknown_keys();
  if (config.mission.fiducials.empty()) {
    throw ConfigError(source + ":1:1: key 'fiducials.x_m': expected the fiducial layout " +
                      "([fiducials] x_m and y_m), found none");
  }
  return config;
}

}  // namespace

FirmwareConfig load_config_text(std::string_view text, const std::string& source) {
  try {
    return read_config_text(text, source);
  } catch (const toml_input::TableReadError& e) {
    throw ConfigError(e.what());
  }
}

FirmwareConfig load_config_file(const std::string& path) {
  return load_config_text(read_config_source(path), path);  // regular files up to 1 MiB
}

void apply_overrides(const ConfigOverrides& o, FirmwareConfig& config) {
  if (!o.pioneer_port.empty()) {
    config.pioneer.port = o.pioneer_port;
    config.key_sources["pioneer.port"] = "--pioneer-port";
  }
  if (!o.cyton_port.empty()) {
    config.cyton.device = o.cyton_port;
    config.key_sources["cyton.port"] = "--cyton-port";
  }
  if (!o.sensor_socket.empty()) {
    if (o.sensor_socket.size() > 107) {
      throw ConfigError("--sensor-socket: expected a path of at most 107 characters");
    }
    config.sensor.kind = drivers::SensorInputKind::kSocket;
    config.sensor.socket.socket_path = o.sensor_socket;
    config.key_sources["sensor.socket.path"] = "--sensor-socket";
  }
  if (!o.log_dir.empty()) {
    config.log.dir = o.log_dir;
  }
  if (!o.method.empty() && !mission::parse_search_method(o.method.c_str(), config.mission.method)) {
    throw ConfigError(
        "--method: expected \"stochastic\", \"spiral\", \"bayesian\", \"spiral-filter\", "
        "\"bayesian-6dof\" or \"spiral-6dof\", "
        "found \"" +
        o.method + "\"");
  }
  if (o.speed_m_s >= 0.0) {
    if (!(o.speed_m_s > 0.0 && o.speed_m_s <= 1.0)) {
      throw ConfigError("--speed: expected a speed > 0 and at most 100 cm/s");
    }
    config.mission.base_speed = o.speed_m_s;
    config.key_sources["mission.speed_m_s"] = "--speed";
  }
}

void check_assembled(const FirmwareConfig& config) {
  check_config_limits(config);
  try {
    drivers::cyton::validate(config.cyton);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(config.source + ": " + e.what());
  }
  try {
    const mission::FiducialSearchMission probe(config.mission);
    check_fiducial_reach(config, probe.reach());
  } catch (const std::invalid_argument&) {
    // What is left after the limits is the arm's reach at the search height.
    std::ostringstream height;
    height << config.mission.planner.search_height;
    throw ConfigError(key_source(config, "arm.search_height_m") +
                      ": key 'arm.search_height_m': expected a height the arm reaches with the "
                      "tool pointing down, found " +
                      height.str() +
                      " (arm: the reach computation found no radius at that height)");
  }
}

}  // namespace fidseek::firmware
