#pragma once
// What the control loop sees of the photoelectric sensor, whichever input the configuration chose
// (GPIO line on the robot, Unix socket to the simulator): a non-blocking, allocation-free poll
// that returns the edges since the last call, the current level and a health state whose message
// names the device.

#include <cstddef>
#include <cstdint>

#include "drivers/sensor/sensor_edge.hpp"

namespace fidseek::drivers {

enum class SensorHealth : std::uint8_t {
  kOk,
  // The line has been active longer than the configured bound: a sensor stuck on (or a beam
  // parked on a reflector) must not count as endless hits. Clears on the next falling edge.
  kStuck,
  // No connection to the sensor endpoint (simulator input); the source keeps reconnecting.
  kDisconnected,
  // The device failed (GPIO chip missing, line busy, read error, protocol error); the source
  // retries opening it at its retry interval.
  kFault,
};

[[nodiscard]] constexpr const char* describe(SensorHealth health) {
  switch (health) {
    case SensorHealth::kOk:
      return "ok";
    case SensorHealth::kStuck:
      return "stuck on";
    case SensorHealth::kDisconnected:
      return "disconnected";
    case SensorHealth::kFault:
      return "fault";
  }
  return "unknown";
}

struct SensorPoll {
  // Edges written to edges_out, oldest first.
  std::size_t count = 0;
  // edges_out filled up before the source was drained: the rest come with the next poll.
  bool more_pending = false;
  // Line level after these edges; false whenever the level is unknown (not connected, fault).
  bool active = false;
  SensorHealth health = SensorHealth::kFault;

  // What the mission may take as "the beam is on a fiducial now": active and healthy. A stuck
  // line is active but not fired.
  [[nodiscard]] bool fired() const { return active && health == SensorHealth::kOk; }
};

class EdgeSource {
 public:
  EdgeSource() = default;
  virtual ~EdgeSource() = default;
  EdgeSource(const EdgeSource&) = delete;
  EdgeSource& operator=(const EdgeSource&) = delete;

  // Opens the device or makes the first connection attempt; `now_s` on CLOCK_MONOTONIC. Start-up
  // only (it may take a system call or two). False with message() set when it failed; poll()
  // keeps retrying either way.
  [[nodiscard]] virtual bool start(double now_s) = 0;

  // Writes at most `capacity` edges received since the last call into edges_out. Never blocks,
  // never allocates; reconnects or reopens at the retry interval when the device is gone.
  [[nodiscard]] virtual SensorPoll poll(SensorEdge* edges_out, std::size_t capacity,
                                        double now_s) = 0;

  // Why the health is not kOk, naming the device ("" when it is ok).
  [[nodiscard]] virtual const char* message() const = 0;

  // Edges the source knows it missed (sequence gaps), since construction.
  [[nodiscard]] virtual std::uint64_t lost_edges() const = 0;
};

}  // namespace fidseek::drivers
