// The Pioneer client against the ARCOS emulator over real pseudo-terminals. Time is the steady
// clock; every wait is on a condition with a generous deadline, and no check depends on how fast
// the machine is, only on what the protocol guarantees. The client talks through its own
// SerialPort, the stream the robot runs (drivers/serial opens the pseudo-terminals through
// termios); one scenario hands it a fake stream to prove the injected one is used.
// Scenarios that take seconds are written as one straight path (comments instead of sibling
// Catch sections, which would re-run the whole scenario once per section).

#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "drivers/pioneer/arcos_command.hpp"
#include "drivers/pioneer/pioneer_client.hpp"
#include "drivers/serial/byte_stream.hpp"
#include "simulation/emulators/pioneer/arcos_emulator.hpp"
#include "simulation/emulators/pioneer/unicycle_base.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::drivers::CommandStatus;
using fidseek::drivers::PioneerClient;
using fidseek::drivers::PioneerConfig;
using fidseek::drivers::PioneerFault;
using fidseek::drivers::PioneerState;
using fidseek::drivers::PioneerStepResult;
using fidseek::sim::ArcosEmulator;
using fidseek::sim::ArcosEmulatorConfig;
using fidseek::sim::EmulatorSession;
using fidseek::sim::UnicycleBase;
namespace arcos = fidseek::drivers::arcos;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// Events seen over several steps.
struct Seen {
  int host_stall_stops = 0;
  int faults = 0;
  int connections = 0;
};

// Steps the client every ~5 ms until `done()` or `timeout_s`; returns whether done() held.
template <typename Done>
bool step_until(PioneerClient& client, Done done, double timeout_s, Seen* seen = nullptr) {
  const double deadline = now_s() + timeout_s;
  while (now_s() < deadline) {
    const PioneerStepResult r = client.step(now_s());
    if (seen != nullptr) {
      seen->host_stall_stops += r.host_stall_stop ? 1 : 0;
      seen->faults += r.fault ? 1 : 0;
      seen->connections += r.connected ? 1 : 0;
    }
    if (done()) {
      return true;
    }
    sleep_s(0.005);
  }
  return false;
}

template <typename Done>
bool wait_until(Done done, double timeout_s) {
  const double deadline = now_s() + timeout_s;
  while (now_s() < deadline) {
    if (done()) {
      return true;
    }
    sleep_s(0.005);
  }
  return done();
}

PioneerConfig config_for(const std::string& path) {
  PioneerConfig config;
  config.set_device(path.c_str());
  config.baud = 9600;
  // A loaded 2-core machine can delay a thread: these tests use a wider link bound and host
  // stall bound than the defaults except where they test them.
  config.link_timeout_s = 1.0;
  config.host_stall_s = 0.4;
  return config;
}

bool connected_with_odometry(const PioneerClient& c) {
  return c.connected() && c.has_odometry() && c.odometry().base.motors_on;
}

// Starts the client and steps it until it is connected with odometry flowing.
bool connects(PioneerClient& client, double timeout_s = 10.0) {
  client.start();
  return step_until(
      client, [&] { return connected_with_odometry(client); }, timeout_s);
}

std::string link_path(const char* what) {
  return "/tmp/fidseek-pioneer-test-" + std::to_string(::getpid()) + "-" + what;
}

// Opens any name, keeps what is written, never answers; its writes can be made to fail.
class RecordingStream final : public fidseek::drivers::ByteStream {
 public:
  bool fail_writes = false;
  std::string opened_device;
  int opened_baud = 0;
  std::vector<std::uint8_t> written;

  bool open(const char* device, int baud) override {
    opened_device = device;
    opened_baud = baud;
    open_ = true;
    return true;
  }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  long read_some(std::uint8_t* /*buffer*/, std::size_t /*n*/, unsigned /*timeout_ms*/) override {
    return 0;
  }
  bool write_all(const std::uint8_t* data, std::size_t n, unsigned /*timeout_ms*/) override {
    if (fail_writes) {
      return false;
    }
    written.insert(written.end(), data, data + n);
    return true;
  }
  void discard_input() override {}
  const char* last_error() const override { return fail_writes ? "fake: write refused" : ""; }

 private:
  bool open_ = false;
};

}  // namespace

