#pragma once
// BaseDevice over the Pioneer 3-DX client (drivers/pioneer): the robot's base as the control
// loop sees it. A fault is anything after which the base cannot be trusted to do what the
// mission asked: the link lost or the port failing (the client's supervision), a STOP the
// client sent because the host stalled, the controller's e-stop, a stalled wheel.

#include <array>

#include "drivers/pioneer/pioneer_client.hpp"
#include "firmware/device_interfaces.hpp"
#include "firmware/firmware_config.hpp"

namespace fidseek::firmware {

[[nodiscard]] drivers::PioneerConfig pioneer_client_config(const PioneerPortConfig& port);

class PioneerBase final : public BaseDevice {
 public:
  // `stream` as for PioneerClient (null: its own serial port).
  explicit PioneerBase(const PioneerPortConfig& port, drivers::ByteStream* stream = nullptr);

  // Start-up: connects (SYNC, OPEN, ENABLE), resets the odometry (SETO) and waits for SIPs
  // after it, stepping the client every 10 ms for at most timeout_s. False with message() set.
  [[nodiscard]] bool connect(double timeout_s);
  // Before a further run: motors on (they are off after an e-stop), SETO, fresh SIPs. Same
  // waiting and failure reporting as connect().
  [[nodiscard]] bool prepare_run(double timeout_s);
  // The e-stop latch: motors off now (ENABLE 0 if the session is open) and no ENABLE on any
  // reconnect, until reset_emergency_stop(). prepare_run() refuses while latched.
  void latch_motors_off();
  // The operator's reset: ENABLE 1 (the controller clears its e-stop flag) and reconnects may
  // enable again. Sends no motion command: the base stays where it is. False when the
  // session is not open (the latch is released anyway; the next connect enables).
  [[nodiscard]] bool reset_emergency_stop();
  [[nodiscard]] bool motors_latched_off() const { return latched_off_; }
  // STOP, CLOSE, port closed.
  void shutdown() { client_.shutdown(); }

  [[nodiscard]] BaseReading update(double now_s) override;
  [[nodiscard]] DeviceStatus drive(double speed_m_s, double heading_rad) override;
  [[nodiscard]] DeviceStatus stop() override;
  [[nodiscard]] DeviceStatus emergency_stop() override;
  [[nodiscard]] const char* message() const override { return message_.data(); }
  [[nodiscard]] bool stopped_at_link_loss() const override {
    return !client_.connected() && client_.stop_sent_at_fault();
  }

  [[nodiscard]] const drivers::PioneerClient& client() const { return client_; }

 private:
  [[nodiscard]] DeviceStatus check(drivers::CommandStatus status, const char* what);
  // Steps the client every 10 ms until connected, then SETO and SIPs after it.
  [[nodiscard]] bool wait_for_odometry(double timeout_s, bool enable_first);

  drivers::PioneerClient client_;
  bool latched_off_ = false;
  std::array<char, drivers::PioneerClient::kMaxErrorLength + 64> message_{};
};

}  // namespace fidseek::firmware
