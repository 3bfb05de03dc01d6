// CONFIG packet (type 0x20) against a byte string built by hand from the field table of the
// Pioneer 3 Operations Manual (ARCOS chapter, "CONFIGpac configuration SIP";
// reference/pioneer-arcos.md "CONFIG packet"): strings NUL-terminated, integers little-endian.
#include "drivers/pioneer/config_packet.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "tests/drivers/pioneer/codec_test_support.hpp"

using fidseek::test::Bytes;
using fidseek::test::packet_of;
using fidseek::test::reference_frame;
using fidseek::test::to_bytes;
namespace arcos = fidseek::drivers::arcos;

namespace {

// Appends in the manual's notation, independently of the codec.
void str(Bytes& b, const std::string& s) {
  b.insert(b.end(), s.begin(), s.end());
  b.push_back(0x00);
}
void byte(Bytes& b, unsigned v) { b.push_back(static_cast<std::uint8_t>(v)); }
void word(Bytes& b, unsigned v) {  // "int": low byte first
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}

// A P3-DX as the emulator describes itself, field by field in the table's order.
Bytes p3dx_config_body() {
  Bytes b = {0x20};
  str(b, "Pioneer");      // Type
  str(b, "p3dx-sh");      // Subtype
  str(b, "SIM-0001");     // SerNum
  byte(b, 0);             // 4Mots: a DX has two motors
  word(b, 100);           // RotVelTop deg/s
  word(b, 1000);          // TransVelTop mm/s
  word(b, 300);           // RotAccTop deg/s^2
  word(b, 1000);          // TransAccTop mm/s^2
  word(b, 1000);          // PwmMax
  str(b, "fidseek");      // Name
  byte(b, 100);           // SipCycle ms
  byte(b, 0);             // HostBaud 9600
  byte(b, 0);             // Aux1Baud
  word(b, 0);             // Gripper
  word(b, 1);             // FrontSonar
  byte(b, 1);             // RearSonar
  word(b, 110);           // LowBattery 11.0 V
  word(b, 16570);         // RevCount
  word(b, 2000);          // Watchdog ms
  byte(b, 0);             // P2MPacs
  word(b, 400);           // StallVal
  word(b, 100);           // StallCount
  word(b, 300);           // JoyVel
  word(b, 50);            // JoyRVel
  word(b, 100);           // RotVelMax (SETRV)
  word(b, 750);           // TransVelMax (SETV)
  word(b, 100);           // RotAcc
  word(b, 100);           // RotDecel
  word(b, 40);            // RotKP
  word(b, 20);            // RotKV
  word(b, 0);             // RotKI
  word(b, 300);           // TransAcc (SETA +)
  word(b, 300);           // TransDecel (SETA -)
  word(b, 40);            // TransKP
  word(b, 30);            // TransKV
  word(b, 0);             // TransKI
  byte(b, 5);             // FrontBumps
  byte(b, 5);             // RearBumps
  byte(b, 0);             // Charger
  byte(b, 40);            // SonarCycle ms
  byte(b, 2);             // ResetBaud
  byte(b, 0);             // GyroType
  word(b, 0);             // DriftFactor
  byte(b, 0);             // Aux2Baud
  byte(b, 0);             // Aux3Baud
  word(b, 128);           // TicksMM
  word(b, 105);           // ShutdownVoltage
  str(b, "fidseek-sim");  // FirmwareVersion
  return b;
}

arcos::ControllerConfig p3dx_config() {
  arcos::ControllerConfig c;
  arcos::set_config_string(c.type, "Pioneer");
  arcos::set_config_string(c.subtype, "p3dx-sh");
  arcos::set_config_string(c.serial_number, "SIM-0001");
  c.rot_vel_top = 100;
  c.trans_vel_top = 1000;
  c.rot_accel_top = 300;
  c.trans_accel_top = 1000;
  c.pwm_max = 1000;
  arcos::set_config_string(c.name, "fidseek");
  c.sip_cycle_ms = 100;
  c.front_sonar = 1;
  c.rear_sonar = 1;
  c.low_battery = 110;
  c.rev_count = 16570;
  c.watchdog_ms = 2000;
  c.stall_val = 400;
  c.stall_count = 100;
  c.joy_vel = 300;
  c.joy_rot_vel = 50;
  c.rot_vel_max = 100;
  c.trans_vel_max = 750;
  c.rot_accel = 100;
  c.rot_decel = 100;
  c.rot_kp = 40;
  c.rot_kv = 20;
  c.trans_accel = 300;
  c.trans_decel = 300;
  c.trans_kp = 40;
  c.trans_kv = 30;
  c.front_bumps = 5;
  c.rear_bumps = 5;
  c.sonar_cycle_ms = 40;
  c.reset_baud = 2;
  c.ticks_mm = 128;
  c.shutdown_voltage = 105;
  arcos::set_config_string(c.firmware_version, "fidseek-sim");
  return c;
}

}  // namespace