SCENARIO("the client connects: SYNC0-2, OPEN, ENABLE, SIPs, PULSE") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerClient client(config_for(emulator.port_path()));
  client.start();
  Seen seen;
  REQUIRE(step_until(
      client, [&] { return connected_with_odometry(client); }, 10.0, &seen));
  {  // then the identity is the emulator's and the motors are on
    CHECK(std::string(client.identity().name.data()) == "Pioneer");
    CHECK(std::string(client.identity().robot_class.data()) == "Pioneer");
    CHECK(std::string(client.identity().subclass.data()) == "p3dx-sh");
    CHECK(seen.connections == 1);
    CHECK(client.fault() == PioneerFault::kNone);
    const fidseek::sim::ArcosEmulatorStatus s = emulator.status();
    CHECK(s.session == EmulatorSession::kOpen);
    CHECK(s.sessions_opened == 1);
    CHECK(s.base.motors_enabled);
  }
  {  // when the host commands nothing for a while
    const std::uint64_t pulses_before = emulator.status().pulses;
    REQUIRE(step_until(
        client, [&] { return emulator.status().pulses >= pulses_before + 2; }, 10.0, &seen));
    {  // then PULSE keeps the link alive and the watchdog quiet
      CHECK(client.connected());
      CHECK(emulator.status().watchdog_trips == 0);
      CHECK(client.counters().pulses >= 2);
      CHECK(seen.faults == 0);
    }
  }
  client.shutdown();
  {  // then shutdown sends STOP and CLOSE
    REQUIRE(wait_until([&] { return emulator.status().session == EmulatorSession::kWaitingSync0; },
                       5.0));
    CHECK(emulator.status().stops >= 1);
    CHECK(emulator.status().sessions_closed == 1);
  }
}

SCENARIO("the client sets the controller's limits from its configuration and reads CONFIG") {
  UnicycleBase base;
  ArcosEmulatorConfig emulator_config;
  emulator_config.serial_number = "P3DX-0815";
  ArcosEmulator emulator(base, emulator_config);
  emulator.start();
  PioneerConfig config = config_for(emulator.port_path());
  config.max_speed_m_s = 0.5;        // SETV 500 (the emulator stores 750)
  config.max_turn_rate_rad_s = 1.0;  // SETRV 57 (1.0 rad/s = 57.3 deg/s)
  config.accel_m_s2 = 0.2;           // SETA 200
  config.decel_m_s2 = 0.25;          // SETA -250
  config.rot_accel_rad_s2 = 1.0;     // SETRA 57
  config.rot_decel_rad_s2 = 1.2;     // SETRA -69 (68.75 deg/s^2)
  PioneerClient client(config);
  REQUIRE(connects(client));
  REQUIRE(step_until(
      client, [&] { return client.has_controller_config(); }, 5.0));
  {  // then the controller holds our limits, and CONFIG says so
    const arcos::ControllerConfig held = emulator.status().controller;
    CHECK(held.trans_vel_max == 500);
    CHECK(held.rot_vel_max == 57);
    CHECK(held.trans_accel == 200);
    CHECK(held.trans_decel == 250);
    CHECK(held.rot_accel == 57);
    CHECK(held.rot_decel == 69);
    CHECK(client.limits_as_configured());
    CHECK(std::string(client.controller_config().serial_number.data()) == "P3DX-0815");
    CHECK(std::string(client.controller_config().subtype.data()) == "p3dx-sh");
    CHECK(client.controller_limits().max_v_m_s == Approx(0.5));
    CHECK(client.controller_limits().max_w_rad_s == Approx(57.0 * 3.14159265358979 / 180.0));
    CHECK(client.controller_limits().decel_m_s2 == Approx(0.25));
    CHECK(client.factors().distance_mm_per_unit == 1.0);
  }
  client.shutdown();
}

SCENARIO("a limit above the controller's top is capped there, and the client can tell") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerConfig config = config_for(emulator.port_path());
  config.max_speed_m_s = 1.5;  // SETV 1500 against TransVelTop 1000
  PioneerClient client(config);
  REQUIRE(connects(client));
  REQUIRE(step_until(
      client, [&] { return client.has_controller_config(); }, 5.0));
  CHECK_FALSE(client.limits_as_configured());
  CHECK(client.controller_limits().max_v_m_s == Approx(1.0));
  // A VEL of 1.2 m/s passes the client's own check (1.5) and is capped by the controller.
  REQUIRE(client.drive(1.2, 0.0) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return emulator.status().motion_commands >= 2; }, 5.0));
  CHECK(emulator.status().setpoint.v_m_s == Approx(1.0));
  CHECK(emulator.status().capped_setpoints == 1);
  client.shutdown();
}

