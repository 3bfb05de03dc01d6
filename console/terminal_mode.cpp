#include "console/terminal_mode.hpp"

#include <termios.h>

namespace fidseek::console {

bool disable_flow_control(int fd) {
  termios mode{};
  if (tcgetattr(fd, &mode) != 0) {
    return false;
  }
  mode.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF);
  return tcsetattr(fd, TCSANOW, &mode) == 0;
}

}  // namespace fidseek::console
