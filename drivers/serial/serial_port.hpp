#pragma once
// RAII serial transport over libserialport: open by name and baud (8N1, no flow control), read
// with a timeout, write everything or fail. Errors are kept in a fixed buffer that names the port
// and the system error, so reconnecting from the control loop never allocates.
//
// Pseudo-terminals (the simulator's device emulators) go through plain termios instead
// (posix_tty.hpp): libserialport 0.1.1 looks every port up under /sys/class/tty, where they have
// no entry, and refuses them.
//
// SerialPort is the ByteStream (byte_stream.hpp) the device clients own by default.

#include <cstddef>
#include <cstdint>

#include "drivers/serial/byte_stream.hpp"
#include "drivers/serial/posix_tty.hpp"

struct sp_port;

namespace fidseek::drivers {

class SerialPort final : public ByteStream {
 public:
  static constexpr std::size_t kMaxErrorLength = 192;

  SerialPort() = default;
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;

  // Opens `device` (e.g. "/dev/ttyUSB0" or a pseudo-terminal) at `baud` 8N1. Closes any port
  // already open. Returns false and sets last_error() on failure.
  [[nodiscard]] bool open(const char* device, int baud) override;
  void close() override;
  [[nodiscard]] bool is_open() const override { return port_ != nullptr || tty_.is_open(); }
  // True when the port is a pseudo-terminal driven through termios rather than libserialport.
  [[nodiscard]] bool is_pseudo_terminal() const { return tty_.is_open(); }

  // Changes the baud rate of the open port (HOSTBAUD-style renegotiation).
  [[nodiscard]] bool set_baud(int baud);

  // Waits up to timeout_ms for at least one byte (0: does not wait), then returns what is
  // available (at most n).
  // Returns the byte count (0 on timeout) or -1 on error (port gone: see last_error()).
  [[nodiscard]] long read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) override;

  // Writes all n bytes within timeout_ms, or fails (partial writes are an error, not a retry).
  [[nodiscard]] bool write_all(const std::uint8_t* data, std::size_t n,
                               unsigned timeout_ms) override;

  // Drops bytes received but not yet read.
  void discard_input() override;

  [[nodiscard]] const char* device() const { return device_; }
  [[nodiscard]] const char* last_error() const override { return error_; }

 private:
  // Opens the line 8N1 without flow control: libserialport for adapters, termios for the
  // pseudo-terminals it refuses. The rate is left to open(). False with last_error() set.
  [[nodiscard]] bool open_line(const char* device);
  void set_error(const char* what);
  void set_error(const char* what, int error_number);

  sp_port* port_ = nullptr;
  PosixTty tty_;
  char device_[128] = {};
  char error_[kMaxErrorLength] = {};
};

}  // namespace fidseek::drivers
