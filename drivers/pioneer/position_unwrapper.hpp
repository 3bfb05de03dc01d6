#pragma once
// Unwraps the 15-bit XPOS/YPOS counters of the SIP (reference/pioneer-arcos.md, "15-bit wrap"):
// take v & 0x7FFF, delta d from the last sample; if d > 0x1000 subtract 0x8000, if d < -0x1000
// add 0x8000. The first sample after a reset is read as a signed 15-bit value (0x4000..0x7FFF are
// negative), so a base that backed up slightly from its origin starts at a small negative
// position rather than near +32 m.

#include <cstdint>

namespace fidseek::drivers::arcos {

class PositionUnwrapper {
 public:
  static constexpr std::int32_t kMask = 0x7FFF;
  static constexpr std::int32_t kModulus = 0x8000;
  static constexpr std::int32_t kMaxStep = 0x1000;

  // Returns the unwrapped position in controller units.
  std::int64_t update(std::uint16_t raw) {
    const std::int32_t v = raw & kMask;
    if (!has_sample_) {
      accumulated_ = v >= kModulus / 2 ? v - kModulus : v;
      has_sample_ = true;
    } else {
      std::int32_t d = v - last_;
      if (d > kMaxStep) {
        d -= kModulus;
      } else if (d < -kMaxStep) {
        d += kModulus;
      }
      accumulated_ += d;
    }
    last_ = v;
    return accumulated_;
  }

  void reset() { has_sample_ = false; }
  [[nodiscard]] bool has_sample() const { return has_sample_; }

 private:
  bool has_sample_ = false;
  std::int32_t last_ = 0;
  std::int64_t accumulated_ = 0;
};

}  // namespace fidseek::drivers::arcos
