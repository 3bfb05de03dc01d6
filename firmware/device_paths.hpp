#pragma once
// Before bring-up: the errors that no retry can fix, found at once with their true cause. A
// serial port must exist, be a character device (a tty: /dev/ttyS0, a USB adapter, a
// pseudo-terminal; /dev/null is a character device but not a tty, which the port's open then
// says) and be readable and writable by this user; the simulator's sensor endpoint must be a
// Unix-domain socket; a GPIO chip a character device; a path that does not exist is none of
// them. A path that fails here is a permanent error (exit 4 at once, not after the start-up
// timeout); one that passes may still need the retries (a controller that is not yet powered,
// a socket whose server is not listening yet).
// Start-up only.

#include <cstddef>
#include <string>

namespace fidseek::firmware {

enum class DeviceKind { kSerialPort, kUnixSocket, kGpioChip };

// Empty when `path` can be what `kind` needs, else why not ("/dev/null: not a tty" style,
// naming the path).
[[nodiscard]] std::string permanent_device_problem(const std::string& path, DeviceKind kind);

}  // namespace fidseek::firmware
