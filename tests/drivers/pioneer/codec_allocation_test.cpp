// The codec is on the control-loop path: encoding, decoding and conversion must not allocate.

#include <catch2/catch.hpp>

#include "drivers/pioneer/arcos_command.hpp"
#include "drivers/pioneer/arcos_decoder.hpp"
#include "drivers/pioneer/base_odometry.hpp"
#include "drivers/pioneer/config_packet.hpp"
#include "drivers/pioneer/robot_identity.hpp"
#include "drivers/pioneer/standard_sip.hpp"
#include "tests/support/allocation_counter.hpp"

namespace arcos = fidseek::drivers::arcos;

SCENARIO("encode, decode and SI conversion make no heap allocation") {
  arcos::PacketDecoder decoder;
  arcos::OdometryTracker tracker;
  arcos::StandardSip sip_in;
  sip_in.type = arcos::kSipMoving;
  sip_in.xpos = 1234;
  sip_in.has_battery_x10 = true;
  sip_in.battery_x10 = 125;
  for (std::uint8_t i = 0; i < 16; ++i) {
    REQUIRE(sip_in.sonars.push_back(arcos::SonarReading{i, static_cast<std::uint16_t>(100 * i)}));
  }
  arcos::ControllerConfig config_in;
  arcos::set_config_string(config_in.type, "Pioneer");
  arcos::set_config_string(config_in.subtype, "p3dx-sh");
  arcos::set_config_string(config_in.serial_number, "SIM");
  std::size_t packets = 0;
  std::size_t sips = 0;
  std::size_t configs = 0;
  double x = 0.0;
  bool all_ok = true;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    arcos::Frame f;
    for (int round = 0; round < 50; ++round) {
      const auto sink = [&](const arcos::Packet& p) {
        ++packets;
        arcos::StandardSip sip;
        if (arcos::decode_standard_sip(p, sip) == arcos::SipDecodeStatus::kOk) {
          ++sips;
          x = tracker.update(sip).x_m;
        }
        arcos::DecodedCommand c;
        static_cast<void>(arcos::decode_command(p, c));
        arcos::RobotIdentity id;
        static_cast<void>(arcos::parse_sync2_reply(p, id));
        arcos::ControllerConfig config;
        configs += arcos::decode_config_packet(p, config) == arcos::ConfigDecodeStatus::kOk;
      };
      all_ok = all_ok &&
               arcos::encode_int_command(arcos::Command::kVel, -200, f) == arcos::EncodeStatus::kOk;
      decoder.feed(f.data(), f.size, 0.0, sink);
      all_ok =
          all_ok && arcos::encode_command(arcos::Command::kEStop, f) == arcos::EncodeStatus::kOk;
      decoder.feed(f.data(), f.size, 0.0, sink);
      all_ok = all_ok && arcos::encode_standard_sip(sip_in, f) == arcos::EncodeStatus::kOk;
      decoder.feed(f.data(), f.size, 0.0, sink);
      all_ok = all_ok && arcos::encode_sync2_reply("Pioneer", "Pioneer", "p3dx-sh", f) ==
                             arcos::EncodeStatus::kOk;
      decoder.feed(f.data(), f.size, 0.0, sink);
      all_ok = all_ok && arcos::encode_config_packet(config_in, f) == arcos::EncodeStatus::kOk;
      decoder.feed(f.data(), f.size, 0.0, sink);
    }
  });
  CHECK(allocations == 0);
  CHECK(all_ok);
  CHECK(packets == 250);
  CHECK(sips == 50);
  CHECK(configs == 50);
  CHECK(x == Approx(1.234));
}
