#pragma once
// The byte transport the Cyton client talks through. On the robot it is SerialLink, a thin
// forwarder to drivers/serial's SerialPort (libserialport); a test or a tool may hand the client
// another link, e.g. one that opens a pseudo-terminal, which libserialport 0.1.1 refuses
// (sp_get_port_by_name needs /sys/class/tty/<name>, which /dev/pts/N does not have).

#include <cstddef>
#include <cstdint>

#include "drivers/serial/serial_port.hpp"

namespace fidseek::drivers::cyton {

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  // Same contracts as SerialPort's members of the same names.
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
  ByteLink() = default;
  ByteLink(const ByteLink&) = default;
  ByteLink& operator=(const ByteLink&) = default;
};

class SerialLink final : public ByteLink {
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

}  // namespace fidseek::drivers::cyton
