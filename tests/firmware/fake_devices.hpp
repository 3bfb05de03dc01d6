#pragma once
// Devices for driving the control loop without hardware. Each records what it was asked, in a
// fixed-size call log, and never allocates after construction.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>

#include "drivers/sensor/edge_source.hpp"
#include "firmware/device_interfaces.hpp"
#include "firmware/record_sink.hpp"

namespace fidseek::test {

using firmware::DeviceStatus;
using firmware::JointVector;

// Order of device calls across all fakes: 'U' base update, 'D' drive, 'S' stop, 'E' e-stop,
// 'R' arm read, 'W' arm write, 'P' sensor poll.
class CallLog {
 public:
  void add(char c) {
    if (count_ < calls_.size() - 1) {
      calls_[count_++] = c;
    }
  }
  [[nodiscard]] std::string text() const { return std::string(calls_.data(), count_); }
  void clear() { count_ = 0; }

 private:
  std::array<char, 65536> calls_{};
  std::size_t count_ = 0;
};

// A base that drives exactly as commanded (odometry = integral of the commanded speed).
class FakeBase final : public firmware::BaseDevice {
 public:
  explicit FakeBase(CallLog& calls) : calls_(calls) {}

  firmware::BaseReading update(double now_s) override {
    calls_.add('U');
    if (has_time_) {
      reading_.x += speed_ * std::cos(heading_) * (now_s - last_);
      reading_.y += speed_ * std::sin(heading_) * (now_s - last_);
    }
    has_time_ = true;
    last_ = now_s;
    reading_.speed = speed_;
    reading_.heading = heading_;
    reading_.has_odometry = true;
    // The controller's e-stop flag: its button, or a SIP that answers our E_STOP at once.
    reading_.e_stopped = controller_e_stop || (answer_e_stop_at_once && emergency_stops > 0);
    reading_.fault = fail_update || reading_.e_stopped;
    return reading_;
  }
  DeviceStatus drive(double speed_m_s, double heading_rad) override {
    calls_.add('D');
    ++drives;
    speed_ = speed_m_s;
    heading_ = heading_rad;
    last_speed = speed_m_s;
    last_heading = heading_rad;
    return DeviceStatus::kOk;
  }
  DeviceStatus stop() override {
    calls_.add('S');
    ++stops;
    if (fail_stop) {
      return DeviceStatus::kFault;
    }
    speed_ = 0.0;
    return DeviceStatus::kOk;
  }
  DeviceStatus emergency_stop() override {
    calls_.add('E');
    ++emergency_stops;
    speed_ = 0.0;
    return DeviceStatus::kOk;
  }
  const char* message() const override {
    return fail_update          ? "fake base: link lost"
           : reading_.e_stopped ? "fake base: the controller reports its e-stop"
                                : "";
  }
  bool stopped_at_link_loss() const override { return stop_sent_at_link_loss; }

  // Puts the base at a pose of its odometric frame.
  void place(double x, double y) {
    reading_.x = x;
    reading_.y = y;
  }
  [[nodiscard]] double speed() const { return speed_; }

  bool fail_update = false;
  bool fail_stop = false;               // stop() cannot reach the base (its port is closed)
  bool controller_e_stop = false;       // the e-stop button on the robot is pressed
  bool answer_e_stop_at_once = false;   // the SIP saying so comes in the cycle that sent E_STOP
  bool stop_sent_at_link_loss = false;  // the client sent STOP + CLOSE before closing the port
  int drives = 0;
  int stops = 0;
  int emergency_stops = 0;
  double last_speed = -1.0;
  double last_heading = -1.0;

 private:
  CallLog& calls_;
  firmware::BaseReading reading_{};
  bool has_time_ = false;
  double last_ = 0.0;
  double speed_ = 0.0;
  double heading_ = 0.0;
};

// An arm whose joints jump to each goal written.
class FakeArm final : public firmware::ArmDevice {
 public:
  explicit FakeArm(CallLog& calls) : calls_(calls) {}

  DeviceStatus read(firmware::ArmReading& reading) override {
    calls_.add('R');
    if (fail_read) {
      return DeviceStatus::kFault;
    }
    reading.joints = joints;
    return DeviceStatus::kOk;
  }
  DeviceStatus write_goal(const JointVector& goal, const JointVector& speed) override {
    calls_.add('W');
    ++writes;
    if (fail_write) {
      return DeviceStatus::kFault;
    }
    last_goal = goal;
    last_speed = speed;
    joints = goal;
    return DeviceStatus::kOk;
  }
  const char* message() const override { return fail_read ? "fake arm: elbow_pitch overload" : ""; }

  JointVector joints = JointVector::Zero();
  JointVector last_goal = JointVector::Constant(-9.0);
  JointVector last_speed = JointVector::Zero();
  bool fail_read = false;
  bool fail_write = false;
  int writes = 0;

 private:
  CallLog& calls_;
};

// A sensor line with scripted edges and health.
class FakeSensor final : public drivers::EdgeSource {
 public:
  explicit FakeSensor(CallLog& calls) : calls_(calls) {}

  bool start(double) override { return true; }
  drivers::SensorPoll poll(drivers::SensorEdge* out, std::size_t capacity, double) override {
    calls_.add('P');
    drivers::SensorPoll p;
    for (std::size_t k = 0; k < pending_ && k < capacity; ++k) {
      out[k] = edges_[k];
      level = drivers::active_after(edges_[k].kind);
      ++p.count;
    }
    pending_ = 0;
    p.active = level;
    p.health = health;
    return p;
  }
  const char* message() const override {
    return health == drivers::SensorHealth::kOk ? ""
                                                : "fake sensor: the server closed the connection";
  }
  std::uint64_t lost_edges() const override { return 0; }

  void add_edge(drivers::EdgeKind kind, double time_s) {
    edges_[pending_++] = drivers::SensorEdge{kind, time_s, ++sequence_};
  }

  drivers::SensorHealth health = drivers::SensorHealth::kOk;
  bool level = false;

 private:
  CallLog& calls_;
  std::array<drivers::SensorEdge, 16> edges_{};
  std::size_t pending_ = 0;
  std::uint32_t sequence_ = 0;
};

// Records kept in memory (a fixed buffer allocated once).
class MemorySink final : public firmware::RecordSink {
 public:
  MemorySink() : buffer_(new char[kCapacity]) {}

  bool write(const char* line, std::size_t length, bool durable) override {
    if (used_ + length > kCapacity) {
      return false;
    }
    std::memcpy(buffer_.get() + used_, line, length);
    used_ += length;
    if (durable) {
      ++durable_lines;
    }
    return true;
  }
  [[nodiscard]] std::string text() const { return std::string(buffer_.get(), used_); }
  // How many lines start with `kind` (e.g. 'I', 'E', 'F').
  [[nodiscard]] int count(char kind) const {
    int n = 0;
    for (std::size_t i = 0; i < used_; ++i) {
      if ((i == 0 || buffer_[i - 1] == '\n') && buffer_[i] == kind) {
        ++n;
      }
    }
    return n;
  }
  int durable_lines = 0;

 private:
  static constexpr std::size_t kCapacity = 8U << 20U;
  std::unique_ptr<char[]> buffer_;
  std::size_t used_ = 0;
};

}  // namespace fidseek::test
