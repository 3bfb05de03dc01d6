#pragma once
// What the emulated controller keeps in its FLASH: the CONFIG packet's values for a P3-DX
// (Pioneer 3 Operations Manual, ARCOS chapter, "CONFIGpac configuration SIP"; device units as
// the packet carries them). The tops are the emulated base's physical limits (MobileSim's p3dx
// model: 1.0 m/s, 1.74 rad/s ~ 100 deg/s, reference/pioneer-arcos.md "Physical"); the working
// values at power-up are what SETV/SETRV/SETA/SETRA then change. Numbers a real robot reports
// differently (serial number, PID gains, TicksMM, RevCount) are emulator defaults, not
// measurements.

#include <string>

#include "drivers/pioneer/config_packet.hpp"

namespace fidseek::sim {

// Type = robot class, Subtype = subclass; "p3dx-sh" (ARCOS, DistConvFactor 1.0) reports TicksMM,
// "p3dx" (P2OS, DistConvFactor 0.485) does not. Throws std::invalid_argument for another
// subclass.
[[nodiscard]] drivers::arcos::ControllerConfig p3dx_controller_config(
    const std::string& robot_class, const std::string& subclass, const std::string& name,
    const std::string& serial_number);

}  // namespace fidseek::sim
