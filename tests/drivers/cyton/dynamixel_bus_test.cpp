// The emulated bus and MX servo driven directly (no pseudo-terminal, no clock): reference
// replies, broadcast and status-return-level rules, BULK_READ order, register ranges, the motion
// model against its closed form, and faults in the status byte.

#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "drivers/cyton/mx_control_table.hpp"
#include "drivers/cyton/protocol1_codec.hpp"
#include "simulation/emulators/dynamixel/dynamixel_bus.hpp"
#include "simulation/emulators/dynamixel/mx_servo.hpp"
#include "tests/support/allocation_counter.hpp"

namespace p1 = fidseek::drivers::dynamixel::protocol1;
namespace addr = fidseek::drivers::dynamixel::mx::address;
using fidseek::sim::dynamixel::DynamixelBus;
using fidseek::sim::dynamixel::MxFault;
using fidseek::sim::dynamixel::MxServo;
using fidseek::sim::dynamixel::MxServoConfig;
using Bytes = std::vector<std::uint8_t>;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Bench {
  MxServo servo1{MxServoConfig{1, 29, 2048, 0.0}};
  MxServo servo2{MxServoConfig{2, 310, 1000, 0.0}};
  DynamixelBus bus;
  DynamixelBus::ReplyBytes replies;

  Bench() {
    REQUIRE(bus.attach(servo1));
    REQUIRE(bus.attach(servo2));
  }
  Bytes send(const Bytes& request) {
    replies.clear();
    bus.receive(request.data(), request.size(), replies);
    return Bytes(replies.begin(), replies.end());
  }
  Bytes send(const p1::PacketBytes& request) { return send(Bytes(request.begin(), request.end())); }
  Bytes write(std::uint8_t id, std::uint8_t address, Bytes data) {
    p1::PacketBytes packet;
    REQUIRE(p1::encode_write(id, address, data.data(), data.size(), packet) ==
            p1::EncodeResult::kOk);
    return send(packet);
  }
};

}  // namespace

SCENARIO("the emulated bus answers like the reference") {
  Bench bench;
  WHEN("id 1 is pinged with the reference bytes") {
    THEN("it replies FF FF 01 02 00 FC") {
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}) ==
              Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC});
    }
  }
  WHEN("the broadcast id is pinged, or an absent id") {
    p1::PacketBytes ping;
    REQUIRE(p1::encode_ping(0xFE, ping) == p1::EncodeResult::kOk);
    const Bytes broadcast = bench.send(ping);
    REQUIRE(p1::encode_ping(9, ping) == p1::EncodeResult::kOk);
    const Bytes absent = bench.send(ping);
    THEN("nobody answers") {
      REQUIRE(broadcast.empty());
      REQUIRE(absent.empty());
    }
  }
  WHEN("the present position of id 1 (2048 = 0x0800) is read") {
    p1::PacketBytes read;
    REQUIRE(p1::encode_read(1, addr::kPresentPosition, 2, read) == p1::EncodeResult::kOk);
    THEN("the status is FF FF 01 04 00 00 08 F2 (CHK = ~(1 + 4 + 0 + 0 + 8))") {
      REQUIRE(bench.send(read) == Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0x00, 0x08, 0xF2});
    }
  }
  WHEN("the model of id 2 is read") {
    p1::PacketBytes read;
    REQUIRE(p1::encode_read(2, addr::kModelNumber, 2, read) == p1::EncodeResult::kOk);
    THEN("it is MX-64 = 310 = 0x0136, CHK = ~(2 + 4 + 0x36 + 0x01)") {
      REQUIRE(bench.send(read) == Bytes{0xFF, 0xFF, 0x02, 0x04, 0x00, 0x36, 0x01, 0xC2});
    }
  }
  WHEN("a ping to id 1 arrives with a bad checksum") {
    THEN("id 1 answers with the checksum bit: FF FF 01 02 10 EC") {
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFA}) ==
              Bytes{0xFF, 0xFF, 0x01, 0x02, 0x10, 0xEC});
    }
  }
  WHEN("an instruction the MX protocol 1.0 firmware lacks (REBOOT, 0x08) is sent to id 1") {
    THEN("the instruction bit is set: FF FF 01 02 40 BC") {
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x08, 0xF4}) ==
              Bytes{0xFF, 0xFF, 0x01, 0x02, 0x40, 0xBC});
    }
  }
}

