#include "drivers/serial/posix_tty.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>

namespace fidseek::drivers {

namespace {

// The termios speed constant for a baud rate, or B0 when termios has none.
speed_t speed_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    default:
      return B0;
  }
}

long elapsed_ms(const timespec& since) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (now.tv_sec - since.tv_sec) * 1000L + (now.tv_nsec - since.tv_nsec) / 1000000L;
}

}  // namespace

PosixTty::~PosixTty() { close(); }

bool PosixTty::is_pseudo_terminal(const char* device) {
  struct stat info {};
  if (::stat(device, &info) != 0 || !S_ISCHR(info.st_mode)) {
    return false;
  }
  // Unix98 pseudo-terminal slaves: character majors 136 .. 143 (Linux devices.txt).
  const unsigned major_number = major(info.st_rdev);
  return major_number >= 136 && major_number <= 143;
}

int PosixTty::open(const char* device, int baud) {
  close();
  const int fd = ::open(device, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    return errno;
  }
  fd_ = fd;
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    const int error = errno;
    close();
    return error;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const int error = errno;
    close();
    return error;
  }
  const int error = set_baud(baud);
  if (error != 0) {
    close();
  }
  return error;
}

void PosixTty::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

int PosixTty::set_baud(int baud) {
  const speed_t speed = speed_constant(baud);
  if (speed == B0) {
    return EINVAL;
  }
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    return errno;
  }
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  return tcsetattr(fd_, TCSANOW, &tio) == 0 ? 0 : errno;
}

long PosixTty::read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) {
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, static_cast<int>(timeout_ms));
  if (ready < 0) {
    return errno == EINTR ? 0 : -errno;
  }
  if (ready == 0) {
    return 0;
  }
  if ((pfd.revents & (POLLERR | POLLNVAL)) != 0 ||
      ((pfd.revents & POLLHUP) != 0 && (pfd.revents & POLLIN) == 0)) {
    return -EIO;  // the other side is gone (emulator closed, adapter unplugged)
  }
  const ssize_t got = ::read(fd_, buffer, n);
  if (got < 0) {
    return errno == EAGAIN || errno == EINTR ? 0 : -errno;
  }
  return got;
}

long PosixTty::write_all(const std::uint8_t* data, std::size_t n, unsigned timeout_ms) {
  timespec start{};
  clock_gettime(CLOCK_MONOTONIC, &start);
  std::size_t sent = 0;
  while (sent < n) {
    const ssize_t wrote = ::write(fd_, data + sent, n - sent);
    if (wrote > 0) {
      sent += static_cast<std::size_t>(wrote);
      continue;
    }
    if (wrote < 0 && errno != EAGAIN && errno != EINTR) {
      return -errno;
    }
    const long left = static_cast<long>(timeout_ms) - elapsed_ms(start);
    if (left <= 0) {
      break;
    }
    pollfd pfd{fd_, POLLOUT, 0};
    if (::poll(&pfd, 1, static_cast<int>(left)) < 0 && errno != EINTR) {
      return -errno;
    }
  }
  return static_cast<long>(sent);
}

void PosixTty::discard_input() {
  if (fd_ >= 0) {
    tcflush(fd_, TCIFLUSH);
  }
}

}  // namespace fidseek::drivers
