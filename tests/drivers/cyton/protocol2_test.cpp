// Protocol 2.0 CRC, stuffing, encoders and decoder. Reference bytes: the ping CRC 19 4E of
// reference/cyton-dynamixel.md; the CRC-16/UMTS catalogue check value (0x8005, init 0, no
// reflection: "123456789" -> 0xFEE8); ROBOTIS e-manual read and status examples. The stuffed
// packet was built by hand: data FF FF FD 00 at 0x0074 becomes FF FF FD FD 00, LEN = 1 + 7 + 2.

#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

#include "drivers/cyton/protocol2_codec.hpp"
#include "drivers/cyton/protocol2_decoder.hpp"
#include "tests/support/allocation_counter.hpp"

namespace p2 = fidseek::drivers::dynamixel::protocol2;
using Event = p2::Decoder::Event;

namespace {

std::vector<std::uint8_t> bytes_of(const p2::PacketBytes& packet) {
  return std::vector<std::uint8_t>(packet.begin(), packet.end());
}

struct Decoded {
  std::vector<p2::Packet> packets;
  std::vector<Event> events;
};

Decoded decode(p2::Decoder& decoder, const std::vector<std::uint8_t>& stream) {
  Decoded out;
  for (const std::uint8_t byte : stream) {
    REQUIRE(decoder.push(byte));
    for (Event e = decoder.poll(); e != Event::kNeedMore; e = decoder.poll()) {
      out.events.push_back(e);
      if (e == Event::kPacket) {
        out.packets.push_back(decoder.packet());
      }
    }
  }
  return out;
}

const std::vector<std::uint8_t> kPingId1{0xFF, 0xFF, 0xFD, 0x00, 0x01,
                                         0x03, 0x00, 0x01, 0x19, 0x4E};
// Status of id 1 to a ping: model 0x0406, firmware 0x26 (e-manual example).
const std::vector<std::uint8_t> kPingStatusId1{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00,
                                               0x55, 0x00, 0x06, 0x04, 0x26, 0x65, 0x5D};

}  // namespace

SCENARIO("the CRC matches the catalogue check value and the reference ping") {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  REQUIRE(p2::crc16(check, sizeof check) == 0xFEE8);
  REQUIRE(p2::crc16(kPingId1.data(), 8) == 0x4E19);
  THEN("a CRC can be continued over a split buffer") {
    const std::uint16_t first = p2::crc16(check, 4);
    REQUIRE(p2::crc16(check + 4, 5, first) == 0xFEE8);
  }
}

SCENARIO("protocol 2.0 requests match the reference bytes") {
  p2::PacketBytes out;
  WHEN("pinging id 1") {
    REQUIRE(p2::encode_ping(1, out) == p2::EncodeResult::kOk);
    THEN("the CRC bytes are 19 4E") { REQUIRE(bytes_of(out) == kPingId1); }
  }
  WHEN("reading 4 bytes at 132 (0x84) of id 1") {
    REQUIRE(p2::encode_read(1, 0x84, 4, out) == p2::EncodeResult::kOk);
    THEN("the bytes are the e-manual's") {
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00,
                                                         0x02, 0x84, 0x00, 0x04, 0x00, 0x1D, 0x15});
    }
  }
  WHEN("id 1 answers a ping with model 0x0406 and firmware 0x26") {
    const std::uint8_t data[] = {0x06, 0x04, 0x26};
    REQUIRE(p2::encode_status(1, 0x00, data, 3, out) == p2::EncodeResult::kOk);
    THEN("the bytes are the e-manual's") { REQUIRE(bytes_of(out) == kPingStatusId1); }
  }
  WHEN("writing FF FF FD 00 at 0x0074 of id 1") {
    const std::uint8_t data[] = {0xFF, 0xFF, 0xFD, 0x00};
    REQUIRE(p2::encode_write(1, 0x0074, data, 4, out) == p2::EncodeResult::kOk);
    THEN("an FD is stuffed after FF FF FD, LEN counts it, and the CRC covers the stuffed bytes") {
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x0A, 0x00,
                                                         0x03, 0x74, 0x00, 0xFF, 0xFF, 0xFD, 0xFD,
                                                         0x00, 0x21, 0xE7});
    }
  }
}

