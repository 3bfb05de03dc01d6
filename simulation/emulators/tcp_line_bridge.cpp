#include "simulation/emulators/tcp_line_bridge.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <system_error>
#include <utility>

namespace fidseek::sim {

namespace {

[[noreturn]] void throw_errno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

// Writes all n bytes to a non-blocking descriptor, waiting for room up to 1 s in total; false
// when the peer is gone or does not read.
bool write_all(int fd, const std::uint8_t* data, std::size_t n) {
  int waits = 0;
  while (n > 0) {
    const ssize_t put = ::write(fd, data, n);
    if (put > 0) {
      data += put;
      n -= static_cast<std::size_t>(put);
      continue;
    }
    if (put < 0 && (errno == EAGAIN || errno == EINTR) && waits++ < 100) {
      pollfd pfd{fd, POLLOUT, 0};
      static_cast<void>(::poll(&pfd, 1, 10));
      continue;
    }
    return false;
  }
  return true;
}

}  // namespace

TcpLineBridge::TcpLineBridge(std::string line_path, const std::string& address, int port)
    : line_path_(std::move(line_path)), endpoint_(address + ":" + std::to_string(port)) {
  sockaddr_in where{};
  where.sin_family = AF_INET;
  where.sin_port = htons(static_cast<std::uint16_t>(port));
  if (port <= 0 || port > 65535 || ::inet_pton(AF_INET, address.c_str(), &where.sin_addr) != 1) {
    throw std::system_error(EINVAL, std::generic_category(), "TCP endpoint " + endpoint_);
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) {
    throw_errno("TCP endpoint " + endpoint_ + ": socket");
  }
  const int yes = 1;
  static_cast<void>(::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes));
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&where), sizeof where) != 0 ||
      ::listen(listen_fd_, 4) != 0) {
    const int saved = errno;
    ::close(listen_fd_);
    errno = saved;
    throw_errno("TCP endpoint " + endpoint_ + " (another simulator on this port?)");
  }
}

TcpLineBridge::~TcpLineBridge() {
  stop();
  ::close(listen_fd_);
}

void TcpLineBridge::start() {
  if (running_.exchange(true)) {
    return;
  }
  thread_ = std::thread([this] { run(); });
}

void TcpLineBridge::stop() {
  running_ = false;
  if (thread_.joinable()) {
    thread_.join();
  }
}

TcpLineBridgeStatus TcpLineBridge::status() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

int TcpLineBridge::open_line() const {
  const int fd = ::open(line_path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw_errno("TCP bridge: open " + line_path_);
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) == 0) {
    ::cfmakeraw(&tio);
    static_cast<void>(::tcsetattr(fd, TCSANOW, &tio));
  }
  static_cast<void>(::tcflush(fd, TCIFLUSH));
  return fd;
}

void TcpLineBridge::run() {
  try {
    while (running_) {
      pollfd pfd{listen_fd_, POLLIN, 0};
      if (::poll(&pfd, 1, 50) <= 0) {
        continue;
      }
      const int client = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (client < 0) {
        continue;
      }
      const int yes = 1;
      static_cast<void>(::setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes));
      serve_client(client);
      ::close(client);
    }
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    status_.thread_error = e.what();
    running_ = false;
  }
}

void TcpLineBridge::serve_client(int client_fd) {
  const int line = open_line();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++status_.clients;
  }
  std::array<std::uint8_t, 512> buffer{};
  bool connected = true;
  while (running_ && connected) {
    std::array<pollfd, 3> fds{{{client_fd, POLLIN, 0}, {line, POLLIN, 0}, {listen_fd_, POLLIN, 0}}};
    if (::poll(fds.data(), fds.size(), 50) <= 0) {
      continue;
    }
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      const ssize_t got = ::read(client_fd, buffer.data(), buffer.size());
      if (got == 0 || (got < 0 && errno != EAGAIN && errno != EINTR)) {
        connected = false;  // the host went away
      } else if (got > 0) {
        connected = write_all(line, buffer.data(), static_cast<std::size_t>(got));
        const std::lock_guard<std::mutex> lock(mutex_);
        status_.bytes_to_device += static_cast<std::uint64_t>(got);
      }
    }
    if ((fds[1].revents & POLLIN) != 0) {
      const ssize_t got = ::read(line, buffer.data(), buffer.size());
      if (got > 0) {
        connected = connected && write_all(client_fd, buffer.data(), static_cast<std::size_t>(got));
        const std::lock_guard<std::mutex> lock(mutex_);
        status_.bytes_to_client += static_cast<std::uint64_t>(got);
      }
    }
    if ((fds[2].revents & POLLIN) != 0) {  // a second host: one line, one host
      const int extra = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (extra >= 0) {
        ::close(extra);
        const std::lock_guard<std::mutex> lock(mutex_);
        ++status_.refused_clients;
      }
    }
  }
  ::close(line);
}

}  // namespace fidseek::sim
