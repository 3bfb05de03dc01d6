// The real device bindings (PioneerBase, CytonArm, the socket sensor input) against the
// simulator's device emulators over pseudo-terminals and a Unix socket: the firmware's start-up,
// a few real-time control cycles, then a fault and the safe stop it causes, as the hardware
// would see them. Host only (the emulators are part of the simulator).
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "drivers/sensor/socket_edge_source.hpp"
#include "firmware/control_cycle.hpp"
#include "firmware/cyton_arm.hpp"
#include "firmware/loop_clock.hpp"
#include "firmware/pioneer_base.hpp"
#include "simulation/emulators/dynamixel/dynamixel_emulator.hpp"
#include "simulation/emulators/pioneer/arcos_emulator.hpp"
#include "simulation/emulators/pioneer/unicycle_base.hpp"
#include "simulation/emulators/sensor/sensor_line_server.hpp"
#include "tests/firmware/fake_devices.hpp"

using namespace fidseek::firmware;
namespace mission = fidseek::mission;

SCENARIO("start-up, control cycles and a safe stop against the device emulators") {
  fidseek::sim::UnicycleBase world_base;
  fidseek::sim::ArcosEmulator pioneer(world_base);
  pioneer.start();
  fidseek::sim::dynamixel::DynamixelEmulator cyton;
  cyton.start();
  const std::string socket_path = "/tmp/fidseek-fw-test-" + std::to_string(::getpid()) + ".sock";
  fidseek::sim::SensorLineServer sensor_server(socket_path);

  PioneerPortConfig port;
  port.port = pioneer.port_path();
  PioneerBase base(port);
  fidseek::drivers::cyton::CytonConfig arm_config;
  arm_config.device = cyton.port();
  CytonArm arm(arm_config);
  fidseek::drivers::SocketSensorConfig sensor_config;
  sensor_config.socket_path = socket_path;
  fidseek::drivers::SocketEdgeSource sensor(sensor_config);

  // The mission (its reach: thousands of IK solves) is built before the devices come up, as the
  // firmware does: a slow build after bring-up would trip the Pioneer client's stall guard.
  mission::MissionConfig config;
  config.fiducials.clear();
  REQUIRE(config.fiducials.push_back(fidseek::Vec2(0.9, 0.34)));
  config.base_speed = 0.03;
  mission::FiducialSearchMission mission(config);

  WHEN("the devices are brought up as the firmware does at start-up") {
    REQUIRE(base.connect(10.0));
    REQUIRE(arm.connect());
    REQUIRE(sensor.start(MonotonicClock::monotonic_seconds()));
    sensor_server.service(fidseek::sim::SensorLineServer::monotonic_now_ns(), 100);

    fidseek::test::MemorySink log;
    MonotonicClock clock;
    ControlCycle cycle(CycleDevices{base, arm, sensor}, mission, &log, OdometryFrame{},
                       clock.now());
    double next = clock.now();
    RunOutcome outcome = RunOutcome::kRunning;
    for (int k = 0; k < 50 && outcome == RunOutcome::kRunning; ++k) {  // 0.5 s at 100 Hz
      clock.sleep_until(next);
      outcome = cycle.step(clock.now(), OperatorIntent::kNone);
      next += 0.01;
    }
    THEN("the base drives at the mission's speed and the arm answered every cycle") {
      REQUIRE(outcome == RunOutcome::kRunning);
      CHECK(pioneer.status().setpoint.v_m_s == Approx(0.03));
      CHECK(cycle.inputs().arm.valid);
      CHECK(cycle.inputs().base.valid);
    }
    AND_WHEN("the sensor endpoint goes away") {
      sensor_server.drop_client();
      for (int k = 0; k < 20 && outcome == RunOutcome::kRunning; ++k) {
        clock.sleep_until(next);
        outcome = cycle.step(clock.now(), OperatorIntent::kNone);
        next += 0.01;
      }
      // The STOP is on the wire when step() returns; the emulator's thread applies it a moment
      // later. Wait for that (bounded), then check the setpoint exactly.
      for (int k = 0; k < 100 && pioneer.status().setpoint.v_m_s != 0.0; ++k) {
        clock.sleep_until(clock.now() + 0.01);
      }
      THEN("the run stops: the controller holds speed 0 and the fault names the sensor") {
        CHECK(outcome == RunOutcome::kDeviceFault);
        CHECK(pioneer.status().setpoint.v_m_s == 0.0);
        CHECK(std::string(cycle.stop_reason()).rfind("sensor: disconnected", 0) == 0);
        CHECK(log.text().find("arm held at its present position") != std::string::npos);
      }
    }
    AND_WHEN("the base is sent E_STOP") {
      REQUIRE(base.emergency_stop() == DeviceStatus::kOk);
      BaseReading reading;
      for (int k = 0; k < 100 && !reading.fault; ++k) {  // the next SIPs (10 Hz) carry the flag
        clock.sleep_until(clock.now() + 0.01);
        reading = base.update(clock.now());
      }
      THEN("its reading is a fault that says it is the controller's e-stop") {
        CHECK(reading.fault);
        CHECK(reading.e_stopped);
        CHECK(std::string(base.message()).find("the controller reports its e-stop") !=
              std::string::npos);
      }
    }
    base.shutdown();
  }
  pioneer.stop();
  cyton.stop();
}