SCENARIO("stuffing and unstuffing by hand") {
  fidseek::FixedVector<std::uint8_t, 32> stuffed;
  fidseek::FixedVector<std::uint8_t, 32> plain;
  GIVEN("two patterns back to back and an FD after a pattern") {
    const std::uint8_t data[] = {0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFD, 0xFD, 0x01};
    REQUIRE(p2::stuff(data, sizeof data, stuffed));
    THEN("each pattern gets exactly one extra FD") {
      REQUIRE(
          std::vector<std::uint8_t>(stuffed.begin(), stuffed.end()) ==
          std::vector<std::uint8_t>{0xFF, 0xFF, 0xFD, 0xFD, 0xFF, 0xFF, 0xFD, 0xFD, 0xFD, 0x01});
      REQUIRE(p2::unstuff(stuffed.data(), stuffed.size(), plain));
      REQUIRE(std::vector<std::uint8_t>(plain.begin(), plain.end()) ==
              std::vector<std::uint8_t>(std::begin(data), std::end(data)));
    }
  }
  GIVEN("an FF FF FD without its stuffed FD") {
    const std::uint8_t data[] = {0x01, 0xFF, 0xFF, 0xFD, 0x00};
    THEN("unstuffing refuses it") { REQUIRE_FALSE(p2::unstuff(data, sizeof data, plain)); }
  }
}

SCENARIO("the protocol 2.0 decoder reads, resynchronises and unstuffs") {
  p2::Decoder decoder;
  GIVEN("the e-manual ping status behind garbage") {
    std::vector<std::uint8_t> stream{0xFF, 0xFD, 0x00, 0xFF, 0xFF, 0xFD, 0x01};
    stream.insert(stream.end(), kPingStatusId1.begin(), kPingStatusId1.end());
    const Decoded d = decode(decoder, stream);
    THEN("it is found with model and firmware") {
      REQUIRE(d.packets.size() == 1);
      p2::StatusView status;
      REQUIRE(p2::parse_status(d.packets[0], status));
      REQUIRE(status.id == 1);
      REQUIRE(status.error == 0);
      REQUIRE(status.count == 3);
      REQUIRE(status.data[0] == 0x06);
      REQUIRE(status.data[1] == 0x04);
      REQUIRE(status.data[2] == 0x26);
    }
  }
  GIVEN("a ping with a flipped byte, then the good ping") {
    std::vector<std::uint8_t> stream = kPingId1;
    stream[7] ^= 0x40;
    stream.insert(stream.end(), kPingId1.begin(), kPingId1.end());
    const Decoded d = decode(decoder, stream);
    THEN("a CRC error, then the ping") {
      REQUIRE(d.events.front() == Event::kBadCrc);
      REQUIRE(d.packets.size() == 1);
      REQUIRE(d.packets[0].instruction == 0x01);
    }
  }
  GIVEN("a header claiming more bytes than the capacity") {
    std::vector<std::uint8_t> stream{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0xFF, 0xFF};
    stream.insert(stream.end(), kPingId1.begin(), kPingId1.end());
    const Decoded d = decode(decoder, stream);
    THEN("it is rejected at once, not waited for") {
      REQUIRE(d.events.front() == Event::kBadLength);
      REQUIRE(d.packets.size() == 1);
    }
  }
  GIVEN("the hand-stuffed write") {
    const std::vector<std::uint8_t> stream{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x0A, 0x00, 0x03, 0x74,
                                           0x00, 0xFF, 0xFF, 0xFD, 0xFD, 0x00, 0x21, 0xE7};
    const Decoded d = decode(decoder, stream);
    THEN("the parameters come out unstuffed") {
      REQUIRE(d.packets.size() == 1);
      REQUIRE(std::vector<std::uint8_t>(d.packets[0].params.begin(), d.packets[0].params.end()) ==
              std::vector<std::uint8_t>{0x74, 0x00, 0xFF, 0xFF, 0xFD, 0x00});
    }
  }
  GIVEN("a frame whose INST is FF, so that INST and the first parameters form FF FF FD") {
    // Region INST..params = FF | FF FD 01, stuffed FF FF FD FD 01; LEN = 5 + 2 CRC = 7.
    std::vector<std::uint8_t> stream{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07,
                                     0x00, 0xFF, 0xFF, 0xFD, 0xFD, 0x01};
    // CRC-16 by the bit: polynomial 0x8005, initial 0, MSB first (the e-manual's CRC, computed
    // here without the codec's table). Issue 10 quotes the frame's CRC bytes as FF 7B.
    std::uint16_t crc = 0;
    for (const std::uint8_t byte : stream) {
      crc ^= static_cast<std::uint16_t>(byte << 8U);
      for (int bit = 0; bit < 8; ++bit) {
        crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1U) ^ 0x8005U)
                                   : static_cast<std::uint16_t>(crc << 1U);
      }
    }
    REQUIRE(crc == 0x7BFF);
    stream.push_back(static_cast<std::uint8_t>(crc & 0xFFU));
    stream.push_back(static_cast<std::uint8_t>(crc >> 8U));
    const Decoded d = decode(decoder, stream);
    THEN("INST is FF and the parameters are FF FD 01, the stuffed FD dropped once") {
      REQUIRE(d.packets.size() == 1);
      CHECK(d.packets[0].instruction == 0xFF);
      CHECK(std::vector<std::uint8_t>(d.packets[0].params.begin(), d.packets[0].params.end()) ==
            std::vector<std::uint8_t>{0xFF, 0xFD, 0x01});
    }
  }
}

