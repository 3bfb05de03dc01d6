#pragma once
// The byte stream the Pioneer client talks through. On the robot it is SerialPortTransport, a
// forwarder to drivers/serial's SerialPort (libserialport). libserialport 0.1.1 refuses
// pseudo-terminals (sp_get_port_by_name needs /sys/class/tty/<name>, which /dev/pts/N lacks), so
// a test or a software-in-the-loop tool can hand the client another transport.

#include <cstddef>
#include <cstdint>

#include "drivers/serial/serial_port.hpp"

namespace fidseek::drivers {

class ByteTransport {
 public:
  virtual ~ByteTransport() = default;
  // Same contracts as SerialPort's members of the same names; no heap after open().
  [[nodiscard]] virtual bool open(const char* device, int baud) = 0;
  virtual void close() = 0;
  [[nodiscard]] virtual bool is_open() const = 0;
  [[nodiscard]] virtual long read_some(std::uint8_t* buffer, std::size_t n,
                                       unsigned timeout_ms) = 0;
  [[nodiscard]] virtual bool write_all(const std::uint8_t* data, std::size_t n,
                                       unsigned timeout_ms) = 0;
  virtual void discard_input() = 0;
  // Names the device and the system error.
  [[nodiscard]] virtual const char* last_error() const = 0;

 protected:
  ByteTransport() = default;
  ByteTransport(const ByteTransport&) = default;
  ByteTransport& operator=(const ByteTransport&) = default;
};

class SerialPortTransport final : public ByteTransport {
 public:
  [[nodiscard]] bool open(const char* device, int baud) override {
    return port_.open(device, baud);
  }
  void close() override { port_.close(); }
  [[nodiscard]] bool is_open() const override { return port_.is_open(); }
  [[nodiscard]] long read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) override {
    return port_.read_some(buffer, n, timeout_ms);
  }
  [[nodiscard]] bool write_all(const std::uint8_t* data, std::size_t n,
                               unsigned timeout_ms) override {
    return port_.write_all(data, n, timeout_ms);
  }
  void discard_input() override { port_.discard_input(); }
  [[nodiscard]] const char* last_error() const override { return port_.last_error(); }

 private:
  SerialPort port_;
};

}  // namespace fidseek::drivers
