#include "firmware/run_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace fidseek::firmware {

namespace {

// mkdir -p, for the log dir (start-up).
void make_directories(const std::string& path) {
  std::string partial;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t slash = path.find('/', start);
    if (slash == std::string::npos) {
      slash = path.size();
    }
    partial = path.substr(0, slash);
    if (!partial.empty() && ::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
      throw std::runtime_error("run log: cannot create " + partial + ": " + std::strerror(errno));
    }
    start = slash + 1;
  }
}

bool write_fully(int fd, const char* data, std::size_t length) {
  while (length > 0) {
    const ssize_t n = ::write(fd, data, length);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return false;
    }
    data += n;
    length -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::size_t run_folder_name(std::time_t utc, const char* method, char* buffer, std::size_t size) {
  std::tm parts{};
  gmtime_r(&utc, &parts);
  char stamp[32] = {};
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &parts);
  const int n = std::snprintf(buffer, size, "%s-%s", stamp, method);
  return n < 0 ? 0 : static_cast<std::size_t>(n);
}

RunLog::RunLog(const std::string& log_dir, const char* method, std::time_t utc_now) {
  make_directories(log_dir);
  char name[96] = {};
  static_cast<void>(run_folder_name(utc_now, method, name, sizeof name));
  for (int attempt = 1;; ++attempt) {
    folder_ = log_dir + "/" + name;
    if (attempt > 1) {
      folder_ += "-" + std::to_string(attempt);
    }
    if (::mkdir(folder_.c_str(), 0755) == 0) {
      break;
    }
    if (errno != EEXIST || attempt == 100) {
      throw std::runtime_error("run log: cannot create " + folder_ + ": " + std::strerror(errno));
    }
  }
  const std::string events = events_path();
  fd_ = ::open(events.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("run log: cannot create " + events + ": " + std::strerror(errno));
  }
}

RunLog::~RunLog() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void RunLog::set_error(const char* what, int error_number) {
  std::snprintf(error_, sizeof error_, "%s/%s: %s", folder_.c_str(), what,
                std::strerror(error_number));
}

bool RunLog::append(const char* line, std::size_t length, bool durable) {
  // O_APPEND: one write(2) lands at the end of the file as a whole.
  if (!write_fully(fd_, line, length)) {
    ++write_failures_;
    set_error("events.log", errno);
    return false;
  }
  if (durable && ::fdatasync(fd_) != 0) {
    ++write_failures_;
    set_error("events.log (fdatasync)", errno);
    return false;
  }
  return true;
}

bool RunLog::copy_config(const std::string& config_path) {
  std::ifstream in(config_path, std::ios::binary);
  std::ofstream out(folder_ + "/config.toml", std::ios::binary);
  if (!in || !out) {
    set_error("config.toml", errno != 0 ? errno : ENOENT);
    return false;
  }
  out << in.rdbuf();
  return static_cast<bool>(out);
}

bool RunLog::write_summary(const char* text, std::size_t length) {
  const std::string final_path = summary_path();
  const std::string temporary = final_path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    set_error("summary.json.tmp", errno);
    return false;
  }
  // Write, fsync, then rename over the final name: a reader sees the old state (no summary) or
  // the complete new file, never a torn one; fsync of the folder makes the rename durable.
  bool ok = write_fully(fd, text, length) && ::fsync(fd) == 0;
  const int saved = errno;
  ok = (::close(fd) == 0) && ok;
  if (!ok) {
    set_error("summary.json.tmp", saved);
    return false;
  }
  if (::rename(temporary.c_str(), final_path.c_str()) != 0) {
    set_error("summary.json", errno);
    return false;
  }
  const int dir = ::open(folder_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return true;
}

}  // namespace fidseek::firmware
