// The ARCOS emulator driven by poll(now) on a simulated clock, with a raw host on the other end
// of the pseudo-terminal: protocol timing (SIP period, 2 s watchdog) is checked exactly, without
// depending on how fast the machine runs.

#include "simulation/emulators/pioneer/arcos_emulator.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "drivers/pioneer/arcos_command.hpp"
#include "drivers/pioneer/robot_identity.hpp"
#include "drivers/pioneer/standard_sip.hpp"
#include "simulation/emulators/pioneer/unicycle_base.hpp"
#include "tests/drivers/pioneer/emulator_raw_host.hpp"

namespace arcos = fidseek::drivers::arcos;
using fidseek::sim::ArcosEmulator;
using fidseek::sim::ArcosEmulatorConfig;
using fidseek::sim::EmulatorSession;
using fidseek::sim::UnicycleBase;

using fidseek::test::open_emulator_session;
using fidseek::test::pump;
using fidseek::test::RawHost;
using fidseek::test::wall_s;

SCENARIO("the emulator answers the handshake with its configured identity") {
  UnicycleBase base;
  ArcosEmulatorConfig config;
  config.name = "Robo";
  config.subclass = "p3dx";
  ArcosEmulator emulator(base, config);
  RawHost host(emulator.port_path());
  host.send(arcos::Command::kSync0);
  pump(emulator, 0.0, 1);
  host.send(arcos::Command::kSync1);
  pump(emulator, 0.0, 2);
  host.send(arcos::Command::kSync2);
  pump(emulator, 0.0, 3);
  const std::vector<arcos::Packet> replies = host.receive();
  REQUIRE(replies.size() == 3);
  CHECK(replies[0].size == 1);
  CHECK(replies[0].id() == 0);
  CHECK(replies[1].size == 1);
  CHECK(replies[1].id() == 1);
  arcos::RobotIdentity id;
  REQUIRE(arcos::parse_sync2_reply(replies[2], id) == arcos::IdentityStatus::kOk);
  CHECK(std::string(id.name.data()) == "Robo");
  CHECK(std::string(id.robot_class.data()) == "Pioneer");
  CHECK(std::string(id.subclass.data()) == "p3dx");
  CHECK(emulator.status().session == EmulatorSession::kWaitingOpen);
}

SCENARIO("SIPs come every 100 ms of the emulator's clock and carry the motion in device units") {
  UnicycleBase base;
  ArcosEmulatorConfig config;
  config.subclass = "p3dx";  // 0.485 mm per position unit
  ArcosEmulator emulator(base, config);
  RawHost host(emulator.port_path());
  std::uint64_t packets = open_emulator_session(emulator, host, 0.0);
  static_cast<void>(host.receive());  // echoes and the first SIP

  // Polls every 10 ms, offset by 5 ms from the SIP grid: one SIP per 100 ms.
  const std::uint64_t sips_at_open = emulator.status().sips_sent;
  for (int k = 0; k < 100; ++k) {
    emulator.poll(0.005 + 0.01 * k, 0);
  }
  CHECK(emulator.status().sips_sent - sips_at_open == 9);  // 0.105, 0.205, ..., 0.905
  CHECK(emulator.status().base.v_m_s == 0.0);              // motors are off after OPEN
  static_cast<void>(host.receive());

  host.send(arcos::Command::kEnable, 1);
  host.send(arcos::Command::kVel, 200);
  packets += 2;
  pump(emulator, 1.0, packets);
  // Drive to t = 2.5 with a PULSE every 0.5 s; remember when the last SIP went out.
  double last_sip_time = 0.0;
  std::uint64_t sips = emulator.status().sips_sent;
  for (int k = 1; k <= 150; ++k) {
    const double t = 1.0 + 0.01 * k;
    if (k % 50 == 0) {
      host.send(arcos::kPulse);
      pump(emulator, t, ++packets);
    } else {
      emulator.poll(t, 0);
    }
    if (emulator.status().sips_sent != sips) {
      sips = emulator.status().sips_sent;
      last_sip_time = t;
    }
  }
  const std::vector<arcos::Packet> received = host.receive();
  REQUIRE_FALSE(received.empty());
  arcos::StandardSip sip;
  REQUIRE(arcos::decode_standard_sip(received.back(), sip) == arcos::SipDecodeStatus::kOk);
  THEN("the last SIP shows cruise at 200 mm/s and the distance of a 0.3 m/s^2 ramp") {
    CHECK(sip.type == arcos::kSipMoving);
    CHECK(sip.left_vel == 200);
    CHECK(sip.right_vel == 200);
    CHECK((sip.flags & arcos::kFlagMotorsOn) != 0);
    // x = v (t - t0) - v^2 / (2 a), t0 = 1.0 s, v = 0.2 m/s, a = 0.3 m/s^2; the setpoint may
    // act up to one 5 ms poll early and the 10 ms integration steps add under 1 mm.
    const double x_m = 0.2 * (last_sip_time - 1.0) - 0.04 / 0.6;
    const double units = x_m * 1000.0 / 0.485;
    CHECK(std::abs(sip.xpos - units) <= 3.0 / 0.485);
    CHECK(sip.ypos == 0);
    CHECK(sip.thpos == 0);
    CHECK(sip.has_battery_x10);
  }
}

