#include "firmware/config_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "firmware/config_file.hpp"

namespace fidseek::firmware {

namespace {

// What a path that is not a regular file is, in words.
const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) {
    return "a directory";
  }
  if (S_ISFIFO(mode)) {
    return "a FIFO (named pipe)";
  }
  if (S_ISCHR(mode)) {
    return "a character device";
  }
  if (S_ISBLK(mode)) {
    return "a block device";
  }
  if (S_ISSOCK(mode)) {
    return "a socket";
  }
  return "not a regular file";
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw ConfigError(path + ": cannot read the configuration file: " + why);
}

void check_kind(const std::string& path, const struct stat& info) {
  if (!S_ISREG(info.st_mode)) {
    refuse(path, std::string("it is ") + file_kind(info.st_mode) +
                     ", not a regular file (give a TOML file)");
  }
  if (static_cast<unsigned long long>(info.st_size) > kMaxConfigBytes) {
    refuse(path, std::to_string(info.st_size) + " bytes; a configuration file is at most " +
                     std::to_string(kMaxConfigBytes) + " bytes (1 MiB)");
  }
}

}  // namespace

std::string read_config_source(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    refuse(path, std::strerror(errno));
  }
  check_kind(path, info);
  // O_NONBLOCK: should the path have become a FIFO since stat(), open must not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    refuse(path, std::strerror(errno));
  }
  struct stat opened {};
  if (::fstat(fd, &opened) != 0) {
    const int error = errno;
    ::close(fd);
    refuse(path, std::strerror(error));
  }
  try {
    check_kind(path, opened);
  } catch (...) {
    ::close(fd);
    throw;
  }
  std::string text;
  char buffer[8192];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      refuse(path, std::strerror(error));
    }
    if (n == 0) {
      break;
    }
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxConfigBytes) {  // it grew while being read
      ::close(fd);
      refuse(path, "more than " + std::to_string(kMaxConfigBytes) + " bytes (1 MiB)");
    }
  }
  ::close(fd);
  return text;
}

}  // namespace fidseek::firmware
