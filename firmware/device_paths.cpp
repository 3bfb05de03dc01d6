#include "firmware/device_paths.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fidseek::firmware {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISREG(mode)) {
    return "a regular file";
  }
  if (S_ISDIR(mode)) {
    return "a directory";
  }
  if (S_ISFIFO(mode)) {
    return "a FIFO";
  }
  if (S_ISSOCK(mode)) {
    return "a socket";
  }
  if (S_ISBLK(mode)) {
    return "a block device";
  }
  if (S_ISCHR(mode)) {
    return "a character device";
  }
  return "not a device";
}

// A character device that is not a terminal (/dev/null, /dev/zero): open it without waiting
// and ask isatty.
bool is_terminal(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    return true;  // cannot tell: the port's own open reports it
  }
  const bool tty = ::isatty(fd) == 1;
  ::close(fd);
  return tty;
}

}  // namespace

std::string permanent_device_problem(const std::string& path, DeviceKind kind) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return path + ": " + std::strerror(errno);
  }
  switch (kind) {
    case DeviceKind::kUnixSocket:
      if (!S_ISSOCK(info.st_mode)) {
        return path + ": " + kind_of(info.st_mode) + ", not a Unix-domain socket";
      }
      break;
    case DeviceKind::kSerialPort:
    case DeviceKind::kGpioChip:
      if (!S_ISCHR(info.st_mode)) {
        return path + ": " + kind_of(info.st_mode) +
               (kind == DeviceKind::kSerialPort ? ", not a serial port" : ", not a GPIO chip");
      }
      break;
  }
  if (::access(path.c_str(), R_OK | W_OK) != 0) {
    return path + ": " + std::strerror(errno) + " (this user needs read and write access)";
  }
  if (kind == DeviceKind::kSerialPort && !is_terminal(path)) {
    return path + ": a character device that is not a tty, not a serial port";
  }
  return "";
}

}  // namespace fidseek::firmware
