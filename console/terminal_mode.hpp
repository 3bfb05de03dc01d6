#pragma once
// The terminal modes the console sets beyond curses' own.

namespace fidseek::console {

// Turns XON/XOFF flow control off on terminal `fd` (termios IXON and IXOFF), leaving every
// other mode as it is. With it on, Ctrl-S stops the terminal taking output until Ctrl-Q: the
// console's next redraw then blocks, and with it the control loop that draws it (measured in
// tmux before this: a 6 s stall, the run stopped on the loop's stall bound, the base driving
// on until the controller's 2 s watchdog). Off, Ctrl-S and Ctrl-Q are ordinary keys.
// Returns false, changing nothing, when fd is not a terminal.
bool disable_flow_control(int fd);

}  // namespace fidseek::console
