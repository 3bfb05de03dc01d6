// The Cyton's bus over the world's arm, driven with protocol 1.0 packets built by hand from the
// reference (FF FF id LEN instruction params CHK, CHK = ~(id + LEN + instruction + params)).
// Joint 3 (elbow pitch) has init tick 2070 in the firmware's calibration.
#include "simulation/sil/world_arm_devices.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/scenario.hpp"
#include "tests/drivers/cyton/dynamixel2_frames.hpp"
#include "tests/support/allocation_counter.hpp"

using namespace fidseek::sim;
using namespace fidseek::sim::sil;
using Reply = fidseek::sim::dynamixel::DynamixelBus::ReplyBytes;

namespace {

std::vector<std::uint8_t> to_vector(const Reply& r) { return {r.begin(), r.end()}; }

void run_for(WorldLink& link, double seconds) {
  const int steps = static_cast<int>(seconds / 0.001 + 0.5);
  for (int i = 0; i < steps; ++i) {
    static_cast<void>(link.advance(0.001));
  }
}

// WRITE id 3, Torque Enable (24) = 1: sum 03+04+03+18+01 = 0x23, CHK 0xDC.
const std::vector<std::uint8_t> kTorqueOn{0xFF, 0xFF, 0x03, 0x04, 0x03, 0x18, 0x01, 0xDC};
// WRITE id 3, Goal Position (30) = 2582 (0x0A16, init + 512 = +pi/4) and Moving Speed = 84
// (0x54: 84 x 0.114 rpm = 1.00279 rad/s): sum 0x9F, CHK 0x60.
const std::vector<std::uint8_t> kGoal{0xFF, 0xFF, 0x03, 0x07, 0x03, 0x1E,
                                      0x16, 0x0A, 0x54, 0x00, 0x60};
// READ id 3, Present Position (36), 4 bytes (position and speed): sum 0x31, CHK 0xCE.
const std::vector<std::uint8_t> kReadState{0xFF, 0xFF, 0x03, 0x04, 0x02, 0x24, 0x04, 0xCE};
// The status a WRITE gets at return level 2: FF FF 03 02 00 FA.
const std::vector<std::uint8_t> kWriteOk{0xFF, 0xFF, 0x03, 0x02, 0x00, 0xFA};

}  // namespace

SCENARIO("A joint goal written over the bus moves the world's joint, read back in ticks") {
  const Scenario scenario = paper_scenario();
  const CytonToolKinematics kinematics(arm_config(scenario));
  WorldLink link(scenario.world, kinematics, 3);
  WorldArmDevices devices(link, cyton_default_calibration());
  Reply replies;

  GIVEN("the world's arm at rest at zero") {
    devices.receive(0.0, kReadState.data(), kReadState.size(), replies);
    THEN("joint 3 reports its init tick 2070 (0x0816) at speed 0") {
      // Status: FF FF 03 06 00 16 08 00 00, CHK = ~(03+06+16+08) = ~0x27 = 0xD8.
      CHECK(to_vector(replies) ==
            std::vector<std::uint8_t>{0xFF, 0xFF, 0x03, 0x06, 0x00, 0x16, 0x08, 0x00, 0x00, 0xD8});
    }
  }

  GIVEN("torque on and a goal of +pi/4 at 1.00279 rad/s") {
    devices.receive(0.0, kTorqueOn.data(), kTorqueOn.size(), replies);
    CHECK(to_vector(replies) == kWriteOk);
    replies.clear();
    devices.receive(0.0, kGoal.data(), kGoal.size(), replies);
    CHECK(to_vector(replies) == kWriteOk);
    CHECK(devices.arm_commands() == 2);

    WHEN("0.5 s pass") {
      run_for(link, 0.5);
      replies.clear();
      devices.receive(0.5, kReadState.data(), kReadState.size(), replies);
      // Trapezoid at a = 4 rad/s^2: ramp to v = 1.00279 in v/a = 0.2507 s over
      // v^2 / (2a) = 0.12570 rad, then 0.2493 s at v = 0.25000 rad: 0.37570 rad = 244.9 ticks.
      // Present Speed: 1.00279 rad/s = 9.576 rpm = 87.05 counts of 0.11 rpm -> 87.
      THEN("it is 245 ticks on (2315 +- 1), turning at 87 counts") {
        REQUIRE(replies.size() == 10);
        const int tick = replies[5] | (replies[6] << 8);
        CHECK(std::abs(tick - 2315) <= 1);
        CHECK((replies[7] | (replies[8] << 8)) == 87);
      }
    }
    WHEN("1.5 s pass (the move takes pi/4 / v + v / a = 1.034 s)") {
      run_for(link, 1.5);
      replies.clear();
      devices.receive(1.5, kReadState.data(), kReadState.size(), replies);
      THEN("it stands on its goal, 2582 (0x0A16), at speed 0") {
        // FF FF 03 06 00 16 0A 00 00, CHK = ~(03+06+16+0A) = ~0x29 = 0xD6.
        CHECK(to_vector(replies) == std::vector<std::uint8_t>{0xFF, 0xFF, 0x03, 0x06, 0x00, 0x16,
                                                              0x0A, 0x00, 0x00, 0xD6});
        CHECK(link.arm_state().position(3) == Approx(3.14159265358979 / 4.0).margin(1e-12));
      }
    }
  }

  GIVEN("torque off (the servos' power-up state) and a goal") {
    devices.receive(0.0, kGoal.data(), kGoal.size(), replies);
    run_for(link, 1.5);
    THEN("the world's joint holds where it was") { CHECK(link.arm_state().position(3) == 0.0); }
  }

  GIVEN("the devices after construction") {
    devices.receive(0.0, kTorqueOn.data(), kTorqueOn.size(), replies);
    const std::size_t allocations = fidseek::test::count_allocations([&] {
      for (int i = 0; i < 50; ++i) {
        replies.clear();
        devices.receive(0.001 * i, kGoal.data(), kGoal.size(), replies);
        devices.receive(0.001 * i, kReadState.data(), kReadState.size(), replies);
        static_cast<void>(link.advance(0.001));
      }
    });
    THEN("serving the bus and stepping the world allocates nothing") { CHECK(allocations == 0); }
  }
}

