#pragma once
// What a configuration may ask of the robot, beyond "a number of the right type": the second
// check after the TOML reader (config_file.cpp) has read the values. Each refusal names where
// the key came from (file:line:column, or the command-line option that set it), the key, the
// allowed range, what was found, and which limit it is:
//
//   fidseek.toml:88:13: key 'mission.speed_m_s': expected 0.01 to 0.03, found 1 (mission:
//   the console's run speeds, 1 to 3 cm/s, paper sec. 3)
//
// The limits, and the source of each:
//   Pioneer spec   baud 9600/19200/38400/57600/115200 (ARCOS HOSTBAUD 0..4,
//                  reference/pioneer-arcos.md); the controller's watchdog (2 s) bounds the loop's
//                  stall bound
//   servo spec     Dynamixel MX baud rates the serial driver can set; joint speed <= MX-28
//                  no-load 5.8 rad/s (reference/cyton-dynamixel.md); joint acceleration <= MX
//                  goal acceleration register 73 at its top, 254 x 8.583 deg/s^2 = 38 rad/s^2
//   mission        base speed 1 to 3 cm/s (the console's range and the paper's, sec. 3), settle
//                  time 0.01 to 1 s (a control cycle at least), spiral size (plan capacity),
//                  fiducial layout ordered along the track, unique, ahead of the start and inside
//                  the arm's reach (computed reach)
//   control        start-up timeout, run limit, stall bound, servo retries x reply time inside
//                  the stall bound (fidseek.example.toml says so)
//   devices        the base, the arm and the sensor on distinct paths
// Start-up only (allocates, throws ConfigError).

#include "algorithms/kinematics/reach.hpp"
#include "firmware/firmware_config.hpp"

namespace fidseek::firmware {

// Every limit that needs no kinematics. Throws ConfigError.
void check_config_limits(const FirmwareConfig& config);

// The fiducial layout against the arm's reach at the search height (computed by the mission):
// each fiducial must pass within the outer reach radius of the mount axis. Throws ConfigError.
void check_fiducial_reach(const FirmwareConfig& config, const kinematics::ReachLimits& reach);

// Where `key` ("mission.speed_m_s") came from, for a message: "file:line:column" when the file
// set it, the option when the command line did, else "file (default of key)".
[[nodiscard]] std::string key_source(const FirmwareConfig& config, const std::string& key);

}  // namespace fidseek::firmware
