// Protocol 1.0 encoders and parsers against reference bytes: reference/cyton-dynamixel.md
// (ping, its reply, the write example) and ROBOTIS e-manual examples (read, SYNC_WRITE,
// BULK_READ) whose checksums were re-derived by hand from CHK = ~(ID+LEN+INST+sum P) & 0xFF.

#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "drivers/cyton/protocol1_codec.hpp"
#include "tests/support/allocation_counter.hpp"

namespace p1 = fidseek::drivers::dynamixel::protocol1;

namespace {

std::vector<std::uint8_t> bytes_of(const p1::PacketBytes& packet) {
  return std::vector<std::uint8_t>(packet.begin(), packet.end());
}

}  // namespace

SCENARIO("protocol 1.0 requests match the reference bytes") {
  p1::PacketBytes out;
  GIVEN("a ping of id 1") {
    REQUIRE(p1::encode_ping(1, out) == p1::EncodeResult::kOk);
    THEN("it is FF FF 01 02 01 FB") {
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB});
    }
  }
  GIVEN("the reference write example (id 1, address 0x0C, data 64 AA)") {
    const std::uint8_t data[] = {0x64, 0xAA};
    REQUIRE(p1::encode_write(1, 0x0C, data, 2, out) == p1::EncodeResult::kOk);
    THEN("it is FF FF 01 05 03 0C 64 AA DC") {
      REQUIRE(bytes_of(out) ==
              std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC});
    }
  }
  GIVEN("a read of the temperature (address 0x2B, 1 byte) of id 1") {
    REQUIRE(p1::encode_read(1, 0x2B, 1, out) == p1::EncodeResult::kOk);
    THEN("it is FF FF 01 04 02 2B 01 CC") {
      REQUIRE(bytes_of(out) ==
              std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC});
    }
  }
  GIVEN("a SYNC_WRITE of goal position and speed (address 0x1E, L = 4) to ids 0..3") {
    const std::uint8_t ids[] = {0, 1, 2, 3};
    const std::uint8_t data[] = {0x10, 0x00, 0x50, 0x01, 0x20, 0x02, 0x60, 0x03,
                                 0x30, 0x00, 0x70, 0x01, 0x20, 0x02, 0x80, 0x03};
    REQUIRE(p1::encode_sync_write(0x1E, 4, ids, data, 4, out) == p1::EncodeResult::kOk);
    THEN("LEN = (L + 1) n + 4 = 24 and the bytes are the e-manual's") {
      REQUIRE(out[3] == (4 + 1) * 4 + 4);
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0xFE, 0x18, 0x83, 0x1E, 0x04,
                                                         0x00, 0x10, 0x00, 0x50, 0x01, 0x01, 0x20,
                                                         0x02, 0x60, 0x03, 0x02, 0x30, 0x00, 0x70,
                                                         0x01, 0x03, 0x20, 0x02, 0x80, 0x03, 0x12});
    }
  }
  GIVEN("a BULK_READ of 2 bytes at 0x1E of id 1 and 2 bytes at 0x24 of id 2") {
    const p1::BulkReadItem items[] = {{1, 0x1E, 2}, {2, 0x24, 2}};
    REQUIRE(p1::encode_bulk_read(items, 2, out) == p1::EncodeResult::kOk);
    THEN("LEN = 3 n + 3 = 9 and the bytes are FF FF FE 09 92 00 02 01 1E 02 02 24 1D") {
      REQUIRE(out[3] == 3 * 2 + 3);
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0xFE, 0x09, 0x92, 0x00, 0x02,
                                                         0x01, 0x1E, 0x02, 0x02, 0x24, 0x1D});
    }
  }
}

SCENARIO("SYNC_WRITE and BULK_READ sizes follow the reference formulas for the whole arm") {
  p1::PacketBytes out;
  GIVEN("seven joints, goal position + moving speed (L = 4)") {
    const std::uint8_t ids[] = {0, 1, 2, 3, 4, 5, 6};
    const std::uint8_t data[28] = {};
    REQUIRE(p1::encode_sync_write(30, 4, ids, data, 7, out) == p1::EncodeResult::kOk);
    THEN("LEN = (4 + 1) 7 + 4 = 39 and the packet is LEN + 4 bytes") {
      REQUIRE(out[3] == 39);
      REQUIRE(out.size() == 43);
    }
  }
  GIVEN("seven joints, 6 bytes from present position") {
    p1::BulkReadItem items[7];
    for (std::uint8_t j = 0; j < 7; ++j) {
      items[j] = p1::BulkReadItem{j, 36, 6};
    }
    REQUIRE(p1::encode_bulk_read(items, 7, out) == p1::EncodeResult::kOk);
    THEN("LEN = 3 x 7 + 3 = 24 and the packet is 28 bytes") {
      REQUIRE(out[3] == 24);
      REQUIRE(out.size() == 28);
    }
  }
}

SCENARIO("status packets encode like the reference reply") {
  p1::PacketBytes out;
  WHEN("id 1 answers a ping without error") {
    REQUIRE(p1::encode_status(1, 0x00, nullptr, 0, out) == p1::EncodeResult::kOk);
    THEN("the bytes are FF FF 01 02 00 FC") {
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC});
    }
  }
  WHEN("id 1 reports overload (bit 5) with one data byte 0x20") {
    const std::uint8_t data[] = {0x20};
    REQUIRE(p1::encode_status(1, 0x20, data, 1, out) == p1::EncodeResult::kOk);
    THEN("CHK = ~(01 + 03 + 20 + 20) = ~0x44 = 0xBB") {
      REQUIRE(bytes_of(out) == std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x03, 0x20, 0x20, 0xBB});
    }
  }
}

