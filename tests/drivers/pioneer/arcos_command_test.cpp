#include "drivers/pioneer/arcos_command.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "drivers/pioneer/arcos_checksum.hpp"
#include "tests/drivers/pioneer/codec_test_support.hpp"

using fidseek::test::Bytes;
using fidseek::test::to_bytes;
namespace arcos = fidseek::drivers::arcos;
using arcos::Command;
using arcos::EncodeStatus;

namespace {

Bytes encoded(Command c) {
  arcos::Frame f;
  REQUIRE(arcos::encode_command(c, f) == EncodeStatus::kOk);
  return to_bytes(f);
}

Bytes encoded(Command c, std::int32_t value) {
  arcos::Frame f;
  REQUIRE(arcos::encode_int_command(c, value, f) == EncodeStatus::kOk);
  return to_bytes(f);
}

}  // namespace

SCENARIO("commands encode to the reference bytes of pioneer-arcos.md") {
  // Table "Worked examples" of reference/pioneer-arcos.md.
  CHECK(encoded(arcos::kOpen) == Bytes{0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01});
  CHECK(encoded(Command::kEnable, 1) ==
        Bytes{0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B});
  CHECK(encoded(Command::kSync0) == Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
  CHECK(encoded(arcos::kPulse) == Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
  CHECK(encoded(Command::kSync2) == Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02});
  CHECK(encoded(arcos::kClose) == Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02});
  CHECK(encoded(Command::kVel, 200) == Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xC8, 0x00, 0xD3, 0x3B});
  CHECK(encoded(Command::kVel, -200) ==
        Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0xC8, 0x00, 0xD3, 0x1B});
  CHECK(encoded(Command::kHead, 90) == Bytes{0xFA, 0xFB, 0x06, 0x0C, 0x3B, 0x5A, 0x00, 0x66, 0x3B});
  CHECK(encoded(Command::kEStop) == Bytes{0xFA, 0xFB, 0x03, 0x37, 0x00, 0x37});
}

SCENARIO("the checksum follows the documented pair sum with an odd byte XORed in") {
  // By hand: 0x0B3B + 0xC800 = 0xD33B; 0x0102 + 0xFFFF = 0x10101 -> 0x0101, then ^ 0x07.
  const std::uint8_t even[] = {0x0B, 0x3B, 0xC8, 0x00};
  const std::uint8_t odd[] = {0x01, 0x02, 0xFF, 0xFF, 0x07};
  CHECK(arcos::checksum(even, 4) == 0xD33B);
  CHECK(arcos::checksum(odd, 5) == (0x0101 ^ 0x07));
  CHECK(arcos::checksum(odd, 0) == 0);
}

SCENARIO("integer arguments cover -32767..32767 and report anything beyond") {
  GIVEN("the largest magnitudes") {
    // 0x0B3B + 0xFF7F = 0x10ABA -> 0x0ABA.
    CHECK(encoded(Command::kVel, 32767) ==
          Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xFF, 0x7F, 0x0A, 0xBA});
    CHECK(encoded(Command::kVel, -32767) ==
          Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0xFF, 0x7F, 0x0A, 0x9A});
  }
  GIVEN("values one past the range") {
    arcos::Frame f;
    CHECK(arcos::encode_int_command(Command::kVel, 32768, f) == EncodeStatus::kValueOutOfRange);
    CHECK(f.size == 0);
    CHECK(arcos::encode_int_command(Command::kVel, -32768, f) == EncodeStatus::kValueOutOfRange);
  }
  GIVEN("zero") {
    // Zero is sent as a positive int: 0x0B3B + 0x0000.
    CHECK(encoded(Command::kVel, 0) == Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0x00, 0x00, 0x0B, 0x3B});
  }
}