SCENARIO("FACTORY_RESET (0x06) reloads the factory defaults, ID 1 included") {
  Bench bench;
  // Return Delay (5) = 0 and CW Angle Limit (6) = 500 on id 2, acknowledged.
  REQUIRE(bench.write(2, addr::kReturnDelayTime, {0}).size() == 6);
  REQUIRE(bench.write(2, addr::kCwAngleLimit, {0xF4, 0x01}).size() == 6);
  WHEN("id 2 gets FF FF 02 02 06 F5 (CHK = ~(02 + 02 + 06))") {
    const Bytes reply = bench.send(Bytes{0xFF, 0xFF, 0x02, 0x02, 0x06, 0xF5});
    THEN("it answers from id 2, FF FF 02 02 00 FB, then is id 1 at the defaults") {
      REQUIRE(reply == Bytes{0xFF, 0xFF, 0x02, 0x02, 0x00, 0xFB});
      REQUIRE(bench.servo2.id() == 1);
      REQUIRE(bench.servo2.register8(addr::kBaudRate) == 34);  // 57600 bps
      REQUIRE(bench.servo2.register8(addr::kReturnDelayTime) == 250);
      REQUIRE(bench.servo2.register16(addr::kCwAngleLimit) == 0);
      REQUIRE(bench.servo2.register16(addr::kModelNumber) == 310);  // still an MX-64
      REQUIRE_FALSE(bench.servo2.torque_enabled());
      REQUIRE(bench.servo2.register16(addr::kGoalPosition) == 1000);  // where it stands
    }
  }
  WHEN("the reset is broadcast, FF FF FE 02 06 F9") {
    THEN("nobody answers and both servos are id 1") {
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0xFE, 0x02, 0x06, 0xF9}).empty());
      REQUIRE(bench.servo1.id() == 1);
      REQUIRE(bench.servo2.id() == 1);
      REQUIRE(bench.servo2.register8(addr::kReturnDelayTime) == 250);
    }
  }
  WHEN("a reset carries a parameter (protocol 1.0 takes none)") {
    THEN("the instruction bit is set and nothing is reset") {
      // ~(02 + 03 + 06 + 01) = ~0C = F3; status ~(02 + 02 + 40) = ~44 = BB.
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x02, 0x03, 0x06, 0x01, 0xF3}) ==
              Bytes{0xFF, 0xFF, 0x02, 0x02, 0x40, 0xBB});
      REQUIRE(bench.servo2.id() == 2);
    }
  }
}

