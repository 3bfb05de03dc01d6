#include "tests/drivers/cyton/posix_tty_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fidseek::test {

PosixTtyLink::~PosixTtyLink() { close(); }

void PosixTtyLink::set_error(const char* what, int error_number) {
  std::snprintf(error_, sizeof error_, "tty %s: %s: %s", device_, what,
                error_number != 0 ? std::strerror(error_number) : "unknown error");
}

bool PosixTtyLink::open(const char* device, int /*baud: a pseudo-terminal has no line rate*/) {
  close();
  std::snprintf(device_, sizeof device_, "%s", device);
  const int fd = ::open(device, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    set_error("open failed", errno);
    return false;
  }
  termios raw{};
  if (tcgetattr(fd, &raw) != 0) {
    set_error("tcgetattr failed", errno);
    ::close(fd);
    return false;
  }
  cfmakeraw(&raw);
  if (tcsetattr(fd, TCSANOW, &raw) != 0) {
    set_error("tcsetattr failed", errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  error_[0] = '\0';
  return true;
}

void PosixTtyLink::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

long PosixTtyLink::read_some(std::uint8_t* buffer, std::size_t n, unsigned timeout_ms) {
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
  if ((pfd.revents & POLLIN) == 0 && (pfd.revents & (POLLHUP | POLLERR)) != 0) {
    set_error("the other end hung up", EIO);
    return -1;
  }
  const ssize_t got = ::read(fd_, buffer, n);
  if (got < 0) {
    if (errno == EAGAIN || errno == EINTR) {
      return 0;
    }
    set_error("read failed", errno);
    return -1;
  }
  return static_cast<long>(got);
}

bool PosixTtyLink::write_all(const std::uint8_t* data, std::size_t n, unsigned timeout_ms) {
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

void PosixTtyLink::discard_input() {
  if (fd_ >= 0) {
    tcflush(fd_, TCIFLUSH);
  }
}

}  // namespace fidseek::test
