#pragma once
// Device units of the Pioneer protocol and the named conversions to and from SI. Device units
// (mm, deg, 0.1 V, controller position/angle units) exist only on the codec side of these
// functions (reference/pioneer-arcos.md, "Standard SIP" conversion factors).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "algorithms/common/angle.hpp"

namespace fidseek::drivers::arcos {

// AngleConvFactor: 2 pi / 4096 rad per THPOS unit (reference: 0.001534).
inline constexpr double kAngleRadPerUnit = 2.0 * kPi / 4096.0;
inline constexpr std::int32_t kAngleUnitsPerTurn = 4096;
// VelConvFactor 1.0: wheel velocities in mm/s.
inline constexpr double kVelMmPerSecondPerUnit = 1.0;

// Factors that depend on the controller, chosen from the SYNC2 subclass.
struct ConversionFactors {
  double distance_mm_per_unit = 1.0;  // DistConvFactor
  double velocity_mm_s_per_unit = kVelMmPerSecondPerUnit;
  double angle_rad_per_unit = kAngleRadPerUnit;
  // Wheel track used to derive the rotational velocity from the wheel speeds,
  // w = (v_right - v_left) / track. 0.357 m lies in the reference's 0.32-0.36 m range; measure it
  // on the robot.
  double track_m = 0.357;
};

// DistConvFactor by subclass: "p3dx-sh" (AROS/ARCOS) 1.0 mm/unit, "p3dx" (P2OS) 0.485 mm/unit.
// Unknown subclasses have no factor: the caller must configure one rather than guess.
[[nodiscard]] inline std::optional<ConversionFactors> factors_for_subclass(const char* subclass) {
  ConversionFactors f;
  if (std::strcmp(subclass, "p3dx-sh") == 0) {
    f.distance_mm_per_unit = 1.0;
    return f;
  }
  if (std::strcmp(subclass, "p3dx") == 0) {
    f.distance_mm_per_unit = 0.485;
    return f;
  }
  return std::nullopt;
}

[[nodiscard]] constexpr double mm_to_m(double mm) { return mm * 1e-3; }
[[nodiscard]] constexpr double m_to_mm(double m) { return m * 1e3; }
[[nodiscard]] constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
[[nodiscard]] constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
[[nodiscard]] constexpr double decivolts_to_volts(double dv) { return dv * 0.1; }

// XPOS/YPOS (already unwrapped, in controller units) -> metres.
[[nodiscard]] constexpr double position_units_to_m(std::int64_t units, const ConversionFactors& f) {
  return mm_to_m(static_cast<double>(units) * f.distance_mm_per_unit);
}
// Metres -> controller position units (rounded), before the 15-bit wrap.
[[nodiscard]] inline std::int64_t m_to_position_units(double m, const ConversionFactors& f) {
  return std::llround(m_to_mm(m) / f.distance_mm_per_unit);
}
// THPOS -> heading in (-pi, pi].
[[nodiscard]] inline double angle_units_to_rad(std::int32_t units, const ConversionFactors& f) {
  return wrap_angle(static_cast<double>(units) * f.angle_rad_per_unit);
}
// Heading -> THPOS in 0..4095.
[[nodiscard]] inline std::int16_t rad_to_angle_units(double rad, const ConversionFactors& f) {
  long units = std::lround(rad / f.angle_rad_per_unit) % kAngleUnitsPerTurn;
  if (units < 0) {
    units += kAngleUnitsPerTurn;
  }
  return static_cast<std::int16_t>(units);
}
// Wheel velocity (L VEL, R VEL) -> m/s.
[[nodiscard]] constexpr double wheel_units_to_m_s(std::int32_t units, const ConversionFactors& f) {
  return mm_to_m(static_cast<double>(units) * f.velocity_mm_s_per_unit);
}
[[nodiscard]] inline std::int32_t m_s_to_wheel_units(double m_s, const ConversionFactors& f) {
  return static_cast<std::int32_t>(std::lround(m_to_mm(m_s) / f.velocity_mm_s_per_unit));
}

// Command arguments (reference "Motion commands"): VEL in mm/s, RVEL in deg/s, HEAD 0..359 deg.
[[nodiscard]] inline std::int32_t m_s_to_vel_argument(double m_s) {
  return static_cast<std::int32_t>(std::lround(m_to_mm(m_s)));
}
[[nodiscard]] inline std::int32_t rad_s_to_rvel_argument(double rad_s) {
  return static_cast<std::int32_t>(std::lround(rad_to_deg(rad_s)));
}
[[nodiscard]] inline std::int32_t rad_to_head_argument(double rad) {
  long deg = std::lround(rad_to_deg(rad)) % 360;
  if (deg < 0) {
    deg += 360;
  }
  return static_cast<std::int32_t>(deg);
}
// SETV (mm/s), SETRV (deg/s), SETA (mm/s^2), SETRA (deg/s^2) arguments and the CONFIG packet's
// limits in the same units.
[[nodiscard]] inline std::int32_t m_s2_to_seta_argument(double m_s2) {
  return static_cast<std::int32_t>(std::lround(m_to_mm(m_s2)));
}
[[nodiscard]] inline std::int32_t rad_s2_to_setra_argument(double rad_s2) {
  return static_cast<std::int32_t>(std::lround(rad_to_deg(rad_s2)));
}
[[nodiscard]] constexpr double mm_s2_to_m_s2(std::int32_t mm_s2) {
  return mm_to_m(static_cast<double>(mm_s2));
}
[[nodiscard]] constexpr double deg_s2_to_rad_s2(std::int32_t deg_s2) {
  return deg_to_rad(static_cast<double>(deg_s2));
}
[[nodiscard]] constexpr double vel_argument_to_m_s(std::int32_t mm_s) {
  return mm_to_m(static_cast<double>(mm_s));
}
[[nodiscard]] constexpr double rvel_argument_to_rad_s(std::int32_t deg_s) {
  return deg_to_rad(static_cast<double>(deg_s));
}
[[nodiscard]] constexpr double head_argument_to_rad(std::int32_t deg) {
  return deg_to_rad(static_cast<double>(deg));
}

}  // namespace fidseek::drivers::arcos