SCENARIO("odometry advances at the commanded speed") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerClient client(config_for(emulator.port_path()));
  REQUIRE(connects(client));

  const double v = 0.3;  // m/s; the emulator accelerates at a = 0.3 m/s^2
  const double a = base.limits().trans_accel_m_s2;
  const double commanded_at = now_s();
  REQUIRE(client.drive(v, 0.0) == CommandStatus::kSent);
  // Wheel speeds are whole mm/s: at cruise both read exactly 300.
  REQUIRE(step_until(
      client, [&] { return std::abs(client.odometry().base.v_m_s - v) < 1e-9; }, 10.0));
  const double cruise_at = client.odometry().stamp_s;
  const double x1 = client.odometry().base.x_m;
  const double t1 = client.odometry().stamp_s;
  {  // then cruise is not reached before the acceleration allows: v / a = 1 s
    // The command reaches the emulator after commanded_at, never before; the emulator may apply a
    // setpoint up to one poll (5 ms) early, and integrates in 10 ms steps.
    CHECK(cruise_at - commanded_at >= v / a - 0.02);
  }
  // Measure over at least 2 s of cruise.
  REQUIRE(step_until(
      client, [&] { return client.odometry().stamp_s >= t1 + 2.0; }, 10.0));
  const double x2 = client.odometry().base.x_m;
  const double t2 = client.odometry().stamp_s;
  {  // then distance over time is the speed
    // Each stamp is the host's receipt time: at most L after the emulator sampled the state it
    // reports, with L = one SIP period (0.1 s) of scheduling slack on a loaded machine. Both ends
    // can be off by up to L in opposite directions, and positions are whole millimetres:
    //   |dx/dt - v| <= (v * 2 L + 0.002 m) / dt.
    const double dt = t2 - t1;
    const double tolerance = (v * 2.0 * 0.1 + 0.002) / dt;
    CHECK(std::abs((x2 - x1) / dt - v) <= tolerance);
    CHECK(std::abs(client.odometry().base.y_m) < 0.002);
    CHECK(std::abs(client.odometry().base.theta_rad) < 0.002);
    CHECK(client.odometry().base.moving);
  }
  REQUIRE(client.stop() == CommandStatus::kSent);
  {  // then STOP brings the base to rest
    REQUIRE(step_until(
        client, [&] { return client.odometry().base.v_m_s == 0.0; }, 10.0));
    CHECK_FALSE(client.odometry().base.moving);
  }
}

SCENARIO("the controller watchdog stops the base after 2 s of silence") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerClient client(config_for(emulator.port_path()));
  REQUIRE(connects(client));
  REQUIRE(client.drive(0.3, 0.0) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.v_m_s > 0.25; }, 10.0));
  const std::uint64_t motion_before = emulator.status().motion_commands;

  {  // when the host sends nothing (its loop is stuck, step() is not called)
    const bool tripped = wait_until(
        [&] {
          const fidseek::sim::ArcosEmulatorStatus s = emulator.status();
          return s.watchdog_trips >= 1 && s.base.v_m_s == 0.0;
        },
        10.0);
    {  // then the emulator's watchdog tripped and the base came to rest
      REQUIRE(tripped);
      CHECK(emulator.status().watchdog_tripped);
      // The controller still holds the old setpoint: it would resume it on the next packet.
      CHECK(emulator.status().setpoint.v_m_s == Approx(0.3));
    }
    {  // and when the host loop resumes
      Seen seen;
      const PioneerStepResult first = client.step(now_s());
      seen.host_stall_stops += first.host_stall_stop ? 1 : 0;
      // Keep stepping for a while and look at the base the whole time.
      bool stayed_at_rest = true;
      const double until = now_s() + 0.6;
      step_until(
          client,
          [&] {
            stayed_at_rest = stayed_at_rest && emulator.status().base.v_m_s == 0.0;
            return now_s() > until;
          },
          5.0, &seen);
      {  // then the first thing sent is STOP, so the base does not drive off again
        CHECK(first.host_stall_stop);
        CHECK(seen.host_stall_stops == 1);
        CHECK(stayed_at_rest);
        CHECK(emulator.status().stops >= 1);
        CHECK(emulator.status().setpoint.v_m_s == 0.0);
        CHECK(emulator.status().motion_commands == motion_before);
        CHECK(client.connected());
      }
    }
  }
}