SCENARIO("REG_WRITE stores a goal and ACTION moves two servos together") {
  Bench bench;
  // Goal Position (30) = 2048 = 00 08 registered on id 1 and id 2; checksums by hand:
  // ~(01 + 05 + 04 + 1E + 00 + 08) = ~30 = CF, ~(02 + 05 + 04 + 1E + 00 + 08) = ~31 = CE.
  const Bytes reg1{0xFF, 0xFF, 0x01, 0x05, 0x04, 0x1E, 0x00, 0x08, 0xCF};
  const Bytes reg2{0xFF, 0xFF, 0x02, 0x05, 0x04, 0x1E, 0x00, 0x08, 0xCE};
  const Bytes read_goal1{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x1E, 0x02, 0xD8};  // ~(1+4+2+1E+2)=D8
  const Bytes read_goal2{0xFF, 0xFF, 0x02, 0x04, 0x02, 0x1E, 0x02, 0xD7};
  // Goals before: id 1 starts at 2048 (its present position), id 2 at 1000 = E8 03.
  REQUIRE(bench.write(1, addr::kGoalPosition, {0xD0, 0x07}).size() == 6);  // 2000, acknowledged
  WHEN("both REG_WRITEs arrive") {
    THEN("each is acknowledged (FF FF id 02 00 ck) and neither goal has changed yet") {
      CHECK(bench.send(reg1) == Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC});
      CHECK(bench.send(reg2) == Bytes{0xFF, 0xFF, 0x02, 0x02, 0x00, 0xFB});
      // ~(1 + 4 + 0 + D0 + 07) = ~DC = 23; ~(2 + 4 + 0 + E8 + 03) = ~F1 = 0E.
      CHECK(bench.send(read_goal1) == Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0xD0, 0x07, 0x23});
      CHECK(bench.send(read_goal2) == Bytes{0xFF, 0xFF, 0x02, 0x04, 0x00, 0xE8, 0x03, 0x0E});
      AND_WHEN("ACTION is broadcast (FF FF FE 02 05 FA)") {
        CHECK(bench.send(Bytes{0xFF, 0xFF, 0xFE, 0x02, 0x05, 0xFA}).empty());
        THEN("both goals are 2048 at once; ~(1+4+0+00+08) = F2, ~(2+4+0+00+08) = F1") {
          CHECK(bench.send(read_goal1) == Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0x00, 0x08, 0xF2});
          CHECK(bench.send(read_goal2) == Bytes{0xFF, 0xFF, 0x02, 0x04, 0x00, 0x00, 0x08, 0xF1});
        }
        AND_WHEN("ACTION comes again") {
          REQUIRE(bench.write(1, addr::kGoalPosition, {0xD0, 0x07}).size() == 6);
          CHECK(bench.send(Bytes{0xFF, 0xFF, 0xFE, 0x02, 0x05, 0xFA}).empty());
          THEN("nothing is stored any more: the goal written since stays") {
            CHECK(bench.send(read_goal1) == Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0xD0, 0x07, 0x23});
          }
        }
      }
    }
  }
  WHEN("ACTION is addressed to id 1 only") {
    static_cast<void>(bench.send(reg1));
    static_cast<void>(bench.send(reg2));
    THEN("id 1 acknowledges and moves its goal; id 2 keeps its stored write") {
      CHECK(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x05, 0xF7}) ==
            Bytes{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC});
      CHECK(bench.send(read_goal1) == Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0x00, 0x08, 0xF2});
      CHECK(bench.send(read_goal2) == Bytes{0xFF, 0xFF, 0x02, 0x04, 0x00, 0xE8, 0x03, 0x0E});
    }
  }
}

SCENARIO("status return level decides who answers") {
  Bench bench;
  GIVEN("id 1 at level 1 (ping and read only)") {
    (void)bench.write(1, addr::kStatusReturnLevel, {1});
    REQUIRE(bench.servo1.status_return_level() == 1);
    THEN("a write is silent but still applied, a read answered") {
      REQUIRE(bench.write(1, addr::kLed, {1}).empty());
      REQUIRE(bench.servo1.register8(addr::kLed) == 1);
      p1::PacketBytes read;
      REQUIRE(p1::encode_read(1, addr::kLed, 1, read) == p1::EncodeResult::kOk);
      REQUIRE(bench.send(read).size() == 7);
    }
  }
  GIVEN("id 1 at level 0") {
    (void)bench.write(1, addr::kStatusReturnLevel, {0});
    THEN("only a ping is answered") {
      p1::PacketBytes read;
      REQUIRE(p1::encode_read(1, addr::kLed, 1, read) == p1::EncodeResult::kOk);
      REQUIRE(bench.send(read).empty());
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}).size() == 6);
    }
  }
}

