#include "simulation/emulators/pseudo_terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <system_error>

namespace fidseek::sim {

namespace {

[[noreturn]] void fail(const char* call) {
  throw std::system_error(errno, std::generic_category(), std::string("pseudo-terminal: ") + call);
}

}  // namespace

PseudoTerminal::PseudoTerminal() {
  master_fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_fd_ < 0) {
    fail("posix_openpt");
  }
  if (grantpt(master_fd_) != 0 || unlockpt(master_fd_) != 0) {
    fail("grantpt/unlockpt");
  }
  char name[128];
  if (ptsname_r(master_fd_, name, sizeof name) != 0) {
    fail("ptsname_r");
  }
  slave_path_ = name;
  slave_keepalive_fd_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave_keepalive_fd_ < 0) {
    fail("open slave");
  }
  termios raw{};
  if (tcgetattr(slave_keepalive_fd_, &raw) != 0) {
    fail("tcgetattr");
  }
  cfmakeraw(&raw);
  if (tcsetattr(slave_keepalive_fd_, TCSANOW, &raw) != 0) {
    fail("tcsetattr");
  }
}

PseudoTerminal::~PseudoTerminal() {
  if (!link_path_.empty()) {
    ::unlink(link_path_.c_str());
  }
  if (slave_keepalive_fd_ >= 0) {
    ::close(slave_keepalive_fd_);
  }
  if (master_fd_ >= 0) {
    ::close(master_fd_);
  }
}

void PseudoTerminal::link_to(const std::string& link_path) {
  ::unlink(link_path.c_str());
  if (::symlink(slave_path_.c_str(), link_path.c_str()) != 0) {
    fail("symlink");
  }
  link_path_ = link_path;
}

std::size_t PseudoTerminal::read(std::uint8_t* buffer, std::size_t n, int timeout_ms) {
  pollfd pfd{master_fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  if (ready < 0) {
    if (errno == EINTR) {
      return 0;
    }
    fail("poll");
  }
  if (ready == 0 || (pfd.revents & POLLIN) == 0) {
    return 0;
  }
  const ssize_t got = ::read(master_fd_, buffer, n);
  if (got < 0) {
    if (errno == EINTR || errno == EAGAIN || errno == EIO) {
      return 0;
    }
    fail("read");
  }
  return static_cast<std::size_t>(got);
}

void PseudoTerminal::write(const std::uint8_t* data, std::size_t n) {
  std::size_t sent = 0;
  while (sent < n) {
    const ssize_t wrote = ::write(master_fd_, data + sent, n - sent);
    if (wrote < 0) {
      if (errno == EINTR || errno == EAGAIN) {
        continue;
      }
      fail("write");
    }
    sent += static_cast<std::size_t>(wrote);
  }
}

void PseudoTerminal::flush_to_client() { tcflush(slave_keepalive_fd_, TCIFLUSH); }

}  // namespace fidseek::sim