SCENARIO("a stalled host loop sends STOP and never re-sends the old motion") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerConfig config = config_for(emulator.port_path());
  config.host_stall_s = 0.3;
  PioneerClient client(config);
  REQUIRE(connects(client));
  REQUIRE(client.drive(0.3, 0.0) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.v_m_s > 0.25; }, 10.0));
  const std::uint64_t motion_before = emulator.status().motion_commands;
  const std::uint64_t stops_before = emulator.status().stops;

  WHEN("one cycle takes 0.6 s, twice the bound, well under the 2 s watchdog") {
    sleep_s(0.6);
    const PioneerStepResult r = client.step(now_s());
    THEN("that step sends STOP and the base decelerates to rest while the loop runs on") {
      CHECK(r.host_stall_stop);
      CHECK(client.counters().host_stall_stops == 1);
      REQUIRE(step_until(
          client, [&] { return client.odometry().base.v_m_s == 0.0; }, 10.0));
      CHECK(emulator.status().stops == stops_before + 1);
      CHECK(emulator.status().motion_commands == motion_before);
      CHECK(emulator.status().watchdog_trips == 0);
      CHECK(client.connected());
    }
  }
}

SCENARIO("losing the controller is reported by name and reconnection follows its return") {
  const std::string path = link_path("reconnect");
  UnicycleBase base;
  auto emulator = std::make_unique<ArcosEmulator>(
      base, ArcosEmulatorConfig{"Pioneer", "Pioneer", "p3dx-sh", 0.1, 2.0, 0.357, path});
  emulator->start();
  PioneerConfig config = config_for(path);
  config.link_timeout_s = 0.5;
  config.backoff_initial_s = 0.1;
  config.backoff_max_s = 0.4;
  PioneerClient client(config);
  REQUIRE(connects(client));

  {  // when the emulator goes away
    emulator.reset();
    Seen seen;
    REQUIRE(step_until(
        client, [&] { return !client.connected(); }, 10.0, &seen));
    {  // then the client reports the fault naming the port
      CHECK(seen.faults >= 1);
      CHECK((client.fault() == PioneerFault::kLinkLost ||
             client.fault() == PioneerFault::kPortIoError));
      CHECK(std::string(client.last_error()).find(path) != std::string::npos);
      CHECK(client.state() == PioneerState::kWaitingToReconnect);
    }
    {  // and when it stays away for a few attempts, then comes back
      const std::uint64_t attempts = client.counters().connect_attempts;
      REQUIRE(step_until(
          client, [&] { return client.counters().connect_attempts >= attempts + 2; }, 10.0));
      CHECK(client.fault() == PioneerFault::kPortOpenFailed);
      CHECK(std::string(client.last_error()).find(path) != std::string::npos);
      emulator = std::make_unique<ArcosEmulator>(
          base, ArcosEmulatorConfig{"Pioneer", "Pioneer", "p3dx-sh", 0.1, 2.0, 0.357, path});
      emulator->start();
      {  // then a reconnect attempt succeeds
        REQUIRE(step_until(
            client, [&] { return connected_with_odometry(client); }, 10.0));
        CHECK(client.counters().connections == 2);
        CHECK(client.fault() == PioneerFault::kNone);
        CHECK(emulator->status().sessions_opened == 1);
      }
    }
  }
}

SCENARIO("SIPs that stop for more than the 0.5 s bound are a lost link") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerConfig config = config_for(emulator.port_path());
  config.link_timeout_s = 0.5;
  config.backoff_initial_s = 0.1;
  PioneerClient client(config);
  REQUIRE(connects(client));
  // The controller falls silent but its port stays open (a serial cable never hangs up).
  emulator.stop();
  const double last_sip = client.odometry().stamp_s;
  Seen seen;
  REQUIRE(step_until(
      client, [&] { return client.fault() == PioneerFault::kLinkLost; }, 10.0, &seen));
  CHECK(seen.faults == 1);
  CHECK(now_s() - last_sip > 0.5);
  CHECK(client.counters().link_losses == 1);
  const std::string error = client.last_error();
  CHECK(error.find(emulator.port_path()) != std::string::npos);
  CHECK(error.find("link lost") != std::string::npos);
  // The port was still open, so the client told the controller STOP + CLOSE before closing it.
  CHECK(client.stop_sent_at_fault());
  // It comes back: the client reconnects and opens a new session.
  emulator.start();
  REQUIRE(step_until(
      client, [&] { return connected_with_odometry(client); }, 10.0));
  CHECK(client.counters().connections == 2);
}

