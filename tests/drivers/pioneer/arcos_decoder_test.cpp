#include "drivers/pioneer/arcos_decoder.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "drivers/pioneer/arcos_command.hpp"
#include "tests/drivers/pioneer/codec_test_support.hpp"

using fidseek::test::Bytes;
using fidseek::test::decode_all;
using fidseek::test::reference_checksum;
using fidseek::test::reference_frame;
namespace arcos = fidseek::drivers::arcos;

namespace {

// Reference bytes (pioneer-arcos.md, worked examples).
const Bytes kOpen = {0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01};
const Bytes kEnable1 = {0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B};
const Bytes kVelPlus200 = {0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC8, 0x00, 0xD3, 0x3B};
const Bytes kVelMinus200 = {0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0xC8, 0x00, 0xD3, 0x1B};
const Bytes kHead90 = {0xFA, 0xFB, 0x06, 0x0C, 0x3B, 0x5A, 0x00, 0x66, 0x3B};
const Bytes kEStop = {0xFA, 0xFB, 0x03, 0x37, 0x00, 0x37};
const Bytes kSync0 = {0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00};

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) {
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

bool accounted(const arcos::PacketDecoder& d) {
  const arcos::DecoderCounters& c = d.counters();
  return c.bytes_in == c.bytes_in_packets + c.dropped_bytes + d.buffered();
}

}  // namespace

SCENARIO("a clean stream of reference packets decodes to their bodies") {
  arcos::PacketDecoder d;
  const std::vector<Bytes> got = decode_all(d, cat({kOpen, kEnable1, kVelMinus200}));
  REQUIRE(got.size() == 3);
  CHECK(got[0] == Bytes{0x01});
  CHECK(got[1] == Bytes{0x04, 0x3B, 0x01, 0x00});
  CHECK(got[2] == Bytes{0x0B, 0x1B, 0xC8, 0x00});
  CHECK(d.counters().packets == 3);
  CHECK(d.counters().dropped_bytes == 0);
  CHECK(d.buffered() == 0);
}

SCENARIO("bytes fed one at a time give the same packets") {
  arcos::PacketDecoder d;
  const Bytes stream = cat({kHead90, kEStop, kVelPlus200});
  std::vector<Bytes> got;
  for (std::uint8_t b : stream) {
    d.feed(&b, 1, 0.0, [&](const arcos::Packet& p) { got.push_back(fidseek::test::body_of(p)); });
  }
  REQUIRE(got.size() == 3);
  CHECK(got[0] == Bytes{0x0C, 0x3B, 0x5A, 0x00});
  CHECK(got[1] == Bytes{0x37});
  CHECK(got[2] == Bytes{0x0B, 0x3B, 0xC8, 0x00});
}

SCENARIO("garbage before a header is dropped and counted") {
  arcos::PacketDecoder d;
  // A lone FA and an FB not preceded by FA are not headers.
  const std::vector<Bytes> got = decode_all(d, cat({{0x00, 0x11, 0xFA, 0x22, 0xFB}, kOpen}));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == Bytes{0x01});
  CHECK(d.counters().dropped_bytes == 5);
  CHECK(accounted(d));
}

SCENARIO("a flipped byte fails the checksum and the next packet is still found") {
  arcos::PacketDecoder d;
  // VEL +200 with the argument's low byte flipped (200 -> 201 mm/s), checksum unchanged.
  const Bytes bad = {0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC9, 0x00, 0xD3, 0x3B};
  const std::vector<Bytes> got = decode_all(d, cat({bad, kHead90}));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == Bytes{0x0C, 0x3B, 0x5A, 0x00});
  CHECK(d.counters().bad_checksums == 1);
  CHECK(d.counters().dropped_bytes == bad.size());
  CHECK(accounted(d));
}

