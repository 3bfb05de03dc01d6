#pragma once
// ArmDevice over the Cyton client (drivers/cyton): BULK_READ of the joints, SYNC_WRITE of goals
// and speeds. The mission's joint order and signs are the servos' (ids 0..6, the calibration of
// drivers/cyton/joint_calibration.hpp turns ticks into the kinematic model's radians).

#include <array>

#include "drivers/cyton/cyton_client.hpp"
#include "firmware/device_interfaces.hpp"

namespace fidseek::firmware {

class CytonArm final : public ArmDevice {
 public:
  // `link` as for CytonClient (null: its own serial port). Throws std::invalid_argument for a
  // bad configuration (start-up).
  explicit CytonArm(const drivers::cyton::CytonConfig& config, drivers::ByteStream* link = nullptr);

  // Start-up: open, scan and check the servos, torque on, one read. False with message() set.
  [[nodiscard]] bool connect();
  // Torque stays on (the arm holds its goal); the port is closed.
  void shutdown() { client_.close(); }

  [[nodiscard]] DeviceStatus read(ArmReading& reading) override;
  [[nodiscard]] DeviceStatus write_goal(const JointVector& goal, const JointVector& speed) override;
  [[nodiscard]] const char* message() const override { return message_.data(); }

  // Goals outside a joint's tick limits (clamped by the client) since start-up.
  [[nodiscard]] std::uint64_t clamped_goals() const { return clamped_goals_; }
  [[nodiscard]] const drivers::cyton::CytonClient& client() const { return client_; }
  // The servos found at connect(): ids, models, firmware versions.
  [[nodiscard]] const drivers::cyton::ScanResult& servos() const { return scan_; }

 private:
  [[nodiscard]] DeviceStatus fail(drivers::cyton::CytonStatus status, const char* what);

  drivers::cyton::CytonClient client_;
  drivers::cyton::ScanResult scan_{};
  drivers::cyton::ArmState state_{};
  drivers::cyton::GoalReport report_{};
  std::uint64_t clamped_goals_ = 0;
  std::array<char, drivers::cyton::CytonClient::kMaxErrorLength + 64> message_{};
};

}  // namespace fidseek::firmware
