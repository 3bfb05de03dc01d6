#pragma once
// A pseudo-terminal pair for the device emulators: the emulator owns the master side, a client
// opens the slave path (e.g. /dev/pts/7) exactly as it would open /dev/ttyUSB0. The emulator also
// keeps one slave descriptor open so the master never sees a hang-up between clients, and puts
// the line in raw mode so bytes pass unchanged.

#include <cstddef>
#include <cstdint>
#include <string>

namespace fidseek::sim {

class PseudoTerminal {
 public:
  // Opens a new pair; throws std::system_error naming the failing call.
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  // Path a client opens, e.g. "/dev/pts/7".
  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }
  // Also reachable through a symlink at `link_path` (replaced if present); removed on destruction.
  void link_to(const std::string& link_path);

  // Waits up to timeout_ms for bytes from the client; returns the count (0 on timeout).
  [[nodiscard]] std::size_t read(std::uint8_t* buffer, std::size_t n, int timeout_ms);
  // Writes all n bytes to the client side (drops nothing; blocks while the line is full).
  void write(const std::uint8_t* data, std::size_t n);
  // Discards what the client has not yet read (an emulated device losing its buffer).
  void flush_to_client();

  [[nodiscard]] int master_fd() const { return master_fd_; }

 private:
  int master_fd_ = -1;
  int slave_keepalive_fd_ = -1;
  std::string slave_path_;
  std::string link_path_;
};

}  // namespace fidseek::sim