SCENARIO("a packet that starts inside a truncated one is recovered") {
  arcos::PacketDecoder d;
  // VEL cut after 5 bytes; its N = 6 swallows FA FB 03 37 of the E_STOP that follows, whose
  // "checksum" 03 37 does not match 0x0B3B + 0xFAFB = 0x0636, so the decoder rescans from the
  // byte after the first FA and finds E_STOP, then OPEN.
  const Bytes truncated(kVelPlus200.begin(), kVelPlus200.begin() + 5);
  const std::vector<Bytes> got = decode_all(d, cat({truncated, kEStop, kOpen}));
  REQUIRE(got.size() == 2);
  CHECK(got[0] == Bytes{0x37});
  CHECK(got[1] == Bytes{0x01});
  CHECK(d.counters().bad_checksums == 1);
  CHECK(d.counters().dropped_bytes == 5);
  CHECK(accounted(d));
}

SCENARIO("lengths outside 3..204 are rejected") {
  arcos::PacketDecoder d;
  GIVEN("N = 2") {
    const std::vector<Bytes> got = decode_all(d, cat({{0xFA, 0xFB, 0x02, 0x00}, kOpen}));
    REQUIRE(got.size() == 1);
    CHECK(got[0] == Bytes{0x01});
    CHECK(d.counters().bad_lengths == 1);
    CHECK(d.counters().dropped_bytes == 4);
  }
  GIVEN("N = 205") {
    const std::vector<Bytes> got = decode_all(d, cat({{0xFA, 0xFB, 205}, kSync0}));
    REQUIRE(got.size() == 1);
    CHECK(got[0] == Bytes{0x00});
    CHECK(d.counters().bad_lengths == 1);
  }
  GIVEN("N = 204, the largest allowed") {
    const Bytes body(202, 0x41);
    const std::vector<Bytes> got = decode_all(d, reference_frame(body));
    REQUIRE(got.size() == 1);
    CHECK(got[0] == body);
  }
  CHECK(accounted(d));
}

SCENARIO("a body that stalls for more than 100 ms is dropped") {
  arcos::PacketDecoder d;
  const Bytes head(kVelPlus200.begin(), kVelPlus200.begin() + 5);
  const Bytes tail(kVelPlus200.begin() + 5, kVelPlus200.end());
  GIVEN("the rest of the packet arrives 50 ms later") {
    CHECK(decode_all(d, head, 0.0).empty());
    const std::vector<Bytes> got = decode_all(d, tail, 0.05);
    THEN("the packet is complete") {
      REQUIRE(got.size() == 1);
      CHECK(got[0] == Bytes{0x0B, 0x3B, 0xC8, 0x00});
      CHECK(d.counters().stalled_bodies == 0);
    }
  }
  GIVEN("a new packet arrives 250 ms after a stalled start") {
    CHECK(decode_all(d, head, 0.0).empty());
    const std::vector<Bytes> got = decode_all(d, kOpen, 0.25);
    THEN("the stalled start is dropped and the new packet decodes") {
      REQUIRE(got.size() == 1);
      CHECK(got[0] == Bytes{0x01});
      CHECK(d.counters().stalled_bodies == 1);
      CHECK(d.counters().dropped_bytes == 5);
    }
  }
  GIVEN("nothing more arrives") {
    CHECK(decode_all(d, head, 0.0).empty());
    int packets = 0;
    d.expire(0.05, [&](const arcos::Packet&) { ++packets; });
    CHECK(d.buffered() == 5);
    d.expire(0.2, [&](const arcos::Packet&) { ++packets; });
    THEN("expire() drops it once the timeout has passed") {
      CHECK(packets == 0);
      CHECK(d.buffered() == 0);
      CHECK(d.counters().stalled_bodies == 1);
    }
  }
  CHECK(accounted(d));
}

