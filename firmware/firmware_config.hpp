#pragma once
// Everything the firmware is told at start-up, read from one TOML file (config_file.hpp) and
// the command line: device ports, servo calibration, the mission (algorithm 1 and its
// parameters), the control loop and the run-log folder. A plain value built once at start-up;
// std::string is fine here (configuration edge, never on the control-loop path).

#include <map>
#include <string>

#include "algorithms/mission/mission_config.hpp"
#include "drivers/cyton/cyton_config.hpp"
#include "drivers/sensor/sensor_input.hpp"
#include "firmware/realtime.hpp"

namespace fidseek::firmware {

// The limits the firmware sets on the controller at connect ([pioneer.limits]; SETV, SETRV,
// SETA +/-, SETRA +/-, reference/pioneer-arcos.md "Motion commands"), so the base runs on these
// rather than on whatever its FLASH holds. Defaults: the client's (p3dx limits, ARCOS default
// accelerations).
struct PioneerLimitsConfig {
  double max_speed_m_s = 1.0;
  double max_turn_rate_rad_s = 1.74;
  double accel_m_s2 = 0.3;
  double decel_m_s2 = 0.3;
  double rot_accel_rad_s2 = 1.745;
  double rot_decel_rad_s2 = 1.745;
};

struct PioneerPortConfig {
  std::string port = "/dev/ttyS0";  // the HOST serial port (reference/pioneer-arcos.md)
  int baud = 9600;                  // ARCOS default, 9600 8N1
  // The client sends STOP when two of its steps are further apart than this (drivers/pioneer/
  // pioneer_client.hpp, "Host stall"): s, more than one control period, under the
  // controller's own 2 s watchdog.
  double host_stall_s = 0.3;
  PioneerLimitsConfig limits;
};

// The control loop (control_loop.hpp explains the rate).
struct ControlConfig {
  double rate_hz = 100.0;
  // A cycle that starts this much later than scheduled is a stalled loop: safe stop.
  double stall_after_s = 0.1;
  // Devices must be up (base connected with odometry, arm initialised, sensor healthy) within
  // this time at start-up, else the run does not start.
  double startup_timeout_s = 15.0;
  // The longest a run may take (a mission that never ends is a fault): s.
  double max_run_s = 900.0;
};

struct LogConfig {
  std::string dir = "/var/log/fidseek";  // one sub-folder per run
};

struct FirmwareConfig {
  std::string source;  // the file it came from ("" for built-in defaults)
  // Where each key's value came from, for messages after parsing (config_limits.hpp):
  // "file:line:column" for a key of the file, "--speed" and the like for the command line.
  std::map<std::string, std::string> key_sources;
  PioneerPortConfig pioneer;
  drivers::cyton::CytonConfig cyton;
  drivers::SensorInputConfig sensor;
  mission::MissionConfig mission;
  // Where the robot starts in W and its heading there: the odometry (reset at start-up with
  // SETO) is mapped into W by this pose. The mission's start_position is the same point.
  double start_heading = 0.0;  // rad, W
  ControlConfig control;
  RealtimeConfig realtime;
  LogConfig log;
};

// Values given on the command line override the file's (fidseek-sim serve hands out the device
// paths it created; a script chooses method and speed per run). Empty / negative = not given.
struct ConfigOverrides {
  std::string pioneer_port;
  std::string cyton_port;
  std::string sensor_socket;  // also switches the sensor to kind "socket"
  std::string log_dir;
  std::string method;     // a method name (mission_config.hpp to_string), from --method
  double speed_m_s = -1;  // from --speed in cm/s
};

}  // namespace fidseek::firmware