SCENARIO("encoders refuse what the bus cannot carry") {
  p1::PacketBytes out;
  const std::uint8_t data[300] = {};
  THEN("id 0xFF, a broadcast read, zero lengths and oversize packets are refused") {
    REQUIRE(p1::encode_ping(0xFF, out) == p1::EncodeResult::kInvalidId);
    REQUIRE(p1::encode_read(0xFE, 36, 2, out) == p1::EncodeResult::kInvalidId);
    REQUIRE(p1::encode_read(1, 36, 0, out) == p1::EncodeResult::kInvalidArgument);
    REQUIRE(p1::encode_write(1, 30, data, 0, out) == p1::EncodeResult::kInvalidArgument);
    REQUIRE(p1::encode_write(1, 30, data, 253, out) == p1::EncodeResult::kTooLong);
    REQUIRE(p1::encode_status(0xFE, 0, nullptr, 0, out) == p1::EncodeResult::kInvalidId);
    REQUIRE(out.empty());
  }
  THEN("the largest write (252 data bytes, LEN 255) still fits") {
    REQUIRE(p1::encode_write(1, 30, data, 252, out) == p1::EncodeResult::kOk);
    REQUIRE(out.size() == 259);
    REQUIRE(out[3] == 255);
  }
  THEN("a SYNC_WRITE that overflows LEN is refused, not cut") {
    std::uint8_t ids[60];
    for (std::uint8_t i = 0; i < 60; ++i) {
      ids[i] = i;
    }
    // (4 + 1) x 50 + 2 = 252 parameters fit; (4 + 1) x 51 + 2 = 257 do not.
    REQUIRE(p1::encode_sync_write(30, 4, ids, data, 50, out) == p1::EncodeResult::kOk);
    REQUIRE(p1::encode_sync_write(30, 4, ids, data, 51, out) == p1::EncodeResult::kTooLong);
  }
}

SCENARIO("request parsers read back what the encoders wrote") {
  p1::Packet packet;
  packet.id = 0xFE;
  GIVEN("a SYNC_WRITE to ids 4 and 9 of two bytes at 30") {
    packet.code = 0x83;
    for (const std::uint8_t b : {30, 2, 4, 0x11, 0x22, 9, 0x33, 0x44}) {
      REQUIRE(packet.params.push_back(b));
    }
    p1::SyncWriteRequest sync;
    REQUIRE(p1::parse_sync_write(packet, sync));
    THEN("each servo gets its own bytes") {
      REQUIRE(sync.address == 30);
      REQUIRE(sync.count == 2);
      REQUIRE(sync.id(0) == 4);
      REQUIRE(sync.data(0)[0] == 0x11);
      REQUIRE(sync.data(0)[1] == 0x22);
      REQUIRE(sync.id(1) == 9);
      REQUIRE(sync.data(1)[1] == 0x44);
    }
    AND_WHEN("one byte is missing") {
      packet.params.pop_back();
      THEN("the shape is rejected") { REQUIRE_FALSE(p1::parse_sync_write(packet, sync)); }
    }
  }
  GIVEN("a BULK_READ list [len 6, id 2, addr 36], [len 2, id 5, addr 0]") {
    packet.code = 0x92;
    for (const std::uint8_t b : {0, 6, 2, 36, 2, 5, 0}) {
      REQUIRE(packet.params.push_back(b));
    }
    p1::BulkReadRequest bulk;
    REQUIRE(p1::parse_bulk_read(packet, bulk));
    THEN("the items come out in list order") {
      REQUIRE(bulk.items.size() == 2);
      REQUIRE(bulk.items[0].id == 2);
      REQUIRE(bulk.items[0].address == 36);
      REQUIRE(bulk.items[0].length == 6);
      REQUIRE(bulk.items[1].id == 5);
      REQUIRE(bulk.items[1].length == 2);
    }
  }
  GIVEN("a READ with three parameters") {
    packet.id = 1;
    packet.code = 0x02;
    for (const std::uint8_t b : {36, 2, 0}) {
      REQUIRE(packet.params.push_back(b));
    }
    p1::ReadRequest read;
    THEN("it is not a READ") { REQUIRE_FALSE(p1::parse_read(packet, read)); }
  }
}

SCENARIO("encoding does not allocate") {
  p1::PacketBytes out;
  const std::uint8_t ids[] = {0, 1, 2, 3, 4, 5, 6};
  const std::uint8_t data[28] = {};
  const p1::BulkReadItem items[] = {{0, 36, 6}, {1, 36, 6}, {2, 36, 6}};
  bool ok = true;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    ok = ok && p1::encode_ping(3, out) == p1::EncodeResult::kOk;
    ok = ok && p1::encode_read(3, 36, 6, out) == p1::EncodeResult::kOk;
    ok = ok && p1::encode_sync_write(30, 4, ids, data, 7, out) == p1::EncodeResult::kOk;
    ok = ok && p1::encode_bulk_read(items, 3, out) == p1::EncodeResult::kOk;
  });
  REQUIRE(ok);
  REQUIRE(allocations == 0);
}
