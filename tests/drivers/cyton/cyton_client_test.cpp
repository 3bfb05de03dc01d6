// The Cyton client against the Dynamixel bus emulator over a real pseudo-terminal, through the
// client's own SerialPort (the stream the robot runs). The emulator runs in its own thread in
// real time; every wait is a condition with a generous deadline, and no assertion depends on how
// fast the machine is. One scenario hands the client a scripted stream instead.

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "drivers/cyton/cyton_client.hpp"
#include "drivers/cyton/mx_control_table.hpp"
#include "drivers/cyton/mx_units.hpp"
#include "drivers/cyton/status_error.hpp"
#include "drivers/serial/byte_stream.hpp"
#include "drivers/serial/serial_port.hpp"
#include "simulation/emulators/dynamixel/dynamixel_emulator.hpp"
#include "tests/support/allocation_counter.hpp"

namespace cyton = fidseek::drivers::cyton;
namespace addr = fidseek::drivers::dynamixel::mx::address;
namespace model = fidseek::drivers::dynamixel::mx::model;
using cyton::CytonStatus;
using fidseek::sim::dynamixel::DynamixelEmulator;
using fidseek::sim::dynamixel::DynamixelEmulatorConfig;
using fidseek::sim::dynamixel::MxFault;
using fidseek::sim::dynamixel::MxServo;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadiansPerTick = 2 * kPi / 4096;

// Servos start at the calibration's init ticks (angle 0), MX-64 joints and an MX-28 gripper.
DynamixelEmulatorConfig emulator_config() {
  DynamixelEmulatorConfig config;
  config.joint_model = model::kMx64;
  config.gripper_model = model::kMx28;
  config.initial_position = {2037, 2067, 2050, 2070, 2037, 2050, 2040, 1902};
  return config;
}

cyton::CytonConfig client_config(const std::string& port) {
  cyton::CytonConfig config;
  config.device = port;
  // Generous: a loaded 2-core machine may deschedule the emulator thread for a while.
  config.reply_timeout_ms = 250;
  config.retries = 2;
  return config;
}

// client.open(), with the client's error text attached to the next assertion when it fails.
CytonStatus open_or_explain(cyton::CytonClient& client) {
  const CytonStatus status = client.open();
  if (status != CytonStatus::kOk) {
    UNSCOPED_INFO(client.last_error());
  }
  return status;
}

template <typename Condition>
bool eventually(Condition&& condition, double seconds = 10.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

// Answers every write with `reply` and keeps what was written; its writes can be made to fail.
class ScriptedStream final : public fidseek::drivers::ByteStream {
 public:
  std::vector<std::uint8_t> reply;
  std::vector<std::uint8_t> written;
  bool fail_writes = false;

  bool open(const char* /*device*/, int /*baud*/) override {
    open_ = true;
    return true;
  }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  long read_some(std::uint8_t* buffer, std::size_t n, unsigned /*timeout_ms*/) override {
    const std::size_t count = std::min(n, unread_.size());
    std::copy_n(unread_.begin(), count, buffer);
    unread_.erase(unread_.begin(), unread_.begin() + static_cast<std::ptrdiff_t>(count));
    return static_cast<long>(count);
  }
  bool write_all(const std::uint8_t* data, std::size_t n, unsigned /*timeout_ms*/) override {
    if (fail_writes) {
      return false;
    }
    written.assign(data, data + n);
    unread_ = reply;
    return true;
  }
  void discard_input() override { unread_.clear(); }
  const char* last_error() const override { return fail_writes ? "fake: write refused" : ""; }

 private:
  bool open_ = false;
  std::vector<std::uint8_t> unread_;
};

// Reads the state until every joint is within one tick of its goal (bounded wait).
bool converges(cyton::CytonClient& client, const cyton::GoalReport& report,
               cyton::ArmState& state) {
  return eventually([&] {
    if (client.read_state(state) != CytonStatus::kOk) {
      return false;
    }
    for (std::size_t j = 0; j < 7; ++j) {
      if (std::abs(static_cast<int>(state.position_ticks[j]) - report.goal_ticks[j]) > 1) {
        return false;
      }
    }
    return true;
  });
}

std::uint16_t servo_register(DynamixelEmulator& emulator, std::uint8_t id, std::uint8_t address) {
  std::uint16_t value = 0;
  REQUIRE(emulator.with_servo(id, [&](MxServo& servo) { value = servo.register16(address); }));
  return value;
}

}  // namespace