SCENARIO("SYNC_WRITE and BULK_READ on the emulated bus") {
  Bench bench;
  WHEN("a SYNC_WRITE sets goal and speed of ids 1 and 2") {
    const std::uint8_t ids[] = {1, 2};
    const std::uint8_t data[] = {0x00, 0x09, 0x54, 0x00, 0xE8, 0x03, 0x20, 0x00};
    p1::PacketBytes packet;
    REQUIRE(p1::encode_sync_write(addr::kGoalPosition, 4, ids, data, 2, packet) ==
            p1::EncodeResult::kOk);
    const Bytes replies = bench.send(packet);
    THEN("no one answers and both tables hold their own values") {
      REQUIRE(replies.empty());
      REQUIRE(bench.servo1.register16(addr::kGoalPosition) == 0x0900);
      REQUIRE(bench.servo1.register16(addr::kMovingSpeed) == 84);
      REQUIRE(bench.servo2.register16(addr::kGoalPosition) == 1000);
      REQUIRE(bench.servo2.register16(addr::kMovingSpeed) == 32);
    }
  }
  WHEN("a BULK_READ lists id 2 then id 1") {
    const p1::BulkReadItem items[] = {{2, addr::kPresentPosition, 2}, {1, addr::kModelNumber, 2}};
    p1::PacketBytes packet;
    REQUIRE(p1::encode_bulk_read(items, 2, packet) == p1::EncodeResult::kOk);
    THEN("id 2 answers first (1000 = 0x03E8), then id 1 (model 29 = 0x1D)") {
      // CHK id 2: ~(2 + 4 + 0xE8 + 0x03) = ~0xF1 = 0x0E; id 1: ~(1 + 4 + 0x1D) = ~0x22 = 0xDD.
      REQUIRE(bench.send(packet) == Bytes{0xFF, 0xFF, 0x02, 0x04, 0x00, 0xE8, 0x03, 0x0E, 0xFF,
                                          0xFF, 0x01, 0x04, 0x00, 0x1D, 0x00, 0xDD});
    }
  }
  WHEN("a BULK_READ lists id 1, an absent id 5, then id 2") {
    const p1::BulkReadItem items[] = {{1, 36, 2}, {5, 36, 2}, {2, 36, 2}};
    p1::PacketBytes packet;
    REQUIRE(p1::encode_bulk_read(items, 3, packet) == p1::EncodeResult::kOk);
    THEN("only id 1 answers: id 2 waits for id 5 forever") {
      const Bytes replies = bench.send(packet);
      REQUIRE(replies.size() == 8);
      REQUIRE(replies[2] == 1);
    }
  }
}

SCENARIO("register ranges and limits") {
  Bench bench;
  THEN("a goal of 5000 is a range error (bit 3) and not applied") {
    // 5000 = 0x1388; CHK of the reply ~(1 + 2 + 8) = 0xF4
    REQUIRE(bench.write(1, addr::kGoalPosition, {0x88, 0x13}) ==
            Bytes{0xFF, 0xFF, 0x01, 0x02, 0x08, 0xF4});
    REQUIRE(bench.servo1.register16(addr::kGoalPosition) == 2048);
  }
  THEN("writing the present position (read only) is a range error") {
    REQUIRE(bench.write(1, addr::kPresentPosition, {0, 0})[4] == 0x08);
  }
  THEN("a goal beyond the CCW limit is an angle limit error (bit 1)") {
    REQUIRE(bench.write(1, addr::kCcwAngleLimit, {0xB8, 0x0B})[4] == 0x00);  // 3000
    REQUIRE(bench.write(1, addr::kGoalPosition, {0xAC, 0x0D})[4] == 0x02);   // 3500
    REQUIRE(bench.servo1.register16(addr::kGoalPosition) == 2048);
  }
}

