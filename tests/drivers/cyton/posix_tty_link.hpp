#pragma once
// Test-only ByteStream over plain POSIX termios, so the client can be driven over the emulator's
// pseudo-terminal: libserialport 0.1.1 (behind SerialPort) refuses /dev/pts/N outright. Raw 8N1,
// poll() for timeouts, error text naming the device. Allocation-free after open().

#include <cstddef>
#include <cstdint>

#include "drivers/serial/byte_stream.hpp"

namespace fidseek::test {

class PosixTtyLink final : public drivers::ByteStream {
 public:
  PosixTtyLink() = default;
  ~PosixTtyLink() override;
  PosixTtyLink(const PosixTtyLink&) = delete;
  PosixTtyLink& operator=(const PosixTtyLink&) = delete;

  [[nodiscard]] bool open(const char* device, int baud) override;
  void close() override;
  [[nodiscard]] bool is_open() const override { return fd_ >= 0; }
  [[nodiscard]] long read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) override;
  [[nodiscard]] bool write_all(const std::uint8_t* data, std::size_t n,
                               unsigned timeout_ms) override;
  void discard_input() override;
  [[nodiscard]] const char* last_error() const override { return error_; }

 private:
  void set_error(const char* what, int error_number);

  int fd_ = -1;
  char device_[128] = {};
  char error_[192] = {};
};

}  // namespace fidseek::test