SCENARIO("a session left open by a dead host is closed before connecting") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  GIVEN("a host that opened a session and vanished without CLOSE") {
    const int fd = ::open(emulator.port_path().c_str(), O_RDWR | O_NOCTTY);
    REQUIRE(fd >= 0);
    for (arcos::Command c :
         {arcos::Command::kSync0, arcos::Command::kSync1, arcos::Command::kSync2, arcos::kOpen}) {
      arcos::Frame f;
      REQUIRE(arcos::encode_command(c, f) == arcos::EncodeStatus::kOk);
      REQUIRE(::write(fd, f.data(), f.size) == static_cast<ssize_t>(f.size));
    }
    REQUIRE(wait_until([&] { return emulator.status().session == EmulatorSession::kOpen; }, 5.0));
    ::close(fd);
    WHEN("a new client connects") {
      PioneerClient client(config_for(emulator.port_path()));
      REQUIRE(connects(client, 15.0));
      THEN("it saw SIPs during sync, sent CLOSE and synced again") {
        CHECK(client.counters().stale_sessions_closed >= 1);
        CHECK(emulator.status().sessions_closed >= 1);
        CHECK(emulator.status().sessions_opened >= 2);
      }
    }
  }
}

SCENARIO("E_STOP stops the base and shows in the SIP flags until ENABLE") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerClient client(config_for(emulator.port_path()));
  REQUIRE(connects(client));
  REQUIRE(client.drive(0.3, 0.0) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.v_m_s > 0.1; }, 10.0));
  REQUIRE(client.emergency_stop() == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.e_stop; }, 10.0));
  CHECK_FALSE(client.odometry().base.motors_on);
  CHECK(client.odometry().base.v_m_s == 0.0);
  REQUIRE(client.enable_motors(true) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return !client.odometry().base.e_stop; }, 10.0));
  CHECK(client.odometry().base.motors_on);
  CHECK(client.odometry().base.v_m_s == 0.0);
}

SCENARIO("SETO restarts the odometry at the origin") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerClient client(config_for(emulator.port_path()));
  REQUIRE(connects(client));
  REQUIRE(client.drive_turning(0.3, 0.5) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.x_m > 0.05; }, 10.0));
  REQUIRE(client.stop() == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.v_m_s == 0.0; }, 10.0));
  REQUIRE(client.reset_odometry() == CommandStatus::kSent);
  REQUIRE(step_until(
      client,
      [&] {
        const arcos::BaseOdometry& o = client.odometry().base;
        return o.x_m == 0.0 && o.y_m == 0.0 && o.theta_rad == 0.0;
      },
      10.0));
}

SCENARIO("commands outside the p3dx limits or without a session are refused") {
  PioneerConfig config;
  config.set_device("/nonexistent/fidseek-port");
  PioneerClient client(config);
  CHECK(client.drive(0.1, 0.0) == CommandStatus::kNotConnected);
  CHECK(client.drive(1.5, 0.0) == CommandStatus::kOutOfRange);
  CHECK(client.drive_turning(0.0, 2.0) == CommandStatus::kOutOfRange);
  CHECK(client.drive(std::nan(""), 0.0) == CommandStatus::kOutOfRange);
  client.start();
  const PioneerStepResult r = client.step(0.0);
  CHECK(r.fault);
  CHECK(client.fault() == PioneerFault::kPortOpenFailed);
  CHECK(std::string(client.last_error()).find("/nonexistent/fidseek-port") != std::string::npos);
  CHECK(client.state() == PioneerState::kWaitingToReconnect);
  THEN("retries back off: 0.25 s, then doubling") {
    CHECK_FALSE(client.step(0.2).fault);  // before the first backoff has passed
    CHECK(client.step(0.26).fault);       // second attempt at 0.25 s
    CHECK_FALSE(client.step(0.7).fault);  // next one only after 0.25 + 0.5 s
    CHECK(client.step(0.76).fault);
    CHECK(client.counters().connect_attempts == 3);
  }
}

