#pragma once
// A raw ARCOS host on the emulator's pseudo-terminal for the emulator tests: commands out
// through the codec, packets in through the decoder, and the simulated-clock pump.

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/pioneer/arcos_command.hpp"
#include "drivers/pioneer/arcos_decoder.hpp"
#include "simulation/emulators/pioneer/arcos_emulator.hpp"

namespace fidseek::test {

namespace arcos = fidseek::drivers::arcos;

inline double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The host side: a raw file descriptor on the slave, commands out, packets in.
class RawHost {
 public:
  explicit RawHost(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    REQUIRE(fd_ >= 0);
    termios tio{};
    REQUIRE(tcgetattr(fd_, &tio) == 0);
    cfmakeraw(&tio);
    REQUIRE(tcsetattr(fd_, TCSANOW, &tio) == 0);
  }
  ~RawHost() { ::close(fd_); }
  RawHost(const RawHost&) = delete;
  RawHost& operator=(const RawHost&) = delete;

  void send(arcos::Command c) {
    arcos::Frame f;
    REQUIRE(arcos::encode_command(c, f) == arcos::EncodeStatus::kOk);
    REQUIRE(::write(fd_, f.data(), f.size) == static_cast<ssize_t>(f.size));
  }
  void send(arcos::Command c, std::int32_t value) {
    arcos::Frame f;
    REQUIRE(arcos::encode_int_command(c, value, f) == arcos::EncodeStatus::kOk);
    REQUIRE(::write(fd_, f.data(), f.size) == static_cast<ssize_t>(f.size));
  }
  // Everything that arrives until the line has been quiet for 50 ms.
  std::vector<arcos::Packet> receive() {
    std::vector<arcos::Packet> out;
    std::uint8_t buffer[512];
    for (;;) {
      pollfd pfd{fd_, POLLIN, 0};
      if (::poll(&pfd, 1, 50) <= 0) {
        return out;
      }
      const ssize_t got = ::read(fd_, buffer, sizeof buffer);
      if (got <= 0) {
        return out;
      }
      decoder_.feed(buffer, static_cast<std::size_t>(got), 0.0,
                    [&](const arcos::Packet& p) { out.push_back(p); });
    }
  }

 private:
  int fd_ = -1;
  arcos::PacketDecoder decoder_;
};

// Polls at simulated time t until the emulator has seen `packets` packets (the pseudo-terminal
// hands bytes over asynchronously, so wait for them in wall time, generously).
inline void pump(fidseek::sim::ArcosEmulator& emulator, double t, std::uint64_t packets) {
  const double deadline = wall_s() + 5.0;
  emulator.poll(t, 0);
  while (emulator.status().packets < packets && wall_s() < deadline) {
    emulator.poll(t, 20);
  }
  REQUIRE(emulator.status().packets >= packets);
}

// Handshake and OPEN at simulated time t; returns the packet count so far.
inline std::uint64_t open_emulator_session(fidseek::sim::ArcosEmulator& emulator, RawHost& host,
                                           double t) {
  host.send(arcos::Command::kSync0);
  host.send(arcos::Command::kSync1);
  host.send(arcos::Command::kSync2);
  host.send(arcos::kOpen);
  pump(emulator, t, 4);
  REQUIRE(emulator.status().session == fidseek::sim::EmulatorSession::kOpen);
  return 4;
}

}  // namespace fidseek::test