SCENARIO("scan finds the arm's eight servos with their models") {
  DynamixelEmulator emulator(emulator_config());
  emulator.start();
  cyton::CytonClient client(client_config(emulator.port()));
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);

  cyton::ScanResult scan;
  REQUIRE(client.scan(scan) == CytonStatus::kOk);
  THEN("ids 0..7 answer, joints MX-64 (310), gripper MX-28 (29)") {
    REQUIRE(scan.found.size() == 8);
    for (std::uint8_t id = 0; id < 8; ++id) {
      const cyton::ServoInfo* info = scan.find(id);
      REQUIRE(info != nullptr);
      REQUIRE(info->model == (id < 7 ? 310 : 29));
      CHECK(info->firmware == 36);  // the emulated servos' Firmware Version register
      REQUIRE(info->error == 0);
    }
  }
  WHEN("the arm is initialised with MX-64 joints expected") {
    cyton::CytonConfig config = client_config(emulator.port());
    for (std::size_t j = 0; j < 7; ++j) {
      config.expected_models[j] = model::kMx64;
    }
    cyton::CytonClient strict(config);
    REQUIRE(strict.open() == CytonStatus::kOk);
    REQUIRE(strict.initialise(scan) == CytonStatus::kOk);
    THEN("every servo's return delay is 0 (it was 250)") {
      for (std::uint8_t id = 0; id < 8; ++id) {
        std::uint16_t delay = 1;
        REQUIRE(emulator.with_servo(
            id, [&](MxServo& servo) { delay = servo.register8(addr::kReturnDelayTime); }));
        REQUIRE(delay == 0);
      }
    }
  }
  WHEN("torque is switched on, then off") {
    auto torque_count = [&] {
      int on = 0;
      for (std::uint8_t id = 0; id < 8; ++id) {
        REQUIRE(emulator.with_servo(id, [&](MxServo& servo) { on += servo.torque_enabled(); }));
      }
      return on;
    };
    REQUIRE(client.set_torque(true) == CytonStatus::kOk);
    const int on_after_enable = torque_count();
    REQUIRE(client.set_torque(false) == CytonStatus::kOk);
    THEN("all eight servos follow, each write acknowledged") {
      REQUIRE(on_after_enable == 8);
      REQUIRE(torque_count() == 0);
    }
  }
  WHEN("MX-28 joints are expected but the arm has MX-64") {
    cyton::CytonConfig config = client_config(emulator.port());
    config.expected_models[0] = model::kMx28;
    cyton::CytonClient strict(config);
    REQUIRE(strict.open() == CytonStatus::kOk);
    THEN("initialise refuses, naming the joint and both models") {
      REQUIRE(strict.initialise(scan) == CytonStatus::kModelMismatch);
      const std::string message = strict.last_error();
      REQUIRE(message.find("shoulder_roll (id 0)") != std::string::npos);
      REQUIRE(message.find("310") != std::string::npos);
      REQUIRE(message.find("expected 29") != std::string::npos);
    }
  }
}

SCENARIO("a missing gripper is reported by name") {
  DynamixelEmulatorConfig config = emulator_config();
  config.servo_count = 7;
  DynamixelEmulator emulator(config);
  emulator.start();
  cyton::CytonConfig client = client_config(emulator.port());
  client.reply_timeout_ms = 50;  // id 7 is pinged 3 times before it is declared missing
  cyton::CytonClient arm(client);
  REQUIRE(arm.open() == CytonStatus::kOk);
  cyton::ScanResult scan;
  REQUIRE(arm.initialise(scan) == CytonStatus::kMissingServo);
  REQUIRE(scan.found.size() == 7);
  REQUIRE(std::string(arm.last_error()).find("gripper (id 7)") != std::string::npos);
}

