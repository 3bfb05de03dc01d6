#include "simulation/experiment/report_files.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace fidseek::sim {

void make_folder(const std::string& folder) {
  std::string partial;
  std::stringstream parts(folder);
  std::string part;
  if (!folder.empty() && folder[0] == '/') {
    partial = "/";
  }
  while (std::getline(parts, part, '/')) {
    if (part.empty()) {
      continue;
    }
    partial += part + "/";
    if (::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
      throw std::runtime_error("cannot create folder " + partial + ": " + std::strerror(errno));
    }
  }
}

std::ofstream open_file(const std::string& path) {
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
  return out;
}

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

bool render_plots(const std::string& folder, std::string& error, const std::string& script) {
  const std::string command = "cd '" + folder + "' && gnuplot " + script + " 2> gnuplot.log";
  const int status = std::system(command.c_str());
  if (status != 0) {
    error = "gnuplot failed on " + folder + "/" + script + " (is gnuplot installed? see " + folder +
            "/gnuplot.log)";
    return false;
  }
  return true;
}

}  // namespace fidseek::sim
