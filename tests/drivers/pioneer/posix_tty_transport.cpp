#include "tests/drivers/pioneer/posix_tty_transport.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fidseek::test {

namespace {

speed_t speed_for(int baud) {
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
    default:
      return B0;
  }
}

}  // namespace

PosixTtyTransport::~PosixTtyTransport() { close(); }

void PosixTtyTransport::set_error(const char* what, int error_number) {
  std::snprintf(error_, sizeof error_, "serial port %s: %s: %s", device_, what,
                error_number != 0 ? std::strerror(error_number) : "unknown error");
}

bool PosixTtyTransport::open(const char* device, int baud) {
  close();
  std::snprintf(device_, sizeof device_, "%s", device);
  const speed_t speed = speed_for(baud);
  if (speed == B0) {
    set_error("unsupported baud rate", EINVAL);
    return false;
  }
  fd_ = ::open(device, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    set_error("open failed", errno);
    return false;
  }
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    set_error("tcgetattr", errno);
    close();
    return false;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  if (cfsetispeed(&tio, speed) != 0 || cfsetospeed(&tio, speed) != 0 ||
      tcsetattr(fd_, TCSANOW, &tio) != 0) {
    set_error("cannot configure 8N1", errno);
    close();
    return false;
  }
  error_[0] = '\0';
  return true;
}

void PosixTtyTransport::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

long PosixTtyTransport::read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) {
  if (fd_ < 0) {
    set_error("read on a closed port", EBADF);
    return -1;
  }
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, static_cast<int>(timeout_ms));
  if (ready < 0) {
    if (errno == EINTR) {
      return 0;
    }
    set_error("poll failed", errno);
    return -1;
  }
  if (ready == 0) {
    return 0;
  }
  if ((pfd.revents & POLLIN) == 0) {
    set_error("read failed", (pfd.revents & POLLHUP) != 0 ? EIO : EBADF);  // other end gone
    return -1;
  }
  const ssize_t got = ::read(fd_, buffer, n);
  if (got == 0 && (pfd.revents & POLLHUP) != 0) {
    set_error("read failed: the other end hung up", EIO);
    return -1;
  }
  if (got < 0) {
    if (errno == EAGAIN || errno == EINTR) {
      return 0;
    }
    set_error("read failed", errno);
    return -1;
  }
  return static_cast<long>(got);
}

bool PosixTtyTransport::write_all(const std::uint8_t* data, std::size_t n, unsigned timeout_ms) {
  if (fd_ < 0) {
    set_error("write on a closed port", EBADF);
    return false;
  }
  std::size_t sent = 0;
  while (sent < n) {
    const ssize_t wrote = ::write(fd_, data + sent, n - sent);
    if (wrote >= 0) {
      sent += static_cast<std::size_t>(wrote);
      continue;
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno != EAGAIN) {
      set_error("write failed", errno);
      return false;
    }
    pollfd pfd{fd_, POLLOUT, 0};
    if (::poll(&pfd, 1, static_cast<int>(timeout_ms)) <= 0) {
      set_error("write timed out before all bytes were sent", ETIMEDOUT);
      return false;
    }
  }
  return true;
}

void PosixTtyTransport::discard_input() {
  if (fd_ >= 0) {
    tcflush(fd_, TCIFLUSH);
  }
}

}  // namespace fidseek::test