SCENARIO("step() and the commands make no heap allocation while connected") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerClient client(config_for(emulator.port_path()));
  REQUIRE(connects(client));
  const std::uint64_t sips_before = client.counters().sips;
  const std::uint64_t pulses_before = client.counters().pulses;
  int steps = 0;
  bool all_sent = true;
  // 1.2 s: about 12 SIPs, and more than one PULSE interval after the last command.
  const double until = now_s() + 1.2;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    while (now_s() < until) {
      static_cast<void>(client.step(now_s()));
      if (steps == 5) {
        all_sent = all_sent && client.drive(0.1, 0.0) == CommandStatus::kSent;
      } else if (steps == 10) {
        all_sent = all_sent && client.drive_turning(0.1, 0.2) == CommandStatus::kSent;
      } else if (steps == 15) {
        all_sent = all_sent && client.stop() == CommandStatus::kSent;
      }
      ++steps;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  CHECK(allocations == 0);
  CHECK(all_sent);
  CHECK(steps > 15);
  CHECK(client.counters().sips >= sips_before + 5);
  CHECK(client.counters().pulses >= pulses_before + 1);
  CHECK(client.connected());
}

SCENARIO("a stream handed to the client carries its bytes instead of its own serial port") {
  GIVEN("a client given a recording stream for a device that does not exist") {
    RecordingStream stream;
    PioneerConfig config;
    config.set_device("/nonexistent/fidseek-injected");
    config.baud = 19200;
    PioneerClient client(config, &stream);
    client.start();
    WHEN("the first step starts connecting") {
      const PioneerStepResult r = client.step(0.0);
      THEN("the stream is opened with the configured device and baud and gets SYNC0") {
        CHECK_FALSE(r.fault);
        CHECK(client.state() == PioneerState::kSyncing);
        CHECK(stream.opened_device == "/nonexistent/fidseek-injected");
        CHECK(stream.opened_baud == 19200);
        // reference/pioneer-arcos.md, command table: SYNC0 is FA FB 03 00 00 00.
        CHECK(stream.written == std::vector<std::uint8_t>{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
      }
    }
    WHEN("the stream refuses every write") {
      stream.fail_writes = true;
      const PioneerStepResult r = client.step(0.0);
      THEN("SYNC0 fails as a port I/O error that carries the stream's own message") {
        CHECK(r.fault);
        CHECK(client.fault() == PioneerFault::kPortIoError);
        const std::string error = client.last_error();
        CHECK(error.find("SYNC0") != std::string::npos);
        CHECK(error.find("fake: write refused") != std::string::npos);
        CHECK(stream.written.empty());
      }
    }
  }
}

SCENARIO("an e-stop latch keeps the motors off across a lost link and its reconnect") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  emulator.start();
  PioneerConfig config = config_for(emulator.port_path());
  config.backoff_initial_s = 0.1;
  PioneerClient client(config);
  REQUIRE(connects(client));
  REQUIRE(client.odometry().base.motors_on);  // ENABLE 1 after OPEN, by default
  // The latch: E_STOP, and no ENABLE on any later connect.
  REQUIRE(client.emergency_stop() == CommandStatus::kSent);
  client.set_enable_on_connect(false);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.e_stop; }, 10.0));
  // The controller goes silent, comes back, and the client opens a new session by itself.
  emulator.stop();
  REQUIRE(step_until(
      client, [&] { return client.fault() == PioneerFault::kLinkLost; }, 10.0));
  emulator.start();
  REQUIRE(step_until(
      client, [&] { return client.connected() && client.counters().connections == 2; }, 10.0));
  // SIPs of the new session keep saying motors off: the reconnect sent no ENABLE.
  const std::uint64_t after = client.odometry().sequence + 5;
  REQUIRE(step_until(
      client, [&] { return client.odometry().sequence > after; }, 10.0));
  CHECK_FALSE(client.odometry().base.motors_on);
  // The operator's reset: ENABLE 1, and the motors are on; no motion was commanded.
  client.set_enable_on_connect(true);
  REQUIRE(client.enable_motors(true) == CommandStatus::kSent);
  REQUIRE(step_until(
      client, [&] { return client.odometry().base.motors_on; }, 10.0));
  CHECK(client.odometry().base.v_m_s == 0.0);
}
