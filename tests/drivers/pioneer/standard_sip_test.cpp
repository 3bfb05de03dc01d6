#include "drivers/pioneer/standard_sip.hpp"

#include <catch2/catch.hpp>

#include "drivers/pioneer/arcos_decoder.hpp"
#include "drivers/pioneer/base_odometry.hpp"
#include "tests/drivers/pioneer/codec_test_support.hpp"

using Catch::Matchers::WithinAbs;
using fidseek::test::Bytes;
using fidseek::test::packet_of;
namespace arcos = fidseek::drivers::arcos;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A moving SIP laid out byte by byte after the table in pioneer-arcos.md ("Standard SIP").
Bytes hand_built_sip_without_options() {
  return {
      0x33,                          // TYPE: moving
      0x34, 0x12,                    // XPOS 0x1234 = 4660 units
      0xF0, 0x7F,                    // YPOS 0x7FF0: -16 units as a first 15-bit sample
      0x00, 0x04,                    // THPOS 1024 units = pi/2
      0x64, 0x00,                    // L VEL 100 mm/s
      0xCE, 0xFF,                    // R VEL -50 mm/s
      0x7D,                          // BATTERY 125 = 12.5 V
      0x01, 0x01,                    // STALL/BUMP: left (b0) and right (b8) stalled
      0x00, 0x02,                    // CONTROL 512
      0x21, 0x00,                    // FLAGS: b0 motors on, b5 e-stop
      0x2D,                          // COMPASS 45 (x 2 deg)
      0x02,                          // SONAR count
      0x03, 0xF4, 0x01,              // sonar 3: 500 mm
      0x07, 0x88, 0x13,              // sonar 7: 5000 mm
      0x11, 0x22, 0x33, 0x44, 0x55,  // GRIP, ANPORT, ANALOG, DIGIN, DIGOUT
  };
}

Bytes with_options(Bytes b) {
  const Bytes options = {
      0x81, 0x00,  // BATTERYX10 129 = 12.9 V
      0x02,        // CHARGESTATE
      0xE2, 0xFF,  // ROTVEL -30
      0x03, 0x00,  // FAULTFLAGS 3
  };
  b.insert(b.end(), options.begin(), options.end());
  return b;
}

}  // namespace

SCENARIO("a SIP built by hand decodes field by field") {
  arcos::StandardSip sip;
  REQUIRE(arcos::decode_standard_sip(packet_of(hand_built_sip_without_options()), sip) ==
          arcos::SipDecodeStatus::kOk);
  CHECK(sip.type == 0x33);
  CHECK(sip.xpos == 0x1234);
  CHECK(sip.ypos == 0x7FF0);
  CHECK(sip.thpos == 1024);
  CHECK(sip.left_vel == 100);
  CHECK(sip.right_vel == -50);
  CHECK(sip.battery == 125);
  CHECK(sip.stall_bump == 0x0101);
  CHECK(sip.control == 512);
  CHECK(sip.flags == 0x0021);
  CHECK(sip.compass == 45);
  REQUIRE(sip.sonars.size() == 2);
  CHECK(sip.sonars[0].number == 3);
  CHECK(sip.sonars[0].range_mm == 500);
  CHECK(sip.sonars[1].number == 7);
  CHECK(sip.sonars[1].range_mm == 5000);
  CHECK(sip.grip == 0x11);
  CHECK(sip.anport == 0x22);
  CHECK(sip.analog == 0x33);
  CHECK(sip.digin == 0x44);
  CHECK(sip.digout == 0x55);
  THEN("no optional field is claimed when its bytes are absent") {
    CHECK_FALSE(sip.has_battery_x10);
    CHECK_FALSE(sip.has_charge_state);
    CHECK_FALSE(sip.has_rot_vel);
    CHECK_FALSE(sip.has_fault_flags);
    CHECK(sip.unparsed_trailing_bytes == 0);
  }
}

SCENARIO("optional trailing fields are read only when present") {
  arcos::StandardSip sip;
  GIVEN("all four") {
    REQUIRE(arcos::decode_standard_sip(packet_of(with_options(hand_built_sip_without_options())),
                                       sip) == arcos::SipDecodeStatus::kOk);
    CHECK(sip.has_battery_x10);
    CHECK(sip.battery_x10 == 129);
    CHECK(sip.has_charge_state);
    CHECK(sip.charge_state == 2);
    CHECK(sip.has_rot_vel);
    CHECK(sip.rot_vel == -30);
    CHECK(sip.has_fault_flags);
    CHECK(sip.fault_flags == 3);
    CHECK(sip.unparsed_trailing_bytes == 0);
  }
  GIVEN("BATTERYX10 and CHARGESTATE plus one byte of ROTVEL") {
    Bytes b = hand_built_sip_without_options();
    b.insert(b.end(), {0x81, 0x00, 0x02, 0xE2});
    REQUIRE(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kOk);
    CHECK(sip.has_battery_x10);
    CHECK(sip.has_charge_state);
    CHECK_FALSE(sip.has_rot_vel);
    CHECK_FALSE(sip.has_fault_flags);
    THEN("the stray byte is reported, not interpreted") { CHECK(sip.unparsed_trailing_bytes == 1); }
  }
  GIVEN("bytes beyond the known fields") {
    Bytes b = with_options(hand_built_sip_without_options());
    b.insert(b.end(), {0x99, 0x98, 0x97});
    REQUIRE(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kOk);
    CHECK(sip.has_fault_flags);
    CHECK(sip.unparsed_trailing_bytes == 3);
  }
}