SCENARIO("all seven joints move to their goals at the commanded speed") {
  DynamixelEmulator emulator(emulator_config());
  emulator.start();
  cyton::CytonClient client(client_config(emulator.port()));
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);
  cyton::ScanResult scan;
  REQUIRE(client.initialise(scan) == CytonStatus::kOk);
  REQUIRE(client.set_torque(true) == CytonStatus::kOk);

  const cyton::JointVector goal{0.3, -0.4, 0.5, -0.6, 0.2, -0.1, 0.45};
  const cyton::JointVector speed{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  cyton::GoalReport report;
  REQUIRE(client.write_goals(goal, speed, report) == CytonStatus::kOk);

  THEN("nothing was clamped and each servo holds goal = init + angle x 4096 / 2 pi, speed 84") {
    REQUIRE_FALSE(report.any_position_clamped());
    REQUIRE_FALSE(report.any_speed_clamped());
    const std::uint16_t init[] = {2037, 2067, 2050, 2070, 2037, 2050, 2040};
    REQUIRE(eventually([&] { return servo_register(emulator, 6, addr::kMovingSpeed) == 84; }));
    for (std::uint8_t j = 0; j < 7; ++j) {
      const auto expected =
          static_cast<std::uint16_t>(std::lround(init[j] + goal[j] / kRadiansPerTick));
      REQUIRE(report.goal_ticks[j] == expected);
      REQUIRE(servo_register(emulator, j, addr::kGoalPosition) == expected);
      REQUIRE(servo_register(emulator, j, addr::kMovingSpeed) == 84);
    }
  }
  THEN("while moving, joint 3 (0.6 rad away) runs at 84 x 0.114 rpm = 1.0028 rad/s") {
    cyton::ArmState state;
    bool seen_full_speed = false;
    REQUIRE(eventually([&] {
      if (client.read_state(state) != CytonStatus::kOk) {
        return false;
      }
      const double remaining = std::fabs(state.position_rad[3] - goal[3]);
      if (remaining > 0.1 && remaining < 0.5) {
        // Present speed is quantised to 0.11 rpm = 0.0115 rad/s per count.
        seen_full_speed = std::fabs(state.velocity_rad_s[3] - (-84 * 0.114 * 2 * kPi / 60)) < 0.012;
        return true;
      }
      return false;
    }));
    REQUIRE(seen_full_speed);
  }
  THEN("the positions read back converge to the goals within one tick") {
    cyton::ArmState state;
    REQUIRE(converges(client, report, state));
    for (std::size_t j = 0; j < 7; ++j) {
      REQUIRE(state.position_rad[j] == Approx(goal[j]).margin(1.5 * kRadiansPerTick));
      REQUIRE(state.error[j] == 0);
    }
  }
}

SCENARIO("a goal beyond a joint limit is clamped and the clamp reported") {
  DynamixelEmulator emulator(emulator_config());
  emulator.start();
  cyton::CytonClient client(client_config(emulator.port()));
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);
  // Joint 1 (shoulder_pitch): max 3246 ticks = (3246 - 2067) x 2 pi / 4096 = 1.8085 rad.
  const cyton::JointVector goal{0.0, 2.5, 0.0, 0.0, 0.0, 0.0, 0.0};
  const cyton::JointVector speed{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.0};
  cyton::GoalReport report;
  REQUIRE(client.write_goals(goal, speed, report) == CytonStatus::kOk);
  THEN("joint 1 is sent its max tick 3246, only it is flagged, and speed 0 became 1 count") {
    REQUIRE(report.position_clamped[1]);
    REQUIRE(report.goal_ticks[1] == 3246);
    for (std::size_t j = 0; j < 7; ++j) {
      if (j != 1) {
        REQUIRE_FALSE(report.position_clamped[j]);
      }
    }
    REQUIRE(report.speed_counts[6] == 1);
    REQUIRE(report.speed_clamped[6]);
    REQUIRE(eventually([&] { return servo_register(emulator, 1, addr::kGoalPosition) == 3246; }));
    REQUIRE(servo_register(emulator, 6, addr::kMovingSpeed) == 1);
  }
  THEN("a NaN goal sends nothing") {
    const cyton::JointVector bad{0.0, 0.0, std::nan(""), 0.0, 0.0, 0.0, 0.0};
    REQUIRE(client.write_goals(bad, speed, report) == CytonStatus::kInvalidArgument);
    REQUIRE(std::string(client.last_error()).find("shoulder_yaw") != std::string::npos);
  }
}

