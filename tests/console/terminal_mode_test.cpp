// disable_flow_control on a real terminal: a pseudo-terminal pair from the kernel, its slave
// side set up as a shell leaves a login terminal (IXON on), then read back with tcgetattr.

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cstdlib>

#include "console/terminal_mode.hpp"

namespace {

// A pseudo-terminal's slave side, closed with its master at the end of the scope.
struct PseudoTerminal {
  int master = -1;
  int slave = -1;
  PseudoTerminal() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0) {
      const char* name = ptsname(master);
      if (name != nullptr) {
        slave = open(name, O_RDWR | O_NOCTTY);
      }
    }
  }
  ~PseudoTerminal() {
    if (slave >= 0) {
      close(slave);
    }
    if (master >= 0) {
      close(master);
    }
  }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
};

}  // namespace

SCENARIO("the console's terminal takes Ctrl-S and Ctrl-Q as keys, not as flow control") {
  GIVEN("a terminal with XON/XOFF flow control on, as a shell leaves it") {
    PseudoTerminal pty;
    REQUIRE(pty.slave >= 0);
    termios before{};
    REQUIRE(tcgetattr(pty.slave, &before) == 0);
    before.c_iflag |= IXON | IXOFF | ICRNL;
    before.c_lflag |= ICANON | ISIG;
    REQUIRE(tcsetattr(pty.slave, TCSANOW, &before) == 0);
    REQUIRE(tcgetattr(pty.slave, &before) == 0);
    WHEN("the console turns flow control off") {
      REQUIRE(fidseek::console::disable_flow_control(pty.slave));
      termios after{};
      REQUIRE(tcgetattr(pty.slave, &after) == 0);
      THEN("IXON and IXOFF are off and every other mode is as it was") {
        CHECK((after.c_iflag & IXON) == 0U);
        CHECK((after.c_iflag & IXOFF) == 0U);
        CHECK(after.c_iflag == (before.c_iflag & ~static_cast<tcflag_t>(IXON | IXOFF)));
        CHECK(after.c_oflag == before.c_oflag);
        CHECK(after.c_cflag == before.c_cflag);
        CHECK(after.c_lflag == before.c_lflag);
        CHECK(after.c_cc[VSTART] == before.c_cc[VSTART]);
        CHECK(after.c_cc[VSTOP] == before.c_cc[VSTOP]);
      }
    }
  }
  GIVEN("a pipe, which is no terminal") {
    int fds[2] = {-1, -1};
    REQUIRE(pipe(fds) == 0);
    THEN("nothing is changed and the call says so") {
      CHECK_FALSE(fidseek::console::disable_flow_control(fds[0]));
    }
    close(fds[0]);
    close(fds[1]);
  }
}
