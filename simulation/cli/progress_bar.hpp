#pragma once
// A one-line progress bar on a terminal stream (stderr), redrawn in place with '\r'.

#include <cstddef>
#include <ostream>
#include <string>

namespace fidseek::sim::cli {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, std::string label) : out_(out), label_(std::move(label)) {}

  void update(std::size_t done, std::size_t total) {
    constexpr std::size_t kWidth = 40;
    const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
    out_ << '\r' << label_ << " [" << std::string(filled, '#') << std::string(kWidth - filled, '.')
         << "] " << done << '/' << total << std::flush;
    drawn_ = true;
  }
  void finish() {
    if (drawn_) {
      out_ << '\n';
    }
  }

 private:
  std::ostream& out_;
  std::string label_;
  bool drawn_ = false;
};

}  // namespace fidseek::sim::cli
