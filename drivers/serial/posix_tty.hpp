#pragma once
// A serial line through plain POSIX termios, for the device paths libserialport 0.1.1 refuses:
// pseudo-terminals (the simulator's device emulators) have no entry under /sys/class/tty, and
// its sp_get_port_by_name() rejects them. Real adapters keep going through libserialport.
// Raw 8N1, no flow control; errors are returned as errno values, never thrown.

#include <cstddef>
#include <cstdint>

namespace fidseek::drivers {

class PosixTty {
 public:
  PosixTty() = default;
  ~PosixTty();
  PosixTty(const PosixTty&) = delete;
  PosixTty& operator=(const PosixTty&) = delete;

  // 0 on success, else the errno of the failing call.
  [[nodiscard]] int open(const char* device, int baud);
  void close();
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }
  [[nodiscard]] int set_baud(int baud);
  // Bytes read (0 on timeout), or -errno.
  [[nodiscard]] long read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms);
  // Bytes written before the timeout (all of them on success), or -errno.
  [[nodiscard]] long write_all(const std::uint8_t* data, std::size_t n, unsigned timeout_ms);
  void discard_input();
  [[nodiscard]] int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void adopt(int fd) {
    close();
    fd_ = fd;
  }

  // True when `device` is a pseudo-terminal slave (what the emulators hand out).
  [[nodiscard]] static bool is_pseudo_terminal(const char* device);

 private:
  int fd_ = -1;
};

}  // namespace fidseek::drivers