SCENARIO("short or foreign packets are refused") {
  arcos::StandardSip sip;
  Bytes b = hand_built_sip_without_options();
  WHEN("the body ends before DIGOUT") {
    b.pop_back();
    CHECK(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kTruncated);
  }
  WHEN("the body ends inside the fixed fields") {
    b.resize(12);
    CHECK(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kTruncated);
  }
  WHEN("the sonar count exceeds the capacity") {
    b[19] = 33;
    CHECK(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kTooManySonars);
  }
  WHEN("the sonar count promises more readings than the body holds") {
    b[19] = 20;
    CHECK(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kTruncated);
  }
  WHEN("the type is not 0x30..0x34") {
    b[0] = 0x35;
    CHECK(arcos::decode_standard_sip(packet_of(b), sip) ==
          arcos::SipDecodeStatus::kNotAStandardSip);
    b[0] = 0x2F;
    CHECK(arcos::decode_standard_sip(packet_of(b), sip) ==
          arcos::SipDecodeStatus::kNotAStandardSip);
  }
}

SCENARIO("a SIP round-trips through encode, the decoder and decode") {
  arcos::StandardSip in;
  REQUIRE(arcos::decode_standard_sip(packet_of(with_options(hand_built_sip_without_options())),
                                     in) == arcos::SipDecodeStatus::kOk);
  arcos::Frame frame;
  REQUIRE(arcos::encode_standard_sip(in, frame) == arcos::EncodeStatus::kOk);
  THEN("the frame is the hand-built body with the reference framing") {
    CHECK(fidseek::test::to_bytes(frame) ==
          fidseek::test::reference_frame(with_options(hand_built_sip_without_options())));
  }
  arcos::PacketDecoder decoder;
  const std::vector<Bytes> bodies =
      fidseek::test::decode_all(decoder, fidseek::test::to_bytes(frame));
  REQUIRE(bodies.size() == 1);
  arcos::StandardSip out;
  REQUIRE(arcos::decode_standard_sip(packet_of(bodies[0]), out) == arcos::SipDecodeStatus::kOk);
  CHECK(out.xpos == in.xpos);
  CHECK(out.thpos == in.thpos);
  CHECK(out.sonars.size() == 2);
  CHECK(out.fault_flags == 3);
}

SCENARIO("the hand-built SIP converts to SI with the p3dx-sh and p3dx factors") {
  arcos::StandardSip sip;
  REQUIRE(arcos::decode_standard_sip(packet_of(hand_built_sip_without_options()), sip) ==
          arcos::SipDecodeStatus::kOk);
  GIVEN("subclass p3dx-sh: 1.0 mm per unit") {
    const std::optional<arcos::ConversionFactors> f = arcos::factors_for_subclass("p3dx-sh");
    REQUIRE(f);
    arcos::OdometryTracker tracker(*f);
    const arcos::BaseOdometry o = tracker.update(sip);
    CHECK_THAT(o.x_m, WithinAbs(4.660, 1e-12));
    CHECK_THAT(o.y_m, WithinAbs(-0.016, 1e-12));
    CHECK_THAT(o.theta_rad, WithinAbs(kPi / 2.0, 1e-12));
    CHECK_THAT(o.left_wheel_m_s, WithinAbs(0.100, 1e-12));
    CHECK_THAT(o.right_wheel_m_s, WithinAbs(-0.050, 1e-12));
    // v = (0.1 - 0.05) / 2; w = (-0.05 - 0.1) / 0.357
    CHECK_THAT(o.v_m_s, WithinAbs(0.025, 1e-12));
    CHECK_THAT(o.w_rad_s, WithinAbs(-0.15 / 0.357, 1e-12));
    CHECK_THAT(o.battery_v, WithinAbs(12.5, 1e-12));
    CHECK(o.moving);
    CHECK(o.motors_on);
    CHECK(o.e_stop);
    CHECK(o.left_stalled);
    CHECK(o.right_stalled);
  }
  GIVEN("subclass p3dx: 0.485 mm per unit") {
    const std::optional<arcos::ConversionFactors> f = arcos::factors_for_subclass("p3dx");
    REQUIRE(f);
    arcos::OdometryTracker tracker(*f);
    const arcos::BaseOdometry o = tracker.update(sip);
    CHECK_THAT(o.x_m, WithinAbs(4660 * 0.485e-3, 1e-12));
    CHECK_THAT(o.y_m, WithinAbs(-16 * 0.485e-3, 1e-12));
  }
  GIVEN("an unknown subclass") {
    THEN("there is no factor to guess with") { CHECK_FALSE(arcos::factors_for_subclass("p3at")); }
  }
  GIVEN("BATTERYX10 present") {
    REQUIRE(arcos::decode_standard_sip(packet_of(with_options(hand_built_sip_without_options())),
                                       sip) == arcos::SipDecodeStatus::kOk);
    arcos::OdometryTracker tracker;
    THEN("it wins over the 8-bit BATTERY") {
      CHECK_THAT(tracker.update(sip).battery_v, WithinAbs(12.9, 1e-12));
    }
  }
}

SCENARIO("headings above pi come out in (-pi, pi]") {
  arcos::StandardSip sip;
  Bytes b = hand_built_sip_without_options();
  b[5] = 0x00;
  b[6] = 0x0C;  // 3072 units = 3 pi / 2 = -pi / 2
  REQUIRE(arcos::decode_standard_sip(packet_of(b), sip) == arcos::SipDecodeStatus::kOk);
  arcos::OdometryTracker tracker;
  CHECK_THAT(tracker.update(sip).theta_rad, WithinAbs(-kPi / 2.0, 1e-12));
}
