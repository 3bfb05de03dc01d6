#include "drivers/sensor/socket_edge_source.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "drivers/sensor/sensor_wire_format.hpp"

namespace fidseek::drivers {

SocketEdgeSource::SocketEdgeSource(const SocketSensorConfig& config)
    : tracker_(config.stuck_after_s), retry_interval_s_(config.retry_interval_s) {
  if (config.socket_path.empty() || config.socket_path.size() >= sizeof address_.sun_path) {
    throw std::invalid_argument("sensor socket: path '" + config.socket_path +
                                "' is empty or longer than a Unix socket path may be (107)");
  }
  if (!(config.retry_interval_s > 0.0)) {
    throw std::invalid_argument("sensor socket: retry interval must be a positive duration");
  }
  address_.sun_family = AF_UNIX;
  std::memcpy(address_.sun_path, config.socket_path.c_str(), config.socket_path.size() + 1);
  status_.set("sensor socket %s: not started", address_.sun_path);
}

SocketEdgeSource::~SocketEdgeSource() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

bool SocketEdgeSource::try_connect(double now_s) {
  next_retry_s_ = now_s + retry_interval_s_;
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    health_ = SensorHealth::kFault;
    status_.set("sensor socket %s: cannot create a socket: %s", address_.sun_path,
                std::strerror(errno));
    return false;
  }
  // A Unix-domain connect never waits for accept(): it succeeds once the server's backlog has
  // room, and a full backlog gives EAGAIN here instead of blocking.
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address_), sizeof address_) != 0) {
    const int error_number = errno;
    ::close(fd);
    health_ = SensorHealth::kDisconnected;
    const char* hint = error_number == ENOENT         ? " (is fidseek-sim serving?)"
                       : error_number == ECONNREFUSED ? " (nobody listening)"
                                                      : "";
    if (drop_reason_[0] != '\0') {
      status_.set(
          "sensor socket %s: connection lost (%s); reconnect failed: %s%s; retrying every "
          "%.1f s",
          address_.sun_path, drop_reason_, std::strerror(error_number), hint, retry_interval_s_);
    } else {
      status_.set("sensor socket %s: cannot connect: %s%s; retrying every %.1f s",
                  address_.sun_path, std::strerror(error_number), hint, retry_interval_s_);
    }
    return false;
  }
  fd_ = fd;
  link_ = Link::kAwaitingState;
  if (connections_ > 0) {
    ++reconnects_;
  }
  ++connections_;
  health_ = SensorHealth::kDisconnected;
  status_.set("sensor socket %s: connected, waiting for the line state", address_.sun_path);
  return true;
}

void SocketEdgeSource::drop(const char* reason, int error_number, double now_s) {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  link_ = Link::kDown;
  if (error_number != 0) {
    std::snprintf(drop_reason_, sizeof drop_reason_, "%s: %s", reason, std::strerror(error_number));
  } else {
    std::snprintf(drop_reason_, sizeof drop_reason_, "%s", reason);
  }
  health_ = SensorHealth::kDisconnected;
  status_.set("sensor socket %s: connection lost (%s); reconnecting", address_.sun_path,
              drop_reason_);
  // The first reconnect attempt comes with the next poll, later ones at the retry interval.
  next_retry_s_ = now_s;
}

bool SocketEdgeSource::start(double now_s) { return try_connect(now_s); }

void SocketEdgeSource::report_stuck_or_ok(double now_s) {
  if (tracker_.stuck(now_s)) {
    if (health_ != SensorHealth::kStuck) {
      status_.set("sensor socket %s: active for more than %.3f s without a break: sensor stuck on?",
                  address_.sun_path, tracker_.stuck_after_s());
    }
    health_ = SensorHealth::kStuck;
  } else {
    health_ = SensorHealth::kOk;
    status_.clear();
    drop_reason_[0] = '\0';
  }
}

SensorPoll SocketEdgeSource::poll(SensorEdge* edges_out, std::size_t capacity, double now_s) {
  SensorPoll result;
  if (fd_ < 0 && now_s >= next_retry_s_) {
    (void)try_connect(now_s);
  }
  // One byte more than a record, so an oversized packet shows as the wrong size.
  std::uint8_t packet[wire::kRecordSize + 1];
  while (fd_ >= 0 && result.count < capacity) {
    const ssize_t got = ::recv(fd_, packet, sizeof packet, MSG_DONTWAIT);
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno != EAGAIN && errno != EWOULDBLOCK) {
        drop("receive failed", errno, now_s);
      }
      break;
    }
    if (got == 0) {
      drop("the server closed the connection", 0, now_s);
      break;
    }
    wire::Record record;
    const wire::DecodeError error = wire::decode(packet, static_cast<std::size_t>(got), &record);
    if (error != wire::DecodeError::kNone) {
      drop(wire::describe(error), 0, now_s);
      break;
    }
    if (record.type == wire::RecordType::kLineState) {
      tracker_.reset(record.active, seconds_from_nanoseconds(record.timestamp_ns), record.sequence);
      link_ = Link::kUp;
      continue;
    }
    if (link_ != Link::kUp) {
      drop("an edge came before the line state", 0, now_s);
      break;
    }
    SensorEdge& edge = edges_out[result.count++];
    edge.kind = record.type == wire::RecordType::kFired ? EdgeKind::kFired : EdgeKind::kCleared;
    edge.time_s = seconds_from_nanoseconds(record.timestamp_ns);
    edge.sequence = record.sequence;
    (void)tracker_.record(edge);
  }
  if (fd_ >= 0 && result.count == capacity) {
    pollfd pfd{fd_, POLLIN, 0};
    result.more_pending = ::poll(&pfd, 1, 0) > 0 && (pfd.revents & POLLIN) != 0;
  }
  if (link_ == Link::kUp) {
    result.active = tracker_.active();
    report_stuck_or_ok(now_s);
  } else if (link_ == Link::kAwaitingState) {
    health_ = SensorHealth::kDisconnected;
  }
  result.health = health_;
  return result;
}

}  // namespace fidseek::drivers