SCENARIO("string arguments carry a length byte and at most 199 bytes") {
  arcos::Frame f;
  WHEN("a short string is encoded") {
    REQUIRE(arcos::encode_string_command(static_cast<Command>(42), "ab", 2, f) ==
            EncodeStatus::kOk);
    THEN("the body is command, 0x2B, length, bytes") {
      // Body 2A 2B 02 61 62: 0x2A2B + 0x0261 = 0x2C8C, ^ 0x62 = 0x2CEE.
      CHECK(to_bytes(f) == Bytes{0xFA, 0xFB, 0x07, 0x2A, 0x2B, 0x02, 0x61, 0x62, 0x2C, 0xEE});
    }
  }
  WHEN("the string is 199 bytes") {
    const std::string s(199, 'x');
    REQUIRE(arcos::encode_string_command(static_cast<Command>(42), s.data(), s.size(), f) ==
            EncodeStatus::kOk);
    THEN("N is the protocol maximum 204") {
      CHECK(f.size == 207);
      CHECK(f.bytes[2] == 204);
    }
  }
  WHEN("the string is 200 bytes") {
    const std::string s(200, 'x');
    THEN("it is refused") {
      CHECK(arcos::encode_string_command(static_cast<Command>(42), s.data(), s.size(), f) ==
            EncodeStatus::kStringTooLong);
    }
  }
}

SCENARIO("the emulator side decodes commands from their bodies") {
  using fidseek::test::packet_of;
  arcos::DecodedCommand c;
  CHECK(arcos::decode_command(packet_of({0x0B, 0x1B, 0xC8, 0x00}), c) ==
        arcos::CommandDecodeStatus::kOk);
  CHECK(c.id == 11);
  CHECK(c.kind == arcos::ArgumentKind::kInteger);
  CHECK(c.value == -200);

  CHECK(arcos::decode_command(packet_of({0x0C, 0x3B, 0x5A, 0x00}), c) ==
        arcos::CommandDecodeStatus::kOk);
  CHECK(c.value == 90);

  CHECK(arcos::decode_command(packet_of({0x37}), c) == arcos::CommandDecodeStatus::kOk);
  CHECK(c.id == 55);
  CHECK(c.kind == arcos::ArgumentKind::kNone);

  const arcos::Packet with_string = packet_of({0x2A, 0x2B, 0x02, 0x61, 0x62});
  CHECK(arcos::decode_command(with_string, c) == arcos::CommandDecodeStatus::kOk);
  CHECK(c.kind == arcos::ArgumentKind::kString);
  REQUIRE(c.text_length == 2);
  CHECK(c.text[0] == 'a');
  CHECK(c.text[1] == 'b');

  CHECK(arcos::decode_command(packet_of({0x0B, 0x3B, 0xC8}), c) ==
        arcos::CommandDecodeStatus::kTruncatedArgument);
  CHECK(arcos::decode_command(packet_of({0x2A, 0x2B, 0x05, 0x61}), c) ==
        arcos::CommandDecodeStatus::kTruncatedArgument);
  CHECK(arcos::decode_command(packet_of({0x0B, 0x4C, 0xC8, 0x00}), c) ==
        arcos::CommandDecodeStatus::kUnknownArgumentType);
  CHECK(arcos::decode_command(packet_of({0x0B, 0x3B, 0xC8, 0x00, 0x01}), c) ==
        arcos::CommandDecodeStatus::kTrailingBytes);
  CHECK(arcos::decode_command(packet_of({}), c) == arcos::CommandDecodeStatus::kEmpty);
}

SCENARIO("every integer argument survives encode, framing, decode") {
  arcos::PacketDecoder decoder;
  int checked = 0;
  for (std::int32_t v = -32767; v <= 32767; v += 97) {
    arcos::Frame f;
    REQUIRE(arcos::encode_int_command(Command::kRVel, v, f) == EncodeStatus::kOk);
    int packets = 0;
    arcos::DecodedCommand c;
    arcos::CommandDecodeStatus status = arcos::CommandDecodeStatus::kEmpty;
    decoder.feed(f.data(), f.size, 0.0, [&](const arcos::Packet& p) {
      ++packets;
      status = arcos::decode_command(p, c);
    });
    REQUIRE(packets == 1);
    REQUIRE(status == arcos::CommandDecodeStatus::kOk);
    REQUIRE(c.id == 21);
    REQUIRE(c.value == v);
    ++checked;
  }
  CHECK(checked == 676);
  CHECK(decoder.counters().dropped_bytes == 0);
}