SCENARIO("the servo moves toward its goal at its moving speed") {
  Bench bench;
  (void)bench.write(1, addr::kTorqueEnable, {1});
  (void)bench.write(1, addr::kMovingSpeed, {84, 0});
  (void)bench.write(1, addr::kGoalPosition, {0x00, 0x0A});  // 2560
  WHEN("0.1 s passes") {
    bench.servo1.advance(0.1);
    THEN("it moved 84 x 0.114 rpm = 9.576 rpm x 4096 / 60 x 0.1 s = 65.372 ticks") {
      REQUIRE(bench.servo1.position_ticks() == Approx(2048.0 + 65.37216).epsilon(1e-9));
      REQUIRE(bench.servo1.register16(addr::kPresentPosition) == 2048 + 65);
      // 9.576 rpm / 0.11 rpm per count = 87.05: present speed 87, CCW
      REQUIRE(bench.servo1.register16(addr::kPresentSpeed) == 87);
      REQUIRE(bench.servo1.register8(addr::kMoving) == 1);
    }
    AND_WHEN("long enough passes") {
      for (int i = 0; i < 20; ++i) {
        bench.servo1.advance(0.1);
      }
      THEN("it stops exactly on the goal") {
        REQUIRE(bench.servo1.register16(addr::kPresentPosition) == 2560);
        REQUIRE(bench.servo1.register16(addr::kPresentSpeed) == 0);
        REQUIRE(bench.servo1.register8(addr::kMoving) == 0);
      }
    }
  }
  WHEN("moving speed is 0 (no limit)") {
    (void)bench.write(1, addr::kMovingSpeed, {0, 0});
    bench.servo1.advance(0.01);
    THEN("it runs at the MX-28 no-load speed, 5.8 rad/s") {
      REQUIRE(bench.servo1.position_ticks() ==
              Approx(2048.0 + 5.8 * 4096 / (2 * kPi) * 0.01).epsilon(1e-9));
    }
  }
}

SCENARIO("injected faults reach the status byte and shut torque off like a real MX") {
  Bench bench;
  (void)bench.write(1, addr::kTorqueEnable, {1});
  (void)bench.write(1, addr::kGoalPosition, {0x00, 0x0A});
  GIVEN("an overload on id 1") {
    bench.servo1.inject_fault(MxFault::kOverload);
    THEN("its ping reply carries bit 5 (FF FF 01 02 20 DC) and torque is off") {
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}) ==
              Bytes{0xFF, 0xFF, 0x01, 0x02, 0x20, 0xDC});
      REQUIRE_FALSE(bench.servo1.torque_enabled());
      bench.servo1.advance(0.5);
      REQUIRE(bench.servo1.position_ticks() == 2048.0);
    }
    THEN("torque cannot be turned back on until the fault is cleared") {
      (void)bench.write(1, addr::kTorqueEnable, {1});
      REQUIRE_FALSE(bench.servo1.torque_enabled());
      bench.servo1.clear_faults();
      (void)bench.write(1, addr::kTorqueEnable, {1});
      REQUIRE(bench.servo1.torque_enabled());
    }
  }
  GIVEN("an input voltage fault, which is not in the default Alarm Shutdown (36)") {
    bench.servo1.inject_fault(MxFault::kInputVoltage);
    THEN("bit 0 is reported but torque stays on") {
      REQUIRE(bench.send(Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB})[4] == 0x01);
      REQUIRE(bench.servo1.torque_enabled());
    }
  }
}

SCENARIO("serving the bus does not allocate") {
  Bench bench;
  const Bytes ping{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB};
  const p1::BulkReadItem items[] = {{1, 36, 6}, {2, 36, 6}};
  p1::PacketBytes bulk;
  REQUIRE(p1::encode_bulk_read(items, 2, bulk) == p1::EncodeResult::kOk);
  std::size_t reply_bytes = 0;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    bench.replies.clear();
    bench.bus.receive(ping.data(), ping.size(), bench.replies);
    bench.bus.receive(bulk.data(), bulk.size(), bench.replies);
    bench.servo1.advance(0.01);
    reply_bytes = bench.replies.size();
  });
  REQUIRE(reply_bytes == 6 + 2 * 12);
  REQUIRE(allocations == 0);
}
