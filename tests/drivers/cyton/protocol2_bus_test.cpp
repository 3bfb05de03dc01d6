// The protocol 2.0 bus over MX servos seen through the MX(2.0) control table, driven directly
// (no pseudo-terminal, no clock). Requests and replies are written out by hand: addresses from
// the e-manual's MX-28(2.0) control table, CRCs from the e-manual's table-driven algorithm
// (dynamixel2_frames.hpp, not the codec), and three frames as literal bytes: the reference ping
// (CRC 19 4E), the e-manual's FACTORY_RESET example (id 1, parameter 0x01: CRC A1 E6) and the
// replies below, whose CRCs were computed with a separate script.

#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "simulation/emulators/dynamixel/mx_servo.hpp"
#include "simulation/emulators/dynamixel/protocol2_bus.hpp"
#include "tests/drivers/cyton/dynamixel2_frames.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::sim::dynamixel::MxFault;
using fidseek::sim::dynamixel::MxServo;
using fidseek::sim::dynamixel::MxServoConfig;
using fidseek::sim::dynamixel::Protocol2Bus;
using fidseek::test::frame2;
using fidseek::test::status2;
using Bytes = std::vector<std::uint8_t>;

namespace {

// MX(2.0) addresses, written out from the e-manual table rather than taken from the code.
constexpr std::uint8_t kReturnDelay = 9;
constexpr std::uint8_t kTorqueEnable = 64;
constexpr std::uint8_t kRegistered = 69;
constexpr std::uint8_t kHardwareError = 70;
constexpr std::uint8_t kProfileVelocity = 112;
constexpr std::uint8_t kGoalPosition = 116;
constexpr std::uint8_t kPresentPosition = 132;

constexpr std::uint8_t kPing = 0x01, kRead = 0x02, kWrite = 0x03, kRegWrite = 0x04, kAction = 0x05,
                       kFactoryReset = 0x06, kReboot = 0x08, kSyncRead = 0x82, kSyncWrite = 0x83,
                       kBulkRead = 0x92;

Bytes u32(std::uint32_t v) {
  return {static_cast<std::uint8_t>(v & 0xFF), static_cast<std::uint8_t>((v >> 8) & 0xFF),
          static_cast<std::uint8_t>((v >> 16) & 0xFF), static_cast<std::uint8_t>(v >> 24)};
}
Bytes cat(Bytes a, const Bytes& b) {
  for (const std::uint8_t byte : b) {
    a.push_back(byte);
  }
  return a;
}
// READ / WRITE parameters: address u16 then length u16 or data.
Bytes read_params(std::uint16_t address, std::uint16_t length) {
  return {static_cast<std::uint8_t>(address & 0xFF), static_cast<std::uint8_t>(address >> 8),
          static_cast<std::uint8_t>(length & 0xFF), static_cast<std::uint8_t>(length >> 8)};
}
Bytes write_params(std::uint16_t address, const Bytes& data) {
  return cat({static_cast<std::uint8_t>(address & 0xFF), static_cast<std::uint8_t>(address >> 8)},
             data);
}

struct Bench {
  MxServo servo1{MxServoConfig{1, 29, 2048, 0.0}};   // MX-28
  MxServo servo2{MxServoConfig{2, 310, 1000, 0.0}};  // MX-64
  Protocol2Bus bus;
  Protocol2Bus::ReplyBytes replies;

  Bench() {
    REQUIRE(bus.attach(servo1));
    REQUIRE(bus.attach(servo2));
  }
  Bytes send(const Bytes& request) {
    replies.clear();
    bus.receive(request.data(), request.size(), replies);
    return Bytes(replies.begin(), replies.end());
  }
  Bytes write(std::uint8_t id, std::uint16_t address, const Bytes& data) {
    return send(frame2(id, kWrite, write_params(address, data)));
  }
  void advance(double dt) {
    servo1.advance(dt);
    servo2.advance(dt);
  }
};

}  // namespace