SCENARIO("the controller's CONFIG packet is the manual's field table, byte for byte") {
  arcos::Frame frame;
  REQUIRE(arcos::encode_config_packet(p3dx_config(), frame) == arcos::EncodeStatus::kOk);
  const Bytes expected = reference_frame(p3dx_config_body());
  CHECK(to_bytes(frame) == expected);
  // 1 type byte + 5 strings of 8+8+9+8+12 bytes + 14 bytes + 29 ints = 1 + 45 + 14 + 58.
  CHECK(p3dx_config_body().size() == 118);
}

SCENARIO("a host reads the limits and identity from a CONFIG packet") {
  arcos::ControllerConfig c;
  GIVEN("the full packet") {
    REQUIRE(arcos::decode_config_packet(packet_of(p3dx_config_body()), c) ==
            arcos::ConfigDecodeStatus::kOk);
    CHECK(std::string(c.type.data()) == "Pioneer");
    CHECK(std::string(c.subtype.data()) == "p3dx-sh");
    CHECK(std::string(c.serial_number.data()) == "SIM-0001");
    CHECK(std::string(c.name.data()) == "fidseek");
    CHECK(c.trans_vel_top == 1000);
    CHECK(c.rot_vel_top == 100);
    CHECK(c.trans_vel_max == 750);
    CHECK(c.rot_vel_max == 100);
    CHECK(c.trans_accel == 300);
    CHECK(c.trans_decel == 300);
    CHECK(c.watchdog_ms == 2000);
    CHECK(c.ticks_mm == 128);
    CHECK(std::string(c.firmware_version.data()) == "fidseek-sim");
    CHECK(c.fields == arcos::kConfigFieldCount);
    CHECK(c.unparsed_trailing_bytes == 0);
  }
  GIVEN("older firmware that stops after TransKI") {
    Bytes b = p3dx_config_body();
    // Drop FrontBumps .. FirmwareVersion: 6 bytes + DriftFactor 2 + 2 bytes + 2 ints + 12.
    b.resize(b.size() - (6 + 2 + 2 + 4 + 12));
    REQUIRE(arcos::decode_config_packet(packet_of(b), c) == arcos::ConfigDecodeStatus::kOk);
    CHECK(c.fields == 36);
    CHECK(c.trans_ki == 0);
    CHECK(c.trans_vel_max == 750);
    CHECK(c.front_bumps == 0);
  }
  GIVEN("a packet that ends inside an int") {
    Bytes b = p3dx_config_body();
    b.resize(b.size() - (6 + 2 + 2 + 4 + 12) - 1);  // half of TransKI
    REQUIRE(arcos::decode_config_packet(packet_of(b), c) == arcos::ConfigDecodeStatus::kOk);
    CHECK(c.fields == 35);
    CHECK(c.unparsed_trailing_bytes == 1);
  }
  GIVEN("newer firmware with fields after FirmwareVersion") {
    Bytes b = p3dx_config_body();
    word(b, 0x1234);  // GyroCW
    REQUIRE(arcos::decode_config_packet(packet_of(b), c) == arcos::ConfigDecodeStatus::kOk);
    CHECK(c.fields == arcos::kConfigFieldCount);
    CHECK(c.unparsed_trailing_bytes == 2);
  }
  GIVEN("only type and subtype") {
    Bytes b = {0x20};
    str(b, "Pioneer");
    str(b, "p3dx");
    CHECK(arcos::decode_config_packet(packet_of(b), c) == arcos::ConfigDecodeStatus::kTruncated);
  }
  GIVEN("a serial number longer than the field holds") {
    Bytes b = {0x20};
    str(b, "Pioneer");
    str(b, "p3dx-sh");
    str(b, std::string(40, 'S'));
    CHECK(arcos::decode_config_packet(packet_of(b), c) ==
          arcos::ConfigDecodeStatus::kStringTooLong);
  }
  GIVEN("a SIP") {
    CHECK(arcos::decode_config_packet(packet_of({0x32, 0x00}), c) ==
          arcos::ConfigDecodeStatus::kNotAConfigPacket);
  }
}
