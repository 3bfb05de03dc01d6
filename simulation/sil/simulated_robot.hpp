#pragma once
// The robot of a scenario on this host, for the unchanged firmware: the simulated world
// (simulation/world) behind the device emulators, in real time.
//
//   ARCOS controller  ArcosEmulator on a pseudo-terminal, its own thread, over WorldBase
//   Dynamixel bus     WorldArmBus on a pseudo-terminal, its own thread, over WorldArmDevices
//   sensor line       SensorLineServer on a Unix-domain socket, serviced by the world thread
//   the world         WorldLink, stepped by the world thread through tick()
//
// Threads: the two emulators answer their lines on their own threads, so a request never waits
// for a world step; the world thread (the caller of tick(), e.g. fidseek-sim serve's main loop
// every millisecond) steps the world to CLOCK_MONOTONIC and turns the world's sensor edges into
// line edges stamped with the edge's own instant on CLOCK_MONOTONIC. WorldLink's mutex is the
// only boundary between them (see world_link.hpp). The sensor server is touched only by the
// world thread.

#include <cstdint>
#include <memory>
#include <string>

#include "simulation/emulators/pioneer/arcos_emulator.hpp"
#include "simulation/emulators/sensor/sensor_line_server.hpp"
#include "simulation/sil/servo_calibration.hpp"
#include "simulation/sil/world_arm_bus.hpp"
#include "simulation/sil/world_base.hpp"
#include "simulation/sil/world_clock.hpp"
#include "simulation/sil/world_link.hpp"
#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/scenario.hpp"

namespace fidseek::sim::sil {

struct SimulatedRobotOptions {
  ArcosEmulatorConfig pioneer;  // its link_path, if set, names the Pioneer's port
  std::string cyton_link;       // if set, a symlink to the arm's port
  int dynamixel_protocol = 1;   // the arm's servos' firmware: protocol 1.0 or 2.0
  std::string sensor_socket = "/tmp/fidseek-sensor.sock";
  ArmCalibration calibration = cyton_default_calibration();
};

// What one tick did, for the caller's log.
struct TickReport {
  double world_time = 0.0;
  FixedVector<SensorEdge, kMaxEdgesPerStep> edges;  // world edges sent on the line this tick
  bool edge_overflow = false;     // the world had more edges than a step holds (some missing)
  bool client_connected = false;  // the sensor line accepted a (new) client this tick
  bool client_lost = false;       // a send failed and the client was dropped
};

class SimulatedRobot {
 public:
  // Builds the world and opens the endpoints (throws on a bad scenario or a failing open).
  // The world's clock starts at the first tick().
  SimulatedRobot(const Scenario& scenario, std::uint64_t seed,
                 const SimulatedRobotOptions& options);
  ~SimulatedRobot();
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  [[nodiscard]] const std::string& pioneer_port() const { return pioneer_.port_path(); }
  [[nodiscard]] const std::string& cyton_port() const;
  [[nodiscard]] const std::string& sensor_path() const { return sensor_.path(); }

  // Starts the emulators' threads.
  void start();
  void stop();

  // World thread: steps the world to `now_ns` (CLOCK_MONOTONIC) and sends its sensor edges.
  [[nodiscard]] TickReport tick(std::uint64_t now_ns);

  // World thread: forces the sensor line on (a stuck sensor, held = true) or gives it back to
  // the world's optics (false: the line takes the world's level at once).
  void hold_sensor_on(bool held, std::uint64_t now_ns);

  [[nodiscard]] WorldBaseStatus world_status() const { return link_.status(); }
  [[nodiscard]] ArmState arm_state() const { return link_.arm_state(); }
  [[nodiscard]] ArcosEmulatorStatus pioneer_status() const { return pioneer_.status(); }
  [[nodiscard]] dynamixel::DynamixelBus::Statistics bus_statistics() const {
    return arm_.statistics();
  }
  // Goal/speed commands the bus passed on to the world's arm.
  [[nodiscard]] std::uint64_t arm_commands() const { return arm_.arm_commands(); }
  [[nodiscard]] const WorldConfig& world_config() const { return scenario_.world; }

 private:
  Scenario scenario_;
  CytonToolKinematics kinematics_;
  WorldLink link_;
  WorldBase base_;
  ArcosEmulator pioneer_;
  WorldArmBus arm_;
  SensorLineServer sensor_;
  std::string cyton_link_;
  std::unique_ptr<WorldClock> clock_;  // set at the first tick
  bool world_fired_ = false;           // the world's optics: the level of its last edge
  bool sensor_held_ = false;           // hold_sensor_on(true): the line stays on
};

}  // namespace fidseek::sim::sil
