// The socket record against bytes written out by hand from the layout table in
// sensor_wire_format.hpp (magic, version, type, level, u32 LE sequence, u64 LE nanoseconds).

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>

#include "drivers/sensor/sensor_wire_format.hpp"

namespace wire = fidseek::drivers::wire;

namespace {

// Fired edge, sequence 0xA1B2C3D4, timestamp 0x0102030405060708 ns: every byte distinct, so a
// swapped or shifted field cannot pass.
constexpr std::array<std::uint8_t, 16> kFiredBytes = {
    0x53, 0x01, 0x01, 0x01, 0xD4, 0xC3, 0xB2, 0xA1, 0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01};
// Cleared edge, sequence 258 = 0x0102, at 1.5 s = 1 500 000 000 ns = 0x59682F00.
constexpr std::array<std::uint8_t, 16> kClearedBytes = {
    0x53, 0x01, 0x02, 0x00, 0x02, 0x01, 0x00, 0x00, 0x00, 0x2F, 0x68, 0x59, 0x00, 0x00, 0x00, 0x00};
// Line state: active, last edge 7, sampled at 3 ns.
constexpr std::array<std::uint8_t, 16> kStateBytes = {
    0x53, 0x01, 0x03, 0x01, 0x07, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};

wire::DecodeError decode_with_byte(std::size_t index, std::uint8_t value) {
  std::array<std::uint8_t, 16> bytes = kFiredBytes;
  bytes[index] = value;
  wire::Record record;
  return wire::decode(bytes.data(), bytes.size(), &record);
}

}  // namespace

SCENARIO("sensor records encode to the documented little-endian bytes", "[sensor][wire]") {
  GIVEN("a fired edge with every field byte distinct") {
    wire::Record record;
    record.type = wire::RecordType::kFired;
    record.active = true;
    record.sequence = 0xA1B2C3D4U;
    record.timestamp_ns = 0x0102030405060708ULL;
    THEN("the bytes are the hand-written ones") { CHECK(wire::encode(record) == kFiredBytes); }
  }
  GIVEN("a cleared edge at 1.5 s") {
    wire::Record record;
    record.type = wire::RecordType::kCleared;
    record.active = false;
    record.sequence = 258;
    record.timestamp_ns = 1500000000ULL;
    THEN("the bytes are the hand-written ones") { CHECK(wire::encode(record) == kClearedBytes); }
  }
  GIVEN("a line state record") {
    wire::Record record;
    record.type = wire::RecordType::kLineState;
    record.active = true;
    record.sequence = 7;
    record.timestamp_ns = 3;
    THEN("the bytes are the hand-written ones") { CHECK(wire::encode(record) == kStateBytes); }
  }
}

SCENARIO("sensor records decode from hand-written bytes", "[sensor][wire]") {
  wire::Record record;
  WHEN("the fired edge is decoded") {
    REQUIRE(wire::decode(kFiredBytes.data(), kFiredBytes.size(), &record) ==
            wire::DecodeError::kNone);
    THEN("every field comes back") {
      CHECK(record.type == wire::RecordType::kFired);
      CHECK(record.active);
      CHECK(record.sequence == 0xA1B2C3D4U);
      CHECK(record.timestamp_ns == 0x0102030405060708ULL);
    }
  }
  WHEN("the cleared edge is decoded") {
    REQUIRE(wire::decode(kClearedBytes.data(), kClearedBytes.size(), &record) ==
            wire::DecodeError::kNone);
    THEN("every field comes back") {
      CHECK(record.type == wire::RecordType::kCleared);
      CHECK_FALSE(record.active);
      CHECK(record.sequence == 258U);
      CHECK(record.timestamp_ns == 1500000000ULL);
    }
  }
  WHEN("the line state is decoded") {
    REQUIRE(wire::decode(kStateBytes.data(), kStateBytes.size(), &record) ==
            wire::DecodeError::kNone);
    THEN("every field comes back") {
      CHECK(record.type == wire::RecordType::kLineState);
      CHECK(record.active);
      CHECK(record.sequence == 7U);
      CHECK(record.timestamp_ns == 3U);
    }
  }
}

SCENARIO("malformed sensor records are rejected with the reason", "[sensor][wire]") {
  wire::Record record;
  record.sequence = 99;
  CHECK(wire::decode(kFiredBytes.data(), 15, &record) == wire::DecodeError::kWrongSize);
  CHECK(wire::decode(kFiredBytes.data(), 17, &record) == wire::DecodeError::kWrongSize);
  CHECK(decode_with_byte(0, 0x54) == wire::DecodeError::kBadMagic);
  CHECK(decode_with_byte(1, 0x02) == wire::DecodeError::kBadVersion);
  CHECK(decode_with_byte(2, 0x00) == wire::DecodeError::kUnknownType);
  CHECK(decode_with_byte(2, 0x04) == wire::DecodeError::kUnknownType);
  CHECK(decode_with_byte(3, 0x02) == wire::DecodeError::kBadLevel);
  // A fired edge that says the line is inactive afterwards.
  CHECK(decode_with_byte(3, 0x00) == wire::DecodeError::kLevelDisagreesWithType);
  // A cleared edge that says active.
  std::array<std::uint8_t, 16> cleared_active = kClearedBytes;
  cleared_active[3] = 0x01;
  CHECK(wire::decode(cleared_active.data(), 16, &record) ==
        wire::DecodeError::kLevelDisagreesWithType);
  THEN("a rejected record leaves the output untouched") { CHECK(record.sequence == 99U); }
}