SCENARIO("an MX(2.0) servo answers PING and READ as the e-manual describes") {
  Bench bench;
  WHEN("id 1 gets the reference ping FF FF FD 00 01 03 00 01 19 4E") {
    const Bytes reply =
        bench.send(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E});
    THEN("it reports model 30 (MX-28(2.0)) and firmware 45") {
      REQUIRE(reply == Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x55, 0x00, 0x1E, 0x00, 0x2D,
                             0xBF, 0x44});
    }
  }
  WHEN("the broadcast id is pinged") {
    const Bytes reply = bench.send(frame2(0xFE, kPing, {}));
    THEN("every servo answers, in id order: MX-64(2.0) is model 311 = 0x0137") {
      REQUIRE(reply == cat(status2(1, 0, {0x1E, 0x00, 45}), status2(2, 0, {0x37, 0x01, 45})));
    }
  }
  WHEN(
      "Present Position (132, 4 bytes) of id 1 is read with FF FF FD 00 01 07 00 02 84 00 04 00 "
      "1D 15") {
    const Bytes reply = bench.send(
        Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00, 0x04, 0x00, 0x1D, 0x15});
    THEN("it answers 2048 = 00 08 00 00") {
      REQUIRE(reply == Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55, 0x00, 0x00, 0x08, 0x00,
                             0x00, 0x1C, 0x38});
    }
  }
  WHEN("the model number (0, 2 bytes) of id 2 is read") {
    THEN("it is 311") {
      REQUIRE(bench.send(frame2(2, kRead, read_params(0, 2))) == status2(2, 0, {0x37, 0x01}));
    }
  }
  WHEN("a read runs past the end of the table (146 is the last address)") {
    THEN("access error (7)") {
      REQUIRE(bench.send(frame2(1, kRead, read_params(146, 2))) == status2(1, 7));
    }
  }
  WHEN("a frame's CRC is wrong") {
    Bytes ping = frame2(1, kPing, {});
    ping.back() ^= 0x01;
    THEN("nobody answers and it is counted") {
      REQUIRE(bench.send(ping).empty());
      REQUIRE(bench.bus.statistics().bad_checksums == 1);
    }
  }
}

SCENARIO("WRITE follows the MX(2.0) control table's ranges and access rules") {
  Bench bench;
  GIVEN("torque on and a goal of 3000 at 116 for id 1") {
    REQUIRE(bench.write(1, kTorqueEnable, {1}) == status2(1, 0));
    REQUIRE(bench.write(1, kGoalPosition, u32(3000)) == status2(1, 0));
    THEN("the servo moves toward it") {
      bench.advance(0.05);
      REQUIRE(bench.servo1.position_ticks() > 2048.0);
      REQUIRE(bench.servo1.register16(30) == 3000);  // the 1.0 Goal Position behind it
    }
    THEN("an EEPROM write (Return Delay, 9) is an access error while the torque is on") {
      REQUIRE(bench.write(1, kReturnDelay, {0}) == status2(1, 7));
    }
  }
  WHEN("one byte of the 4-byte Goal Position is written") {
    THEN("data length error (5), nothing written") {
      REQUIRE(bench.write(1, kGoalPosition, {0x10}) == status2(1, 5));
      REQUIRE(bench.servo1.register16(30) == 2048);
    }
  }
  WHEN("a read-only register (Present Position, 132) is written") {
    THEN("access error (7)") { REQUIRE(bench.write(1, kPresentPosition, u32(5)) == status2(1, 7)); }
  }
  WHEN("Goal Position 4096 is written (position mode: 0..4095)") {
    THEN("data range error (4)") {
      REQUIRE(bench.write(1, kGoalPosition, u32(4096)) == status2(1, 4));
    }
  }
  WHEN("Max Position Limit (48) is 3000 and a goal of 3001 is written") {
    REQUIRE(bench.write(1, 48, u32(3000)) == status2(1, 0));
    THEN("data limit error (6), and the 1.0 CCW limit behind it is 3000") {
      REQUIRE(bench.write(1, kGoalPosition, u32(3001)) == status2(1, 6));
      REQUIRE(bench.servo1.register16(8) == 3000);
    }
  }
  WHEN("Profile Velocity 100 (x 0.229 rpm) is written") {
    REQUIRE(bench.write(1, kProfileVelocity, u32(100)) == status2(1, 0));
    THEN("it reads back as written; the Moving Speed behind it is 100 x 0.229 / 0.114 = 201") {
      REQUIRE(bench.send(frame2(1, kRead, read_params(kProfileVelocity, 4))) ==
              status2(1, 0, u32(100)));
      REQUIRE(bench.servo1.register16(32) == 201);
    }
    THEN("a Profile Velocity above the Velocity Limit (230) is a data limit error") {
      REQUIRE(bench.write(1, kProfileVelocity, u32(231)) == status2(1, 6));
    }
  }
  WHEN("the servo overheats") {
    bench.servo1.inject_fault(MxFault::kOverheating);
    THEN("every status carries the alert bit (0x80), Hardware Error Status (70) has bit 2") {
      REQUIRE(bench.send(frame2(1, kRead, read_params(kHardwareError, 1))) ==
              status2(1, 0x80, {0x04}));
    }
  }
}