SCENARIO("protocol 2.0 round trips survive random parameters and noise") {
  std::mt19937 random(2018);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> small(0, 60);
  p2::Decoder decoder;
  p2::PacketBytes out;
  std::size_t matched = 0;
  constexpr int kRounds = 400;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<std::uint8_t> params(static_cast<std::size_t>(small(random)));
    for (std::uint8_t& p : params) {
      // Many FF and FD so that stuffing happens often.
      const int r = byte(random);
      p = static_cast<std::uint8_t>(r < 80 ? 0xFF : (r < 120 ? 0xFD : r));
    }
    const auto id = static_cast<std::uint8_t>(byte(random) % 0xFD);
    REQUIRE(p2::encode_packet(id, 0x03, params.data(), params.size(), out) ==
            p2::EncodeResult::kOk);
    std::vector<std::uint8_t> stream;
    for (int i = small(random); i > 0; --i) {
      stream.push_back(static_cast<std::uint8_t>(byte(random) % 0xFF));  // never FF
    }
    stream.insert(stream.end(), out.begin(), out.end());
    const Decoded d = decode(decoder, stream);
    if (d.packets.size() == 1 && d.packets[0].id == id &&
        std::vector<std::uint8_t>(d.packets[0].params.begin(), d.packets[0].params.end()) ==
            params) {
      ++matched;
    }
  }
  REQUIRE(matched == kRounds);
}

SCENARIO("protocol 2.0 encode and decode do not allocate") {
  p2::PacketBytes out;
  p2::Decoder decoder;
  const std::uint8_t data[] = {0xFF, 0xFF, 0xFD, 0x00};
  std::size_t packets = 0;
  bool ok = true;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    ok = p2::encode_write(1, 0x74, data, 4, out) == p2::EncodeResult::kOk;
    for (const std::uint8_t b : out) {
      ok = ok && decoder.push(b);
      for (Event e = decoder.poll(); e != Event::kNeedMore; e = decoder.poll()) {
        packets += e == Event::kPacket ? 1 : 0;
      }
    }
  });
  REQUIRE(ok);
  REQUIRE(packets == 1);
  REQUIRE(allocations == 0);
}
