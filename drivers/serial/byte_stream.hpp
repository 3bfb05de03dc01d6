#pragma once
// The byte stream a device client owns: open by name and baud, read with a timeout, write all or
// fail, close, and an error text that names the device. SerialPort (serial_port.hpp) is the one
// the robot runs, on real adapters and on the simulator's pseudo-terminals alike; the Pioneer and
// Cyton clients take another one only when a test or a tool hands it in (e.g. a fake that fails
// its writes). No member may allocate after open().

#include <cstddef>
#include <cstdint>

namespace fidseek::drivers {

class ByteStream {
 public:
  virtual ~ByteStream() = default;

  // Opens `device` at `baud` 8N1, closing whatever was open. False with last_error() set.
  [[nodiscard]] virtual bool open(const char* device, int baud) = 0;
  virtual void close() = 0;
  [[nodiscard]] virtual bool is_open() const = 0;
  // Waits up to timeout_ms for at least one byte (0: does not wait), then returns what is
  // available (at most n): the byte count, 0 on timeout, -1 on error (see last_error()).
  [[nodiscard]] virtual long read_some(std::uint8_t* buffer, std::size_t n,
                                       unsigned timeout_ms) = 0;
  // All n bytes within timeout_ms, or false (a partial write is an error, not a retry).
  [[nodiscard]] virtual bool write_all(const std::uint8_t* data, std::size_t n,
                                       unsigned timeout_ms) = 0;
  // Drops bytes received but not yet read.
  virtual void discard_input() = 0;
  // The last failure in words, naming the device and the system error.
  [[nodiscard]] virtual const char* last_error() const = 0;

 protected:
  ByteStream() = default;
  ByteStream(const ByteStream&) = default;
  ByteStream& operator=(const ByteStream&) = default;
};

}  // namespace fidseek::drivers