SCENARIO("SYNC_WRITE, SYNC_READ and BULK_READ reach several servos in one packet") {
  Bench bench;
  REQUIRE(bench.write(1, kTorqueEnable, {1}) == status2(1, 0));
  REQUIRE(bench.write(2, kTorqueEnable, {1}) == status2(2, 0));
  WHEN("one SYNC_WRITE sets goals 2100 (id 1) and 1100 (id 2)") {
    // address 116, length 4, then [id, 4 bytes] per servo.
    const Bytes params =
        cat(cat(cat(read_params(kGoalPosition, 4), {1}), u32(2100)), cat({2}, u32(1100)));
    THEN("no one answers and both goals are set") {
      REQUIRE(bench.send(frame2(0xFE, kSyncWrite, params)).empty());
      REQUIRE(bench.servo1.register16(30) == 2100);
      REQUIRE(bench.servo2.register16(30) == 1100);
    }
  }
  WHEN("a SYNC_READ asks ids 2 then 1 for Present Position") {
    const Bytes reply =
        bench.send(frame2(0xFE, kSyncRead, cat(read_params(kPresentPosition, 4), {2, 1})));
    THEN("they answer in list order") {
      REQUIRE(reply == cat(status2(2, 0, u32(1000)), status2(1, 0, u32(2048))));
    }
  }
  WHEN("a SYNC_READ lists an absent id before a present one") {
    THEN("the servos after it wait for its status: nobody answers") {
      REQUIRE(bench.send(frame2(0xFE, kSyncRead, cat(read_params(kPresentPosition, 4), {9, 1})))
                  .empty());
    }
  }
  WHEN("a BULK_READ asks id 1 for Torque Enable and id 2 for its model") {
    // [id, address u16, length u16] per servo.
    const Bytes reply = bench.send(
        frame2(0xFE, kBulkRead,
               cat(cat({1}, read_params(kTorqueEnable, 1)), cat({2}, read_params(0, 2)))));
    THEN("each answers its own span, in list order") {
      REQUIRE(reply == cat(status2(1, 0, {1}), status2(2, 0, {0x37, 0x01})));
    }
  }
}

SCENARIO("REG_WRITE then a broadcast ACTION moves two servos together") {
  Bench bench;
  REQUIRE(bench.write(1, kTorqueEnable, {1}) == status2(1, 0));
  REQUIRE(bench.write(2, kTorqueEnable, {1}) == status2(2, 0));
  REQUIRE(bench.send(frame2(1, kRegWrite, write_params(kGoalPosition, u32(2500)))) ==
          status2(1, 0));
  REQUIRE(bench.send(frame2(2, kRegWrite, write_params(kGoalPosition, u32(1500)))) ==
          status2(2, 0));
  THEN("before ACTION neither goal changed and Registered Instruction (69) reads 1") {
    REQUIRE(bench.servo1.register16(30) == 2048);
    REQUIRE(bench.servo2.register16(30) == 1000);
    REQUIRE(bench.send(frame2(1, kRead, read_params(kRegistered, 1))) == status2(1, 0, {1}));
  }
  WHEN("ACTION is broadcast") {
    REQUIRE(bench.send(frame2(0xFE, kAction, {})).empty());
    THEN("both goals apply at once and the registration is gone") {
      REQUIRE(bench.servo1.register16(30) == 2500);
      REQUIRE(bench.servo2.register16(30) == 1500);
      REQUIRE(bench.send(frame2(1, kRead, read_params(kRegistered, 1))) == status2(1, 0, {0}));
    }
    THEN("a second ACTION to id 1 has nothing to apply: instruction error (2)") {
      REQUIRE(bench.send(frame2(1, kAction, {})) == status2(1, 2));
    }
  }
}