SCENARIO("an overload on one servo reaches the client by joint and name") {
  DynamixelEmulator emulator(emulator_config());
  emulator.start();
  cyton::CytonClient client(client_config(emulator.port()));
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);
  REQUIRE(client.set_torque(true) == CytonStatus::kOk);
  REQUIRE(emulator.inject_fault(3, MxFault::kOverload));

  cyton::ArmState state;
  REQUIRE(client.read_state(state) == CytonStatus::kServoFault);
  THEN("joint 3 carries the overload bit, the others nothing, and the message names it") {
    REQUIRE(state.error[3] == fidseek::drivers::dynamixel::status_error::kOverload);
    for (std::size_t j = 0; j < 7; ++j) {
      if (j != 3) {
        REQUIRE(state.error[j] == 0);
      }
    }
    const std::string message = client.last_error();
    REQUIRE(message.find("elbow_pitch (id 3): overload") != std::string::npos);
    REQUIRE(message.find(emulator.port()) != std::string::npos);
    char text[128];
    (void)cyton::format_faults(state.error, text, sizeof text);
    REQUIRE(std::string(text) == "elbow_pitch (id 3): overload");
  }
  THEN("the servo shut its torque off, as a real MX does") {
    bool torque = true;
    REQUIRE(emulator.with_servo(3, [&](MxServo& servo) { torque = servo.torque_enabled(); }));
    REQUIRE_FALSE(torque);
  }
  THEN("positions are still reported") { REQUIRE(state.position_ticks[3] == 2070); }
}

SCENARIO("the per-cycle calls do not allocate") {
  DynamixelEmulator emulator(emulator_config());
  emulator.start();
  cyton::CytonClient client(client_config(emulator.port()));
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);
  REQUIRE(client.set_torque(true) == CytonStatus::kOk);
  const cyton::JointVector goal{0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  const cyton::JointVector speed{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  cyton::GoalReport report;
  cyton::ArmState state;
  // Warm up once (first use of the port may set up libc state).
  REQUIRE(client.write_goals(goal, speed, report) == CytonStatus::kOk);
  REQUIRE(client.read_state(state) == CytonStatus::kOk);
  CytonStatus wrote = CytonStatus::kNotOpen;
  CytonStatus read = CytonStatus::kNotOpen;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (int cycle = 0; cycle < 20; ++cycle) {
      wrote = client.write_goals(goal, speed, report);
      read = client.read_state(state);
    }
  });
  REQUIRE(wrote == CytonStatus::kOk);
  REQUIRE(read == CytonStatus::kOk);
  REQUIRE(allocations == 0);
}

SCENARIO("a closed emulator gives a clear error naming the port") {
  auto emulator = std::make_unique<DynamixelEmulator>(emulator_config());
  emulator->start();
  const std::string port = emulator->port();
  cyton::CytonConfig config = client_config(port);
  config.reply_timeout_ms = 50;
  cyton::CytonClient client(config);
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);
  std::uint8_t error = 0xFF;
  REQUIRE(client.ping(0, error) == CytonStatus::kOk);
  REQUIRE(error == 0);

  emulator.reset();
  cyton::ArmState state;
  const CytonStatus status = client.read_state(state);
  THEN("the call fails, and the message names the port") {
    INFO(client.last_error());
    // Writing to a pseudo-terminal whose master is closed fails at once (EIO).
    REQUIRE(status == CytonStatus::kPortError);
    REQUIRE(std::string(client.last_error()).find(port) != std::string::npos);
  }
  AND_THEN("a client opening a port that is gone is told which one") {
    cyton::CytonClient late(config);
    REQUIRE(late.open() == CytonStatus::kPortError);
    INFO(late.last_error());
    REQUIRE(std::string(late.last_error()).find(port) != std::string::npos);
  }
}

