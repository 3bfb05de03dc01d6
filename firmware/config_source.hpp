#pragma once
// The bytes of a configuration file, read only when the path is a regular file of at most
// kMaxConfigBytes: a FIFO would block, /dev/zero or /dev/urandom never end, and a directory is
// not a file, so each of those gets a message at once naming what the path is. Start-up only
// (allocates, throws ConfigError).

#include <cstddef>
#include <string>

namespace fidseek::firmware {

inline constexpr std::size_t kMaxConfigBytes = std::size_t{1024} * 1024;

[[nodiscard]] std::string read_config_source(const std::string& path);

}  // namespace fidseek::firmware
