#include "drivers/pioneer/config_packet.hpp"

#include <cstdio>

#include "drivers/pioneer/arcos_protocol.hpp"
#include "drivers/pioneer/body_io.hpp"

namespace fidseek::drivers::arcos {

namespace {

// The field table once, in the manual's order (Pioneer 3 Operations Manual, ARCOS chapter,
// "CONFIGpac configuration SIP"; the AROS 1.6/1.7/1.8 and ARCOS additions at its end). `visit`
// is called with each field in turn and returns false to stop. Encoder and decoder both walk
// this table, so they cannot disagree about the order.
template <typename Config, typename Visit>
void for_each_field(Config& c, Visit&& visit) {
  // clang-format off
  static_cast<void>(
      visit(c.type) && visit(c.subtype) && visit(c.serial_number) && visit(c.four_motors) &&
      visit(c.rot_vel_top) && visit(c.trans_vel_top) && visit(c.rot_accel_top) &&
      visit(c.trans_accel_top) && visit(c.pwm_max) && visit(c.name) && visit(c.sip_cycle_ms) &&
      visit(c.host_baud) && visit(c.aux1_baud) && visit(c.has_gripper) && visit(c.front_sonar) &&
      visit(c.rear_sonar) && visit(c.low_battery) && visit(c.rev_count) && visit(c.watchdog_ms) &&
      visit(c.normal_mpacs) && visit(c.stall_val) && visit(c.stall_count) && visit(c.joy_vel) &&
      visit(c.joy_rot_vel) && visit(c.rot_vel_max) && visit(c.trans_vel_max) &&
      visit(c.rot_accel) && visit(c.rot_decel) && visit(c.rot_kp) && visit(c.rot_kv) &&
      visit(c.rot_ki) && visit(c.trans_accel) && visit(c.trans_decel) && visit(c.trans_kp) &&
      visit(c.trans_kv) && visit(c.trans_ki) &&
      // added in AROS 1.6 .. 1.8 and ARCOS
      visit(c.front_bumps) && visit(c.rear_bumps) && visit(c.has_charger) &&
      visit(c.sonar_cycle_ms) && visit(c.reset_baud) && visit(c.gyro_type) &&
      visit(c.drift_factor) && visit(c.aux2_baud) && visit(c.aux3_baud) && visit(c.ticks_mm) &&
      visit(c.shutdown_voltage) && visit(c.firmware_version));
  // clang-format on
}

class FieldDecoder {
 public:
  explicit FieldDecoder(BodyReader& r) : r_(r) {}
  bool operator()(std::uint8_t& v) { return take(1) && (v = r_.u8(), true); }
  bool operator()(std::uint16_t& v) { return take(2) && (v = r_.u16(), true); }
  bool operator()(std::int16_t& v) { return take(2) && (v = r_.s16(), true); }
  bool operator()(ConfigString& s) {
    if (r_.remaining() == 0) {
      return false;
    }
    if (!r_.string(s)) {
      string_too_long_ = true;
      return false;
    }
    ++fields_;
    return true;
  }
  [[nodiscard]] std::size_t fields() const { return fields_; }
  [[nodiscard]] bool string_too_long() const { return string_too_long_; }

 private:
  bool take(std::size_t n) {
    if (r_.remaining() < n) {
      return false;
    }
    ++fields_;
    return true;
  }
  BodyReader& r_;
  std::size_t fields_ = 0;
  bool string_too_long_ = false;
};

class FieldEncoder {
 public:
  explicit FieldEncoder(BodyWriter& w) : w_(w) {}
  bool operator()(const std::uint8_t& v) { return w_.u8(v), true; }
  bool operator()(const std::uint16_t& v) { return w_.u16(v), true; }
  bool operator()(const std::int16_t& v) { return w_.s16(v), true; }
  bool operator()(const ConfigString& s) { return w_.string(s), true; }

 private:
  BodyWriter& w_;
};

}  // namespace

const char* to_string(ConfigDecodeStatus status) {
  switch (status) {
    case ConfigDecodeStatus::kOk:
      return "ok";
    case ConfigDecodeStatus::kNotAConfigPacket:
      return "not a CONFIG packet";
    case ConfigDecodeStatus::kTruncated:
      return "CONFIG packet without type, subtype and serial number";
    case ConfigDecodeStatus::kStringTooLong:
      return "CONFIG packet string too long";
  }
  return "unknown CONFIG status";
}

void set_config_string(ConfigString& field, const char* text) {
  std::snprintf(field.data(), field.size(), "%s", text);
}

ConfigDecodeStatus decode_config_packet(const Packet& packet, ControllerConfig& out) {
  out = ControllerConfig{};
  if (packet.size == 0 || packet.body[0] != kConfigPacket) {
    return ConfigDecodeStatus::kNotAConfigPacket;
  }
  BodyReader r(packet.body.data() + 1, packet.size - 1);
  FieldDecoder decoder(r);
  for_each_field(out, decoder);
  if (decoder.string_too_long()) {
    return ConfigDecodeStatus::kStringTooLong;
  }
  out.fields = decoder.fields();
  out.unparsed_trailing_bytes = r.remaining();
  return out.fields >= kConfigRequiredFields ? ConfigDecodeStatus::kOk
                                             : ConfigDecodeStatus::kTruncated;
}

EncodeStatus encode_config_packet(const ControllerConfig& config, Frame& out) {
  out.size = 0;
  std::array<std::uint8_t, kMaxBodySize> body{};
  BodyWriter w(body);
  w.u8(kConfigPacket);
  FieldEncoder encoder(w);
  for_each_field(config, encoder);
  if (w.overflowed()) {
    return EncodeStatus::kBodyTooLong;
  }
  return frame_body(body.data(), w.size(), out);
}

}  // namespace fidseek::drivers::arcos