SCENARIO("the emulator can be stepped by its caller's clock instead of a thread") {
  DynamixelEmulator emulator(emulator_config());
  fidseek::drivers::SerialPort link;
  REQUIRE(link.open(emulator.port().c_str(), 1000000));
  std::uint8_t reply[64];
  auto exchange = [&](const std::vector<std::uint8_t>& request, double now_s) {
    REQUIRE(link.write_all(request.data(), request.size(), 100));
    emulator.poll(now_s, 200);
    const long got = link.read_some(reply, sizeof reply, 200);
    return std::vector<std::uint8_t>(reply, reply + (got > 0 ? got : 0));
  };
  WHEN("id 1 is pinged with the reference bytes") {
    THEN("the reference reply comes back") {
      REQUIRE(exchange({0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}, 0.0) ==
              std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC});
    }
  }
  WHEN("id 0 gets torque on, moving speed 84 and a goal 1000 ticks away, then 1 s passes") {
    // Torque enable: ~(0 + 4 + 3 + 24 + 1) = ~0x20 = 0xDF
    // Each status: FF FF 00 02 00 FD, no error.
    const std::vector<std::uint8_t> ok{0xFF, 0xFF, 0x00, 0x02, 0x00, 0xFD};
    REQUIRE(exchange({0xFF, 0xFF, 0x00, 0x04, 0x03, 0x18, 0x01, 0xDF}, 0.0) == ok);
    // Goal 3037 = 0x0BDD, speed 84 = 0x0054 at address 30:
    // ~(0 + 7 + 3 + 0x1E + 0xDD + 0x0B + 0x54 + 0x00) = ~0x164 -> 0x9B
    REQUIRE(exchange({0xFF, 0xFF, 0x00, 0x07, 0x03, 0x1E, 0xDD, 0x0B, 0x54, 0x00, 0x9B}, 0.0) ==
            ok);
    emulator.poll(1.0, 0);
    THEN("it moved 84 x 0.114 rpm x 4096 / 60 = 653.72 ticks, no more") {
      double position = 0.0;
      REQUIRE(emulator.with_servo(0, [&](MxServo& servo) { position = servo.position_ticks(); }));
      REQUIRE(position == Approx(2037.0 + 653.7216).epsilon(1e-9));
    }
  }
}

SCENARIO("a stream handed to the client carries its packets instead of its own serial port") {
  GIVEN("a client given a scripted stream for a device that does not exist") {
    ScriptedStream stream;
    // reference/cyton-dynamixel.md: ping id 1 is FF FF 01 02 01 FB, its reply FF FF 01 02 00 FC.
    stream.reply = {0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC};
    cyton::CytonClient client(client_config("/nonexistent/fidseek-injected"), stream);
    REQUIRE(client.open() == CytonStatus::kOk);
    std::uint8_t error = 0xFF;
    WHEN("id 1 is pinged") {
      const CytonStatus status = client.ping(1, error);
      THEN("the reference request went to the stream and its reference reply was taken") {
        INFO(client.last_error());
        REQUIRE(status == CytonStatus::kOk);
        REQUIRE(error == 0);
        REQUIRE(stream.written == std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB});
      }
    }
    WHEN("the stream refuses every write") {
      stream.fail_writes = true;
      const CytonStatus status = client.ping(1, error);
      THEN("the ping is a port error that carries the stream's own message") {
        REQUIRE(status == CytonStatus::kPortError);
        const std::string message = client.last_error();
        REQUIRE(message.find("cannot send") != std::string::npos);
        REQUIRE(message.find("fake: write refused") != std::string::npos);
        REQUIRE(error == 0xFF);
      }
    }
  }
}

