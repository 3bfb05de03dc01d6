#include "simulation/emulators/sensor/sensor_line_server.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "drivers/sensor/sensor_wire_format.hpp"

namespace fidseek::sim {

namespace wire = fidseek::drivers::wire;

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::system_error(errno, std::generic_category(), "sensor endpoint " + path + ": " + what);
}

bool readable(int fd, int timeout_ms, short* revents) {
  pollfd pfd{fd, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  *revents = pfd.revents;
  return ready > 0;
}

}  // namespace

SensorLineServer::SensorLineServer(std::string socket_path, bool initially_fired)
    : path_(std::move(socket_path)), fired_(initially_fired) {
  sockaddr_un address{};
  if (path_.empty() || path_.size() >= sizeof address.sun_path) {
    errno = ENAMETOOLONG;
    fail("socket path is empty or too long", path_);
  }
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path_.c_str(), path_.size() + 1);
  // Replace a socket left behind by an earlier run, but never delete anything else.
  struct stat existing {};
  if (::lstat(path_.c_str(), &existing) == 0) {
    if (!S_ISSOCK(existing.st_mode)) {
      errno = EEXIST;
      fail("path exists and is not a socket", path_);
    }
    ::unlink(path_.c_str());
  }
  listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) {
    fail("socket", path_);
  }
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int saved = errno;
    ::close(listen_fd_);
    errno = saved;
    fail("bind", path_);
  }
  if (::listen(listen_fd_, 4) != 0) {
    const int saved = errno;
    ::close(listen_fd_);
    ::unlink(path_.c_str());
    errno = saved;
    fail("listen", path_);
  }
}

SensorLineServer::~SensorLineServer() {
  drop_client();
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    ::unlink(path_.c_str());
  }
}

std::uint64_t SensorLineServer::monotonic_now_ns() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(now.tv_nsec);
}

void SensorLineServer::drop_client() {
  if (client_fd_ >= 0) {
    ::close(client_fd_);
    client_fd_ = -1;
  }
}

bool SensorLineServer::send_record(const std::uint8_t* bytes, std::size_t size) {
  // Never blocks the world: a client that stopped reading until its buffer is full is dropped
  // like one that hung up; it reconnects and sees the gap in the sequence.
  const ssize_t sent = ::send(client_fd_, bytes, size, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (sent != static_cast<ssize_t>(size)) {
    drop_client();
    return false;
  }
  return true;
}

bool SensorLineServer::service(std::uint64_t now_ns, int timeout_ms) {
  short revents = 0;
  if (client_fd_ >= 0 && readable(client_fd_, 0, &revents)) {
    // The firmware never sends; readable means it hung up (or broke the protocol).
    drop_client();
  }
  if (!readable(listen_fd_, timeout_ms, &revents)) {
    return false;
  }
  const int accepted = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (accepted < 0) {
    return false;
  }
  drop_client();
  client_fd_ = accepted;
  wire::Record state;
  state.type = wire::RecordType::kLineState;
  state.active = fired_;
  state.sequence = sequence_;
  state.timestamp_ns = now_ns;
  const wire::RecordBytes bytes = wire::encode(state);
  return send_record(bytes.data(), bytes.size());
}

SensorLineServer::Sent SensorLineServer::set_fired(bool fired, std::uint64_t timestamp_ns) {
  if (fired == fired_) {
    return Sent::kUnchanged;
  }
  fired_ = fired;
  ++sequence_;
  if (client_fd_ < 0) {
    return Sent::kNoClient;
  }
  wire::Record edge;
  edge.type = fired ? wire::RecordType::kFired : wire::RecordType::kCleared;
  edge.active = fired;
  edge.sequence = sequence_;
  edge.timestamp_ns = timestamp_ns;
  const wire::RecordBytes bytes = wire::encode(edge);
  return send_record(bytes.data(), bytes.size()) ? Sent::kSent : Sent::kClientLost;
}

}  // namespace fidseek::sim
