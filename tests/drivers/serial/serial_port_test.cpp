// The serial transport through a real pseudo-terminal (what the emulators hand out) and against
// ports that do not exist.

#include "drivers/serial/serial_port.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <memory>
#include <string>

#include "simulation/emulators/pseudo_terminal.hpp"

using fidseek::drivers::SerialPort;
using fidseek::sim::PseudoTerminal;

SCENARIO("a serial port on a pseudo-terminal carries bytes both ways") {
  PseudoTerminal pty;
  SerialPort port;
  REQUIRE(port.open(pty.slave_path().c_str(), 115200));
  REQUIRE(port.is_open());
  REQUIRE(port.is_pseudo_terminal());

  const std::uint8_t to_device[] = {0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01};  // ARCOS OPEN
  REQUIRE(port.write_all(to_device, sizeof to_device, 100));
  std::uint8_t got[16] = {};
  std::size_t n = 0;
  for (int tries = 0; tries < 20 && n < sizeof to_device; ++tries) {
    n += pty.read(got + n, sizeof got - n, 50);
  }
  REQUIRE(n == sizeof to_device);
  REQUIRE(std::memcmp(got, to_device, n) == 0);

  const std::uint8_t from_device[] = {0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC};  // Dynamixel status
  pty.write(from_device, sizeof from_device);
  std::uint8_t back[16] = {};
  long total = 0;
  for (int tries = 0; tries < 20 && total < static_cast<long>(sizeof from_device); ++tries) {
    const long r = port.read_some(back + total, sizeof back - total, 50);
    REQUIRE(r >= 0);
    total += r;
  }
  REQUIRE(total == static_cast<long>(sizeof from_device));
  REQUIRE(std::memcmp(back, from_device, sizeof from_device) == 0);

  THEN("a read with nothing to read times out with 0 bytes") {
    REQUIRE(port.read_some(back, sizeof back, 20) == 0);
  }
}

SCENARIO("a device that goes away is an error that names the port") {
  auto pty = std::make_unique<PseudoTerminal>();
  const std::string path = pty->slave_path();
  SerialPort port;
  REQUIRE(port.open(path.c_str(), 9600));
  pty.reset();  // the emulator closes: the line hangs up
  std::uint8_t buffer[8];
  long r = 0;
  for (int tries = 0; tries < 10 && r == 0; ++tries) {
    r = port.read_some(buffer, sizeof buffer, 50);
  }
  REQUIRE(r == -1);
  const std::string message = port.last_error();
  REQUIRE(message.find(path) != std::string::npos);
  REQUIRE(message.find("read failed") != std::string::npos);
}

SCENARIO("opening a port that does not exist fails with a clear message") {
  SerialPort port;
  REQUIRE_FALSE(port.open("/dev/ttyUSB-fidseek-missing", 9600));
  REQUIRE_FALSE(port.is_open());
  const std::string message = port.last_error();
  REQUIRE(message.find("/dev/ttyUSB-fidseek-missing") != std::string::npos);
  REQUIRE(message.find("no such port") != std::string::npos);
}

SCENARIO("a baud rate termios cannot set is refused") {
  PseudoTerminal pty;
  SerialPort port;
  REQUIRE_FALSE(port.open(pty.slave_path().c_str(), 12345));
  REQUIRE(std::string(port.last_error()).find("baud") != std::string::npos);
}
