#include "firmware/config_limits.hpp"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <string>

#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/search/search_plan.hpp"
#include "algorithms/search/spiral.hpp"
#include "firmware/config_file.hpp"

namespace fidseek::firmware {

namespace {

// The limits (config_limits.hpp says where each comes from).
constexpr double kMinBaseSpeed = 0.01;  // m/s, console/console_config.hpp min_speed
constexpr double kMaxBaseSpeed = 0.03;  // m/s, console/console_config.hpp max_speed
constexpr double kMaxJointSpeed = 5.8;  // rad/s, MX-28 no-load speed
// MX goal acceleration (register 73): 254 counts of 8.583 deg/s^2 at most.
constexpr double kMaxJointAcceleration = 254.0 * 8.583 * 3.14159265358979323846 / 180.0;
// A point waits at least a control cycle at the default 100 Hz: the mission sees it only at a
// step, and the bayesian plans would score a point that takes no time at all without bound.
constexpr double kMinSettleTime = 0.01;       // s
constexpr double kMaxSettleTime = 1.0;        // s
constexpr double kCollimatorHeight = 0.0667;  // m, DESIGN.md "Simulated world"
constexpr double kCollimatorDiameter = 0.0127;
constexpr double kMaxStallAfter = 1.0;       // s, half the Pioneer's 2 s watchdog
constexpr double kMaxStartupTimeout = 60.0;  // s
constexpr double kMaxRunTime = 3600.0;       // s
constexpr double kMaxStuckAfter = 30.0;      // s
constexpr int kPioneerBauds[] = {9600, 19200, 38400, 57600, 115200};
// 2 Mbps / (n + 1) for an MX baud register n, and a rate drivers/serial can set.
constexpr int kCytonBauds[] = {9600, 19200, 57600, 115200, 500000, 1000000};
constexpr int kCytonProtocols[] = {1, 2};

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void refuse(const FirmwareConfig& c, const std::string& key,
                         const std::string& expectation, const std::string& found,
                         const char* limit) {
  throw ConfigError(key_source(c, key) + ": key '" + key + "': expected " + expectation +
                    ", found " + found + " (" + limit + ")");
}

void within(const FirmwareConfig& c, const std::string& key, double value, double low, double high,
            const char* limit) {
  if (!(value >= low && value <= high)) {
    refuse(c, key, number_text(low) + " to " + number_text(high), number_text(value), limit);
  }
}

template <std::size_t N>
void one_of(const FirmwareConfig& c, const std::string& key, int value, const int (&allowed)[N],
            const char* limit) {
  std::string list;
  for (const int a : allowed) {
    if (a == value) {
      return;
    }
    list += (list.empty() ? "" : ", ") + std::to_string(a);
  }
  refuse(c, key, "one of " + list, std::to_string(value), limit);
}

// Two device paths name the same file: the same text, or (when both exist) the same inode
// through a symlink such as the udev names or serve's --link-dir.
bool same_device(const std::string& a, const std::string& b) {
  if (a == b) {
    return true;
  }
  struct stat sa {};
  struct stat sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

void check_devices(const FirmwareConfig& c) {
  const std::string& sensor = c.sensor.kind == drivers::SensorInputKind::kGpio
                                  ? c.sensor.gpio.chip_path
                                  : c.sensor.socket.socket_path;
  const std::string sensor_key =
      c.sensor.kind == drivers::SensorInputKind::kGpio ? "sensor.gpio.chip" : "sensor.socket.path";
  const char* limit = "devices: base, arm and sensor each need their own port";
  if (same_device(c.pioneer.port, c.cyton.device)) {
    refuse(c, "cyton.port", "a port other than the base's (pioneer.port)",
           "\"" + c.cyton.device + "\"", limit);
  }
  if (same_device(c.pioneer.port, sensor)) {
    refuse(c, sensor_key, "a path other than the base's port (pioneer.port)", "\"" + sensor + "\"",
           limit);
  }
  if (same_device(c.cyton.device, sensor)) {
    refuse(c, sensor_key, "a path other than the arm's port (cyton.port)", "\"" + sensor + "\"",
           limit);
  }
}

void check_timing(const FirmwareConfig& c) {
  const ControlConfig& control = c.control;
  within(c, "control.stall_after_s", control.stall_after_s, 0.0, kMaxStallAfter,
         "Pioneer spec: the controller's watchdog stops the base 2 s after the last packet; the "
         "loop must notice its own stall well before");
  within(c, "control.startup_timeout_s", control.startup_timeout_s, 1.0, kMaxStartupTimeout,
         "start-up: a silent port is reported within a minute");
  within(c, "control.max_run_s", control.max_run_s, 1.0, kMaxRunTime,
         "mission: a run that has not ended within an hour is a fault");
  within(c, "sensor.stuck_after_s", c.sensor.socket.stuck_after_s, 0.01, kMaxStuckAfter,
         "sensor: a beam held on longer is a stuck sensor");
  within(c, "mission.sensor_stuck_after_s", c.mission.sensor_stuck_after, 0.01, kMaxStuckAfter,
         "mission: a beam held on longer is a stuck sensor");
  // fidseek.example.toml: "(retries + 1) x reply_timeout_ms: keep it under stall_after_s".
  const double worst_call_s = (c.cyton.retries + 1) * c.cyton.reply_timeout_ms * 1e-3;
  if (worst_call_s >= control.stall_after_s) {
    const std::string key =
        c.key_sources.count("cyton.retries") != 0 ? "cyton.retries" : "cyton.reply_timeout_ms";
    refuse(c, key,
           "(retries + 1) x reply_timeout_ms under control.stall_after_s = " +
               number_text(control.stall_after_s * 1e3) + " ms",
           "(" + std::to_string(c.cyton.retries) + " + 1) x " +
               std::to_string(c.cyton.reply_timeout_ms) +
               " ms = " + number_text(worst_call_s * 1e3) + " ms",
           "control: one servo call that retries must not stall the loop");
  }
}

void check_motion(const FirmwareConfig& c) {
  const mission::MissionConfig& m = c.mission;
  within(c, "mission.speed_m_s", m.base_speed, kMinBaseSpeed, kMaxBaseSpeed,
         "mission: the console's run speeds, 1 to 3 cm/s, as in the paper's sec. 3; the "
         "Pioneer itself would take 1 m/s");
  within(c, "arm.joint_speed_rad_s", m.arm.max_speed.maxCoeff(), 0.01, kMaxJointSpeed,
         "servo spec: MX-28 no-load speed 5.8 rad/s, reference/cyton-dynamixel.md");
  within(c, "arm.joint_acceleration_rad_s2", m.arm.max_accel.maxCoeff(), 0.01,
         kMaxJointAcceleration,
         "servo spec: MX goal acceleration register 73 tops out at 254 x 8.583 deg/s^2");
  within(c, "arm.settle_time_s", m.planner.settle_time, kMinSettleTime, kMaxSettleTime,
         "mission: every search point waits this long; longer leaves a passing fiducial too "
         "few points");
  if (!(m.planner.search_height > kCollimatorHeight)) {
    refuse(c, "arm.search_height_m", "more than " + number_text(kCollimatorHeight) + " m",
           number_text(m.planner.search_height),
           "world: the tool must pass above the 66.7 mm collimator tubes");
  }
  const std::size_t points = search::spiral_point_count(m.spiral);
  if (points == 0 || points > search::kDefaultSpiralCapacity) {
    const std::string key = c.key_sources.count("mission.spiral_radius_m") != 0
                                ? "mission.spiral_radius_m"
                                : "mission.spiral_pitch_m";
    refuse(c, key,
           "a spiral of 1 to " + std::to_string(search::kDefaultSpiralCapacity) +
               " points (radius / (pitch / 2 pi x angle step) + 1)",
           std::to_string(points) + " points", "mission: the plan holds at most 64 spiral points");
  }
}

// The direction of travel in W (unit vector at the commanded heading).
Vec2 travel_direction(const mission::MissionConfig& m) {
  return Vec2(std::cos(m.base_heading), std::sin(m.base_heading));
}

void check_layout(const FirmwareConfig& c) {
  const mission::MissionConfig& m = c.mission;
  const Vec2 direction = travel_direction(m);
  const char* limit = "mission: fiducials are searched in order as the base drives past them";
  double previous = 0.0;
  for (std::size_t i = 0; i < m.fiducials.size(); ++i) {
    const Vec2& p = m.fiducials[i];
    const double along = (p - m.start_position).dot(direction);
    const std::string name = "fiducial " + std::to_string(i + 1) + " at (" + number_text(p.x()) +
                             ", " + number_text(p.y()) + ") m";
    for (std::size_t j = 0; j < i; ++j) {
      if ((p - m.fiducials[j]).norm() < kCollimatorDiameter) {
        refuse(c, "fiducials.x_m", "each fiducial once (at least 12.7 mm, one collimator, apart)",
               name + ", the same as fiducial " + std::to_string(j + 1),
               "world: two collimators cannot share a place");
      }
    }
    if (!(along > 0.0)) {
      refuse(c, "fiducials.x_m", "every fiducial ahead of the start along the track",
             name + (along == 0.0 ? ", at the start"
                                  : ", " + number_text(-along) + " m behind the start"),
             limit);
    }
    if (i > 0 && !(along > previous)) {
      refuse(c, "fiducials.x_m", "fiducials in the order the base passes them (increasing x)",
             name + " before fiducial " + std::to_string(i), limit);
    }
    previous = along;
  }
}

}  // namespace

std::string key_source(const FirmwareConfig& config, const std::string& key) {
  const auto found = config.key_sources.find(key);
  if (found != config.key_sources.end()) {
    return found->second;
  }
  return (config.source.empty() ? std::string("built-in configuration") : config.source) +
         " (default of " + key + ")";
}

void check_config_limits(const FirmwareConfig& config) {
  one_of(config, "pioneer.baud", config.pioneer.baud, kPioneerBauds,
         "Pioneer spec: ARCOS HOSTBAUD 0..4, reference/pioneer-arcos.md");
  one_of(config, "cyton.baud", config.cyton.baud, kCytonBauds,
         "servo spec: MX baud register 2 Mbps / (n + 1) at a rate the serial driver can set");
  one_of(config, "cyton.protocol", config.cyton.protocol, kCytonProtocols,
         "servo firmware: MX speaks protocol 1.0, MX(2.0) protocol 2.0, "
         "reference/cyton-dynamixel.md");
  check_devices(config);
  check_timing(config);
  check_motion(config);
  check_layout(config);
}

void check_fiducial_reach(const FirmwareConfig& config, const kinematics::ReachLimits& reach) {
  const mission::MissionConfig& m = config.mission;
  const Vec2 direction = travel_direction(m);
  // The mount axis drives along the track offset sideways by its y in B.
  const double mount_side = kinematics::mount_axis_in_base(m.arm.mount).y();
  for (std::size_t i = 0; i < m.fiducials.size(); ++i) {
    const Vec2 from_start = m.fiducials[i] - m.start_position;
    const double side = direction.x() * from_start.y() - direction.y() * from_start.x();
    const double distance = std::fabs(side - mount_side);
    if (distance > reach.outer_radius) {
      refuse(config, "fiducials.y_m",
             "every fiducial within the arm's reach, " + number_text(reach.outer_radius) +
                 " m from the mount axis's track at search height " +
                 number_text(m.planner.search_height) + " m",
             "fiducial " + std::to_string(i + 1) + " " + number_text(distance) + " m from it",
             "mission: the arm reaches only so far with the tool pointing down");
    }
  }
}

}  // namespace fidseek::firmware