SCENARIO("FACTORY_RESET and REBOOT under protocol 2.0") {
  MxServo servo{MxServoConfig{2, 29, 1000, 0.0}};
  Protocol2Bus bus;
  REQUIRE(bus.attach(servo));
  Protocol2Bus::ReplyBytes replies;
  const auto send = [&](const Bytes& request) {
    replies.clear();
    bus.receive(request.data(), request.size(), replies);
    return Bytes(replies.begin(), replies.end());
  };
  REQUIRE(send(frame2(2, kWrite, write_params(kReturnDelay, {0}))) == status2(2, 0));
  REQUIRE(send(frame2(2, kWrite, write_params(kTorqueEnable, {1}))) == status2(2, 0));
  WHEN("id 2 is reset with parameter 0x01 (all but the ID)") {
    REQUIRE(send(frame2(2, kFactoryReset, {0x01})) == status2(2, 0));
    THEN("it keeps id 2; Return Delay is 250 again, the torque off, Baud Rate 1 (57600)") {
      REQUIRE(send(frame2(2, kRead, read_params(7, 3))) == status2(2, 0, {2, 1, 250}));
      REQUIRE(send(frame2(2, kRead, read_params(kTorqueEnable, 1))) == status2(2, 0, {0}));
    }
  }
  WHEN("id 2 is reset with parameter 0xFF (everything)") {
    REQUIRE(send(frame2(2, kFactoryReset, {0xFF})) == status2(2, 0));
    THEN("it answers as id 1 only") {
      REQUIRE(send(frame2(2, kPing, {})).empty());
      REQUIRE(send(frame2(1, kPing, {})) == status2(1, 0, {0x1E, 0x00, 45}));
    }
  }
  WHEN("id 2 is reset with parameter 0x02 (all but ID and baud rate)") {
    REQUIRE(send(frame2(2, kFactoryReset, {0x02})) == status2(2, 0));
    THEN("it keeps id 2 and the Cyton's Baud Rate 3 (1 Mbps)") {
      REQUIRE(send(frame2(2, kRead, read_params(7, 2))) == status2(2, 0, {2, 3}));
    }
  }
  WHEN("the reset is broadcast with 0xFF") {
    REQUIRE(send(frame2(0xFE, kFactoryReset, {0xFF})).empty());
    THEN("it is ignored, as MX firmware from v42 does") {
      REQUIRE(send(frame2(2, kRead, read_params(kReturnDelay, 1))) == status2(2, 0, {0}));
    }
  }
  WHEN("the reset parameter is none of 0xFF, 0x01, 0x02") {
    THEN("data range error (4), nothing reset") {
      REQUIRE(send(frame2(2, kFactoryReset, {0x03})) == status2(2, 4));
      REQUIRE(send(frame2(2, kRead, read_params(kReturnDelay, 1))) == status2(2, 0, {0}));
    }
  }
  WHEN("the overheating servo is rebooted") {
    servo.inject_fault(MxFault::kOverheating);
    REQUIRE(send(frame2(2, kReboot, {})) == status2(2, 0x80));
    THEN("torque is off, the alarm cleared, EEPROM (Return Delay 0) kept") {
      REQUIRE(send(frame2(2, kRead, read_params(kTorqueEnable, 1))) == status2(2, 0, {0}));
      REQUIRE(send(frame2(2, kRead, read_params(kHardwareError, 1))) == status2(2, 0, {0}));
      REQUIRE(send(frame2(2, kRead, read_params(kReturnDelay, 1))) == status2(2, 0, {0}));
    }
  }
}

SCENARIO("the e-manual's FACTORY_RESET example is answered") {
  MxServo servo{MxServoConfig{1, 29, 2048, 0.0}};
  Protocol2Bus bus;
  REQUIRE(bus.attach(servo));
  Protocol2Bus::ReplyBytes replies;
  const Bytes request{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x04, 0x00, 0x06, 0x01, 0xA1, 0xE6};
  bus.receive(request.data(), request.size(), replies);
  REQUIRE(Bytes(replies.begin(), replies.end()) ==
          Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x04, 0x00, 0x55, 0x00, 0xA1, 0x0C});
}

SCENARIO("the protocol 2.0 bus answers a control cycle without allocating") {
  Bench bench;
  const Bytes sync_read = frame2(0xFE, kSyncRead, cat(read_params(kPresentPosition, 4), {1, 2}));
  const Bytes sync_write =
      frame2(0xFE, kSyncWrite,
             cat(cat(cat(read_params(kGoalPosition, 4), {1}), u32(2100)), cat({2}, u32(1100))));
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (int i = 0; i < 20; ++i) {
      bench.replies.clear();
      bench.bus.receive(sync_write.data(), sync_write.size(), bench.replies);
      bench.bus.receive(sync_read.data(), sync_read.size(), bench.replies);
    }
  });
  REQUIRE(allocations == 0);
  REQUIRE(bench.replies.size() == 2 * 15);  // two 4-byte position statuses, 15 bytes each
}
