// The incremental protocol 1.0 decoder on clean, dirty, corrupted and cut streams. Expected
// packets are the reference bytes (reference/cyton-dynamixel.md) or built by the encoder under
// test only where the point is the round trip.

#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

#include "drivers/cyton/protocol1_decoder.hpp"
#include "tests/support/allocation_counter.hpp"

namespace p1 = fidseek::drivers::dynamixel::protocol1;
using Event = p1::Decoder::Event;

namespace {

struct Decoded {
  std::vector<p1::Packet> packets;
  std::vector<Event> events;  // every event except kNeedMore, in order
};

Decoded decode(p1::Decoder& decoder, const std::vector<std::uint8_t>& stream) {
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

std::vector<std::uint8_t> operator+(std::vector<std::uint8_t> a,
                                    const std::vector<std::uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<std::uint8_t> kPingReplyId1{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC};
// ~(02 + 02 + 00) = ~0x04 = 0xFB
const std::vector<std::uint8_t> kPingReplyId2{0xFF, 0xFF, 0x02, 0x02, 0x00, 0xFB};

}  // namespace

SCENARIO("the decoder reads the reference ping reply") {
  p1::Decoder decoder;
  const Decoded d = decode(decoder, kPingReplyId1);
  REQUIRE(d.packets.size() == 1);
  REQUIRE(d.packets[0].id == 1);
  REQUIRE(d.packets[0].error() == 0);
  REQUIRE(d.packets[0].params.empty());
  REQUIRE(decoder.buffered() == 0);
}

SCENARIO("the decoder resynchronises on dirty streams") {
  p1::Decoder decoder;
  GIVEN("garbage, including lone FF bytes, before a reply") {
    const Decoded d =
        decode(decoder, std::vector<std::uint8_t>{0x00, 0x13, 0xFF, 0x7E, 0xFF} + kPingReplyId1);
    THEN("the reply is found and the garbage counted") {
      REQUIRE(d.packets.size() == 1);
      REQUIRE(d.packets[0].id == 1);
      REQUIRE(decoder.statistics().discarded_bytes >= 5);
    }
  }
  GIVEN("a third FF before the id") {
    const Decoded d = decode(decoder, std::vector<std::uint8_t>{0xFF} + kPingReplyId1);
    THEN("the header is taken from the last two FF") {
      REQUIRE(d.packets.size() == 1);
      REQUIRE(d.packets[0].id == 1);
    }
  }
  GIVEN("a reply with its error byte flipped, then a good reply from id 2") {
    // kPingReplyId1 with 00 -> 01 in the error byte.
    const std::vector<std::uint8_t> flipped{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFC};
    const Decoded d = decode(decoder, flipped + kPingReplyId2);
    THEN("the first is reported as a bad checksum, the second decoded") {
      REQUIRE(d.events.front() == Event::kBadChecksum);
      REQUIRE(decoder.rejected_id() == 1);
      REQUIRE(d.packets.size() == 1);
      REQUIRE(d.packets[0].id == 2);
      REQUIRE(decoder.statistics().bad_checksums == 1);
    }
  }
  GIVEN("a write cut after 6 of its 9 bytes, then a complete reply") {
    const std::vector<std::uint8_t> cut{0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C};
    const Decoded d = decode(decoder, cut + kPingReplyId1);
    THEN("the cut frame fails its checksum and the reply inside it is still found") {
      REQUIRE(d.events.front() == Event::kBadChecksum);
      REQUIRE(d.packets.size() == 1);
      REQUIRE(d.packets[0].id == 1);
      REQUIRE(d.packets[0].params.empty());
    }
  }
  GIVEN("a header with LEN 1, which cannot hold an instruction and a checksum") {
    const Decoded d =
        decode(decoder, std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x01} + kPingReplyId2);
    THEN("it is reported and the next packet decoded") {
      REQUIRE(d.events.front() == Event::kBadLength);
      REQUIRE(d.packets.size() == 1);
      REQUIRE(d.packets[0].id == 2);
    }
  }
  GIVEN("a packet that is only cut short at the end of the stream") {
    const Decoded d = decode(decoder, std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x00});
    THEN("nothing is produced and it waits for more") {
      REQUIRE(d.events.empty());
      REQUIRE(decoder.buffered() == 5);
      decoder.reset();
      REQUIRE(decoder.buffered() == 0);
    }
  }
}

SCENARIO("random streams never break the decoder") {
  std::mt19937 random(20181);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> small(0, 40);
  p1::Decoder decoder;
  p1::PacketBytes encoded;

  GIVEN("packets between garbage bursts that contain no FF") {
    std::size_t sent = 0;
    std::size_t matched = 0;
    for (int round = 0; round < 500; ++round) {
      std::vector<std::uint8_t> stream;
      for (int i = small(random); i > 0; --i) {
        stream.push_back(static_cast<std::uint8_t>(byte(random) % 0xFF));  // 0..254
      }
      const auto id = static_cast<std::uint8_t>(byte(random) % 0xFE);
      const auto error = static_cast<std::uint8_t>(byte(random) & 0x7F);
      std::vector<std::uint8_t> params(static_cast<std::size_t>(small(random)));
      for (std::uint8_t& p : params) {
        p = static_cast<std::uint8_t>(byte(random));
      }
      REQUIRE(p1::encode_status(id, error, params.data(), params.size(), encoded) ==
              p1::EncodeResult::kOk);
      stream.insert(stream.end(), encoded.begin(), encoded.end());
      ++sent;
      const Decoded d = decode(decoder, stream);
      if (d.packets.size() == 1 && d.packets[0].id == id && d.packets[0].error() == error &&
          std::vector<std::uint8_t>(d.packets[0].params.begin(), d.packets[0].params.end()) ==
              params) {
        ++matched;
      }
    }
    THEN("every packet comes out exactly as it went in") { REQUIRE(matched == sent); }
  }

  GIVEN("fully random bytes, FF included") {
    std::vector<std::uint8_t> stream(20000);
    for (std::uint8_t& b : stream) {
      b = static_cast<std::uint8_t>(byte(random) < 64 ? 0xFF : byte(random));
    }
    const Decoded noise = decode(decoder, stream);
    // Any frame still pending is at most 259 bytes long: 260 bytes without FF end it.
    const Decoded flush = decode(decoder, std::vector<std::uint8_t>(260, 0x00));
    const Decoded last = decode(decoder, kPingReplyId2);
    THEN("the decoder stays within its buffer and still finds the next real packet") {
      REQUIRE(decoder.buffered() == 0);
      REQUIRE(last.packets.size() == 1);
      REQUIRE(last.packets[0].id == 2);
      REQUIRE(noise.events.size() + flush.events.size() > 0);
    }
  }
}

SCENARIO("decoding does not allocate") {
  p1::Decoder decoder;
  const std::vector<std::uint8_t> stream =
      std::vector<std::uint8_t>{0x00, 0xFF, 0x12} + kPingReplyId1 + kPingReplyId2;
  std::size_t packets = 0;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (const std::uint8_t b : stream) {
      if (!decoder.push(b)) {
        return;
      }
      for (Event e = decoder.poll(); e != Event::kNeedMore; e = decoder.poll()) {
        packets += e == Event::kPacket ? 1 : 0;
      }
    }
  });
  REQUIRE(packets == 2);
  REQUIRE(allocations == 0);
}