SCENARIO("the watchdog stops the base after exactly 2 s without a packet, and resumes after") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  RawHost host(emulator.port_path());
  std::uint64_t packets = open_emulator_session(emulator, host, 0.0);
  host.send(arcos::Command::kEnable, 1);
  host.send(arcos::Command::kVel, 200);
  packets += 2;
  pump(emulator, 0.0, packets);  // last packet at t = 0
  for (int k = 1; k <= 199; ++k) {
    emulator.poll(0.01 * k, 0);
  }
  CHECK_FALSE(emulator.status().watchdog_tripped);
  CHECK(emulator.status().base.v_m_s == Approx(0.2));
  emulator.poll(2.01, 0);
  CHECK(emulator.status().watchdog_tripped);
  CHECK(emulator.status().watchdog_trips == 1);
  // Decelerating at 0.3 m/s^2 from 0.2 m/s: 0.05 m/s after 0.5 s, at rest after 2/3 s.
  emulator.poll(2.51, 0);
  CHECK(emulator.status().base.v_m_s == Approx(0.05).margin(0.003));
  emulator.poll(3.0, 0);
  CHECK(emulator.status().base.v_m_s == 0.0);
  CHECK(emulator.status().setpoint.v_m_s == Approx(0.2));  // still held
  WHEN("a packet arrives again") {
    host.send(arcos::kPulse);
    pump(emulator, 3.0, ++packets);
    emulator.poll(3.5, 0);
    THEN("the base accelerates back to its old setpoint, as the reference warns") {
      CHECK_FALSE(emulator.status().watchdog_tripped);
      CHECK(emulator.status().base.v_m_s == Approx(0.15).margin(0.003));
    }
  }
}

SCENARIO("E_STOP, SYNC during a session and CLOSE") {
  UnicycleBase base;
  ArcosEmulator emulator(base);
  RawHost host(emulator.port_path());
  std::uint64_t packets = open_emulator_session(emulator, host, 0.0);
  host.send(arcos::Command::kEnable, 1);
  host.send(arcos::Command::kVel, 300);
  packets += 2;
  pump(emulator, 0.0, packets);
  emulator.poll(0.5, 0);
  REQUIRE(emulator.status().base.v_m_s > 0.1);
  static_cast<void>(host.receive());

  host.send(arcos::Command::kEStop);
  pump(emulator, 0.5, ++packets);
  CHECK(emulator.status().base.v_m_s == 0.0);  // at once, no deceleration ramp
  CHECK(emulator.status().e_stop);
  CHECK_FALSE(emulator.status().base.motors_enabled);

  host.send(arcos::Command::kSync0);
  pump(emulator, 0.6, ++packets);
  emulator.poll(0.7, 0);
  const std::vector<arcos::Packet> during = host.receive();
  bool only_sips = !during.empty();
  for (const arcos::Packet& p : during) {
    only_sips = only_sips && arcos::is_standard_sip_type(p.id());
  }
  CHECK(only_sips);  // SYNC0 in an open session is a PULSE: no echo
  arcos::StandardSip sip;
  REQUIRE(arcos::decode_standard_sip(during.back(), sip) == arcos::SipDecodeStatus::kOk);
  CHECK((sip.flags & arcos::kFlagEStopMask) != 0);
  CHECK((sip.flags & arcos::kFlagMotorsOn) == 0);

  host.send(arcos::kClose);
  pump(emulator, 0.8, ++packets);
  CHECK(emulator.status().session == EmulatorSession::kWaitingSync0);
  CHECK(emulator.status().sessions_closed == 1);
  emulator.poll(1.5, 0);
  static_cast<void>(host.receive());
  emulator.poll(2.0, 0);
  CHECK(host.receive().empty());  // no SIPs once closed
}

SCENARIO("the unicycle base follows its limits") {
  UnicycleBase base;
  base.set_motors_enabled(true);
  fidseek::sim::BaseSetpoint sp;
  sp.v_m_s = 0.5;
  base.set_setpoint(sp);
  base.advance(0.5);
  // v = a t = 0.15 m/s, x = a t^2 / 2 = 0.0375 m (semi-implicit steps of 10 ms: + a t dt / 2).
  CHECK(base.state().v_m_s == Approx(0.15));
  CHECK(base.state().x_m == Approx(0.0375 + 0.3 * 0.5 * 0.01 / 2).margin(1e-9));
  GIVEN("a speed above the p3dx limit") {
    sp.v_m_s = 3.0;
    base.set_setpoint(sp);
    base.advance(10.0);
    CHECK(base.state().v_m_s == Approx(1.0));
  }
  GIVEN("a heading setpoint") {
    sp.v_m_s = 0.0;
    sp.rotation = fidseek::sim::BaseSetpoint::Rotation::kHeading;
    sp.heading_rad = 1.5;
    base.set_setpoint(sp);
    base.advance(10.0);
    CHECK(base.state().theta_rad == Approx(1.5).margin(1e-3));
    CHECK(std::abs(base.state().w_rad_s) < 1e-2);
  }
  GIVEN("the motors are turned off") {
    base.set_motors_enabled(false);
    const double x = base.state().x_m;
    base.advance(1.0);
    CHECK(base.state().v_m_s == 0.0);
    CHECK(base.state().x_m == x);
  }
  GIVEN("an emergency stop") {
    base.emergency_stop();
    CHECK(base.state().v_m_s == 0.0);
    base.advance(1.0);
    CHECK(base.state().v_m_s == 0.0);
  }
}
