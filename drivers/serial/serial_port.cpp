#include "drivers/serial/serial_port.hpp"

#include <libserialport.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

namespace fidseek::drivers {

SerialPort::~SerialPort() { close(); }

SerialPort::SerialPort(SerialPort&& other) noexcept : port_(std::exchange(other.port_, nullptr)) {
  tty_.adopt(other.tty_.release());
  std::memcpy(device_, other.device_, sizeof device_);
  std::memcpy(error_, other.error_, sizeof error_);
}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close();
    port_ = std::exchange(other.port_, nullptr);
    tty_.adopt(other.tty_.release());
    std::memcpy(device_, other.device_, sizeof device_);
    std::memcpy(error_, other.error_, sizeof error_);
  }
  return *this;
}

void SerialPort::set_error(const char* what) { set_error(what, errno); }

void SerialPort::set_error(const char* what, int saved_errno) {
  // libserialport keeps errno for SP_ERR_FAIL; sp_last_error_message allocates, strerror does not.
  // A message longer than the buffer is cut, never overrun.
  const int length = std::snprintf(error_, sizeof error_, "serial port %s: %s: %s",
                                   device_[0] ? device_ : "(none)", what,
                                   saved_errno != 0 ? std::strerror(saved_errno) : "unknown error");
  if (length < 0) {
    std::snprintf(error_, sizeof error_, "serial port: %s", what);
  }
}

bool SerialPort::open(const char* device, int baud) {
  close();
  std::snprintf(device_, sizeof device_, "%s", device);
  if (!open_line(device)) {
    return false;
  }
  // Both kinds of line get their rate the same way, so a refused rate reads the same.
  if (!set_baud(baud)) {
    close();
    return false;
  }
  error_[0] = '\0';
  return true;
}

bool SerialPort::open_line(const char* device) {
  errno = 0;
  sp_port* port = nullptr;
  if (sp_get_port_by_name(device, &port) != SP_OK) {
    if (PosixTty::is_pseudo_terminal(device)) {
      // Opened at a rate every termios has; open() then sets the one asked for.
      const int error = tty_.open(device, 9600);
      if (error != 0) {
        set_error("open failed", error);
        return false;
      }
      return true;
    }
    if (errno == 0) {
      errno = ENOENT;
    }
    set_error("no such port");
    return false;
  }
  errno = 0;
  if (sp_open(port, SP_MODE_READ_WRITE) != SP_OK) {
    set_error("open failed");
    sp_free_port(port);
    return false;
  }
  port_ = port;
  errno = 0;
  if (sp_set_bits(port_, 8) != SP_OK || sp_set_parity(port_, SP_PARITY_NONE) != SP_OK ||
      sp_set_stopbits(port_, 1) != SP_OK ||
      sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE) != SP_OK) {
    set_error("cannot configure 8N1 without flow control");
    close();
    return false;
  }
  return true;
}

void SerialPort::close() {
  tty_.close();
  if (port_ != nullptr) {
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
  }
}

bool SerialPort::set_baud(int baud) {
  if (tty_.is_open()) {
    const int error = tty_.set_baud(baud);
    if (error != 0) {
      char what[48];
      std::snprintf(what, sizeof what, "cannot set %d baud", baud);
      set_error(what, error);
    }
    return error == 0;
  }
  if (port_ == nullptr) {
    errno = EBADF;
    set_error("set baud on a closed port");
    return false;
  }
  errno = 0;
  if (sp_set_baudrate(port_, baud) != SP_OK) {
    char what[48];
    std::snprintf(what, sizeof what, "cannot set %d baud", baud);
    set_error(what);
    return false;
  }
  return true;
}

long SerialPort::read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) {
  if (tty_.is_open()) {
    const long got = tty_.read_some(buffer, n, timeout_ms);
    if (got < 0) {
      set_error("read failed", static_cast<int>(-got));
      return -1;
    }
    return got;
  }
  if (port_ == nullptr) {
    errno = EBADF;
    set_error("read on a closed port");
    return -1;
  }
  errno = 0;
  // libserialport reads a timeout of 0 as "wait forever": 0 here means "do not wait".
  const sp_return got = timeout_ms == 0 ? sp_nonblocking_read(port_, buffer, n)
                                        : sp_blocking_read_next(port_, buffer, n, timeout_ms);
  if (got < 0) {
    set_error("read failed");
    return -1;
  }
  return got;
}

bool SerialPort::write_all(const std::uint8_t* data, std::size_t n, unsigned timeout_ms) {
  if (tty_.is_open()) {
    const long sent = tty_.write_all(data, n, timeout_ms);
    if (sent < 0) {
      set_error("write failed", static_cast<int>(-sent));
      return false;
    }
    if (static_cast<std::size_t>(sent) != n) {
      set_error("write timed out before all bytes were sent", ETIMEDOUT);
      return false;
    }
    return true;
  }
  if (port_ == nullptr) {
    errno = EBADF;
    set_error("write on a closed port");
    return false;
  }
  errno = 0;
  const sp_return sent = sp_blocking_write(port_, data, n, timeout_ms);
  if (sent < 0) {
    set_error("write failed");
    return false;
  }
  if (static_cast<std::size_t>(sent) != n) {
    errno = ETIMEDOUT;
    set_error("write timed out before all bytes were sent");
    return false;
  }
  return true;
}

void SerialPort::discard_input() {
  tty_.discard_input();
  if (port_ != nullptr) {
    sp_flush(port_, SP_BUF_INPUT);
  }
}

}  // namespace fidseek::drivers
