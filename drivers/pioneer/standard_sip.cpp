#include "drivers/pioneer/standard_sip.hpp"

#include <array>

#include "drivers/pioneer/arcos_protocol.hpp"
#include "drivers/pioneer/body_io.hpp"

namespace fidseek::drivers::arcos {

namespace {

// Bytes from TYPE through COMPASS, then the sonar count.
constexpr std::size_t kFixedHeadSize = 20;
constexpr std::size_t kTailSize = 5;  // GRIP, ANPORT, ANALOG, DIGIN, DIGOUT

}  // namespace

const char* to_string(SipDecodeStatus status) {
  switch (status) {
    case SipDecodeStatus::kOk:
      return "ok";
    case SipDecodeStatus::kNotAStandardSip:
      return "not a standard SIP";
    case SipDecodeStatus::kTruncated:
      return "SIP truncated";
    case SipDecodeStatus::kTooManySonars:
      return "SIP sonar count above capacity";
  }
  return "unknown SIP status";
}

SipDecodeStatus decode_standard_sip(const Packet& packet, StandardSip& out) {
  out = StandardSip{};
  if (packet.size == 0 || !is_standard_sip_type(packet.body[0])) {
    return SipDecodeStatus::kNotAStandardSip;
  }
  BodyReader r(packet.body.data(), packet.size);
  if (r.remaining() < kFixedHeadSize) {
    return SipDecodeStatus::kTruncated;
  }
  out.type = r.u8();
  out.xpos = r.u16();
  out.ypos = r.u16();
  out.thpos = r.s16();
  out.left_vel = r.s16();
  out.right_vel = r.s16();
  out.battery = r.u8();
  out.stall_bump = r.u16();
  out.control = r.s16();
  out.flags = r.u16();
  out.compass = r.u8();
  const std::size_t sonar_count = r.u8();
  if (sonar_count > kMaxSonarReadings) {
    return SipDecodeStatus::kTooManySonars;
  }
  if (r.remaining() < sonar_count * 3 + kTailSize) {
    return SipDecodeStatus::kTruncated;
  }
  for (std::size_t i = 0; i < sonar_count; ++i) {
    SonarReading reading;
    reading.number = r.u8();
    reading.range_mm = r.u16();
    // Cannot overflow: sonar_count <= capacity was checked above.
    static_cast<void>(out.sonars.push_back(reading));
  }
  out.grip = r.u8();
  out.anport = r.u8();
  out.analog = r.u8();
  out.digin = r.u8();
  out.digout = r.u8();
  if (r.remaining() >= 2) {
    out.has_battery_x10 = true;
    out.battery_x10 = r.u16();
  }
  if (out.has_battery_x10 && r.remaining() >= 1) {
    out.has_charge_state = true;
    out.charge_state = r.u8();
  }
  if (out.has_charge_state && r.remaining() >= 2) {
    out.has_rot_vel = true;
    out.rot_vel = r.s16();
  }
  if (out.has_rot_vel && r.remaining() >= 2) {
    out.has_fault_flags = true;
    out.fault_flags = r.u16();
  }
  out.unparsed_trailing_bytes = r.remaining();
  return SipDecodeStatus::kOk;
}

EncodeStatus encode_standard_sip(const StandardSip& sip, Frame& out) {
  std::array<std::uint8_t, kMaxBodySize> body{};
  BodyWriter w(body);
  w.u8(sip.type);
  w.u16(sip.xpos);
  w.u16(sip.ypos);
  w.s16(sip.thpos);
  w.s16(sip.left_vel);
  w.s16(sip.right_vel);
  w.u8(sip.battery);
  w.u16(sip.stall_bump);
  w.s16(sip.control);
  w.u16(sip.flags);
  w.u8(sip.compass);
  w.u8(static_cast<std::uint8_t>(sip.sonars.size()));
  for (const SonarReading& s : sip.sonars) {
    w.u8(s.number);
    w.u16(s.range_mm);
  }
  w.u8(sip.grip);
  w.u8(sip.anport);
  w.u8(sip.analog);
  w.u8(sip.digin);
  w.u8(sip.digout);
  const bool fault = sip.has_fault_flags;
  const bool rot = fault || sip.has_rot_vel;
  const bool charge = rot || sip.has_charge_state;
  const bool battery = charge || sip.has_battery_x10;
  if (battery) {
    w.u16(sip.has_battery_x10 ? sip.battery_x10 : 0);
  }
  if (charge) {
    w.u8(sip.has_charge_state ? sip.charge_state : 0);
  }
  if (rot) {
    w.s16(sip.has_rot_vel ? sip.rot_vel : 0);
  }
  if (fault) {
    w.u16(sip.fault_flags);
  }
  if (w.overflowed()) {
    out.size = 0;
    return EncodeStatus::kBodyTooLong;
  }
  return frame_body(body.data(), w.size(), out);
}

}  // namespace fidseek::drivers::arcos