SCENARIO("the client speaks protocol 2.0 to MX(2.0) servos when configured to") {
  DynamixelEmulatorConfig bus = emulator_config();
  bus.protocol = 2;
  DynamixelEmulator emulator(bus);
  emulator.start();
  cyton::CytonConfig config = client_config(emulator.port());
  config.protocol = 2;
  for (std::size_t j = 0; j < 7; ++j) {
    config.expected_models[j] = model::kMx64;  // the 1.0 number: MX-64(2.0) reports 311
  }
  cyton::CytonClient client(config);
  REQUIRE(open_or_explain(client) == CytonStatus::kOk);
  cyton::ScanResult scan;
  REQUIRE(client.initialise(scan) == CytonStatus::kOk);
  THEN("the scan reads the MX(2.0) models (311, gripper 30) and firmware (address 6: 45)") {
    REQUIRE(scan.found.size() == 8);
    for (std::uint8_t id = 0; id < 8; ++id) {
      REQUIRE(scan.find(id)->model == (id < 7 ? 311 : 30));
      REQUIRE(scan.find(id)->firmware == 45);
    }
  }
  THEN("Return Delay (2.0 address 9) reached every servo: the 1.0 register behind it is 0") {
    for (std::uint8_t id = 0; id < 8; ++id) {
      std::uint16_t delay = 1;
      REQUIRE(emulator.with_servo(
          id, [&](MxServo& servo) { delay = servo.register8(addr::kReturnDelayTime); }));
      REQUIRE(delay == 0);
    }
  }
  WHEN("torque is on and goals go out at 1 rad/s") {
    REQUIRE(client.set_torque(true) == CytonStatus::kOk);
    const cyton::JointVector goal{0.3, -0.4, 0.5, -0.6, 0.2, -0.1, 0.45};
    const cyton::JointVector speed{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
    cyton::GoalReport report;
    REQUIRE(client.write_goals(goal, speed, report) == CytonStatus::kOk);
    THEN("Profile Velocity is 1 rad/s = 9.549 rpm / 0.229 = 42 units, and the joints converge") {
      REQUIRE(report.speed_counts[0] == 42);
      REQUIRE_FALSE(report.any_speed_clamped());
      // 42 x 0.229 / 0.114 = 84.4: the servo's 1.0 Moving Speed behind the 2.0 table.
      REQUIRE(eventually([&] { return servo_register(emulator, 6, addr::kMovingSpeed) == 84; }));
      cyton::ArmState state;
      REQUIRE(converges(client, report, state));
      for (std::size_t j = 0; j < 7; ++j) {
        REQUIRE(state.position_rad[j] == Approx(goal[j]).margin(1.5 * kRadiansPerTick));
      }
    }
    THEN("a speed above the servo's Velocity Limit (230 units) is clamped to it and flagged") {
      const cyton::JointVector fast{6.5, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
      REQUIRE(client.write_goals(goal, fast, report) == CytonStatus::kOk);
      REQUIRE(report.speed_counts[0] == 230);
      REQUIRE(report.speed_clamped[0]);
    }
  }
  WHEN("joint 3 overloads") {
    REQUIRE(client.set_torque(true) == CytonStatus::kOk);
    REQUIRE(emulator.inject_fault(3, MxFault::kOverload));
    cyton::ArmState state;
    REQUIRE(client.read_state(state) == CytonStatus::kServoFault);
    THEN("its status carries the alert bit and the message names the joint") {
      REQUIRE(state.error[3] == 0x80);
      REQUIRE(std::string(client.last_error()).find("elbow_pitch (id 3): hardware alert") !=
              std::string::npos);
    }
  }
  WHEN("the firmware starts again while the arm holds (torque on)") {
    REQUIRE(client.set_torque(true) == CytonStatus::kOk);
    cyton::CytonClient again(config);
    REQUIRE(again.open() == CytonStatus::kOk);
    THEN("initialise succeeds: Return Delay is already 0, so no EEPROM write (refused now)") {
      REQUIRE(again.initialise(scan) == CytonStatus::kOk);
    }
  }
  WHEN("MX-28 joints are expected") {
    config.expected_models[0] = model::kMx28;
    cyton::CytonClient strict(config);
    REQUIRE(strict.open() == CytonStatus::kOk);
    THEN("the MX-64(2.0) bus is refused, naming both models") {
      REQUIRE(strict.initialise(scan) == CytonStatus::kModelMismatch);
      const std::string message = strict.last_error();
      REQUIRE(message.find("311 (MX-64(2.0))") != std::string::npos);
      REQUIRE(message.find("expected 29") != std::string::npos);
    }
  }
  WHEN("the per-cycle calls run") {
    REQUIRE(client.set_torque(true) == CytonStatus::kOk);
    const cyton::JointVector goal{0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
    const cyton::JointVector speed{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
    cyton::GoalReport report;
    cyton::ArmState state;
    REQUIRE(client.write_goals(goal, speed, report) == CytonStatus::kOk);
    REQUIRE(client.read_state(state) == CytonStatus::kOk);
    CytonStatus read = CytonStatus::kNotOpen;
    const std::size_t allocations = fidseek::test::count_allocations([&] {
      for (int cycle = 0; cycle < 20; ++cycle) {
        (void)client.write_goals(goal, speed, report);
        read = client.read_state(state);
      }
    });
    THEN("they do not allocate") {
      REQUIRE(read == CytonStatus::kOk);
      REQUIRE(allocations == 0);
    }
  }
}