SCENARIO("The scenario's servo models are what the arm's servos report") {
  Scenario scenario = parse_scenario(
      "[arm]\nservo_models = [320, 320, 310, 310, 310, 29, 29, 29]\n", "models.toml");
  const CytonToolKinematics kinematics(arm_config(scenario));
  WorldLink link(scenario.world, kinematics, 3);
  WorldArmDevices devices(link, cyton_default_calibration(), scenario.world.servo_models);
  Reply replies;
  // READ id 0 and id 3, Model Number (0), 3 bytes: ~(00+04+02+00+03) = F6, ~(03+...) = F3.
  const std::vector<std::uint8_t> read0{0xFF, 0xFF, 0x00, 0x04, 0x02, 0x00, 0x03, 0xF6};
  const std::vector<std::uint8_t> read3{0xFF, 0xFF, 0x03, 0x04, 0x02, 0x00, 0x03, 0xF3};
  devices.receive(0.0, read0.data(), read0.size(), replies);
  // MX-106 = 320 = 0x0140, firmware 36 (0x24): ~(00+05+00+40+01+24) = 0x95.
  CHECK(std::vector<std::uint8_t>(replies.begin(), replies.end()) ==
        std::vector<std::uint8_t>{0xFF, 0xFF, 0x00, 0x05, 0x00, 0x40, 0x01, 0x24, 0x95});
  replies.clear();
  devices.receive(0.0, read3.data(), read3.size(), replies);
  // MX-64 = 310 = 0x0136: ~(03+05+00+36+01+24) = 0x9C.
  CHECK(std::vector<std::uint8_t>(replies.begin(), replies.end()) ==
        std::vector<std::uint8_t>{0xFF, 0xFF, 0x03, 0x05, 0x00, 0x36, 0x01, 0x24, 0x9C});
}

SCENARIO("Over protocol 2.0 the same goal moves the world's joint, and a reset holds it") {
  const Scenario scenario = paper_scenario();
  const CytonToolKinematics kinematics(arm_config(scenario));
  WorldLink link(scenario.world, kinematics, 3);
  WorldArmDevices devices(link, cyton_default_calibration(), WorldConfig{}.servo_models, 2);
  Reply replies;
  using fidseek::test::frame2;
  using fidseek::test::status2;
  const auto send = [&](double now, const std::vector<std::uint8_t>& request) {
    replies.clear();
    devices.receive(now, request.data(), request.size(), replies);
    return to_vector(replies);
  };
  // MX(2.0): Torque Enable 64 = 0x40; Profile Velocity 112 = 0x70 then Goal Position 116, 4
  // bytes each: 42 x 0.229 rpm is the 1.0 Moving Speed 84 (1.00279 rad/s) of the scenario
  // above, and 2582 = 0x0A16 its goal.
  REQUIRE(send(0.0, frame2(3, 0x03, {0x40, 0x00, 0x01})) == status2(3, 0));
  REQUIRE(send(0.0, frame2(3, 0x03, {0x70, 0x00, 42, 0, 0, 0, 0x16, 0x0A, 0, 0})) == status2(3, 0));
  WHEN("1.5 s pass") {
    run_for(link, 1.5);
    THEN("Present Position (132 = 0x84, 4 bytes) reads the goal, 2582, as in protocol 1.0") {
      CHECK(send(1.5, frame2(3, 0x02, {0x84, 0x00, 0x04, 0x00})) ==
            status2(3, 0, {0x16, 0x0A, 0x00, 0x00}));
      CHECK(link.arm_state().position(3) == Approx(3.14159265358979 / 4.0).margin(1e-12));
    }
  }
  WHEN("id 3 is factory reset (0x01, keep the ID) half-way") {
    run_for(link, 0.5);
    REQUIRE(send(0.5, frame2(3, 0x06, {0x01})) == status2(3, 0));
    const double held = link.arm_state().position(3);
    run_for(link, 1.0);
    THEN("the torque is off and the world's joint brakes to a stop short of the old goal") {
      CHECK(devices.joint(3).speed_limit_rad_s() == 0.0);
      // Braking from v = 1.00279 rad/s at a = 4 rad/s^2 takes v^2 / (2a) = 0.12570 rad.
      CHECK(link.arm_state().position(3) == Approx(held + 0.12570).margin(1e-3));
      const double stopped = link.arm_state().position(3);
      run_for(link, 0.5);
      CHECK(link.arm_state().position(3) == stopped);
      CHECK(stopped < 3.14159265358979 / 4.0 - 0.1);
    }
  }
}