SCENARIO("random streams of packets, garbage, flips and truncations resynchronise") {
  // Intact frames must all come out, in order; corrupted ones must not. Garbage never contains
  // FA so only corrupted frames can start false candidates, and those pass only by a 16-bit
  // checksum coincidence. Fixed seeds: reproducible.
  std::size_t total_intact = 0;
  std::size_t total_corrupted = 0;
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> garbage_byte(0, 0xF9);
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    Bytes stream;
    std::vector<Bytes> intact;
    for (int k = 0; k < 40; ++k) {
      if (chance(rng) < 0.2) {
        const int n = 1 + byte(rng) % 20;
        for (int i = 0; i < n; ++i) {
          stream.push_back(static_cast<std::uint8_t>(garbage_byte(rng)));
        }
      }
      Bytes body(1 + static_cast<std::size_t>(byte(rng)) % 60);
      for (std::uint8_t& b : body) {
        b = static_cast<std::uint8_t>(byte(rng));
      }
      Bytes frame = reference_frame(body);
      const double r = chance(rng);
      if (r < 0.1) {
        // Cut at least the two checksum bytes' worth: a frame missing only its last byte can be
        // completed, validly, by a following garbage byte that happens to equal it (1 in 250).
        frame.resize(1 + static_cast<std::size_t>(byte(rng)) % (frame.size() - 2));
        ++total_corrupted;
      } else if (r < 0.2) {
        frame[static_cast<std::size_t>(byte(rng)) % frame.size()] ^=
            static_cast<std::uint8_t>(1 + byte(rng) % 255);
        ++total_corrupted;
      } else {
        intact.push_back(body);
      }
      stream.insert(stream.end(), frame.begin(), frame.end());
    }
    arcos::PacketDecoder d;
    std::vector<Bytes> got;
    std::size_t at = 0;
    while (at < stream.size()) {
      const std::size_t chunk = std::min<std::size_t>(1 + byte(rng) % 32, stream.size() - at);
      d.feed(stream.data() + at, chunk, 0.0,
             [&](const arcos::Packet& p) { got.push_back(fidseek::test::body_of(p)); });
      at += chunk;
    }
    d.expire(1.0, [&](const arcos::Packet& p) { got.push_back(fidseek::test::body_of(p)); });
    INFO("seed " << seed);
    std::size_t first_mismatch = 0;
    while (first_mismatch < got.size() && first_mismatch < intact.size() &&
           got[first_mismatch] == intact[first_mismatch]) {
      ++first_mismatch;
    }
    INFO("decoded " << got.size() << " of " << intact.size() << ", first mismatch at "
                    << first_mismatch);
    REQUIRE(got.size() == intact.size());
    REQUIRE(got == intact);
    REQUIRE(d.buffered() == 0);
    REQUIRE(accounted(d));
    total_intact += intact.size();
  }
  CHECK(total_intact > 6000);
  CHECK(total_corrupted > 1000);
}

SCENARIO("arbitrary bytes at arbitrary times never yield an invalid packet") {
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> byte(0, 255);
    arcos::PacketDecoder d;
    double now = 0.0;
    bool all_valid = true;
    std::size_t packets = 0;
    for (int chunk = 0; chunk < 200; ++chunk) {
      Bytes data(static_cast<std::size_t>(byte(rng)) % 40);
      for (std::uint8_t& b : data) {
        // Bias towards header bytes and small lengths so candidates are common.
        const int r = byte(rng);
        b = r < 40    ? 0xFA
            : r < 80  ? 0xFB
            : r < 100 ? static_cast<std::uint8_t>(r % 8)
                      : static_cast<std::uint8_t>(byte(rng));
      }
      now += (byte(rng) % 4) * 0.05;
      d.feed(data.data(), data.size(), now, [&](const arcos::Packet& p) {
        ++packets;
        if (p.size < 1 || p.size > 202) {
          all_valid = false;
        }
      });
    }
    INFO("seed " << seed);
    REQUIRE(all_valid);
    REQUIRE(accounted(d));
    static_cast<void>(packets);
  }
}
