#include "simulation/cli/output_check.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fidseek::sim::cli {

namespace {

[[noreturn]] void refuse(const char* option, const std::string& path, const std::string& why) {
  throw OutputError(std::string(option) + " " + path + ": cannot write: " + why);
}

}  // namespace

void check_output_file(const std::string& path, const char* option) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd < 0) {
    refuse(option, path, std::strerror(errno));
  }
  ::close(fd);
}

void check_output_folder(const std::string& path, const char* option) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) {
    refuse(option, path, error.message());
  }
  if (::access(path.c_str(), W_OK | X_OK) != 0) {
    refuse(option, path, std::strerror(errno));
  }
}

}  // namespace fidseek::sim::cli
