#pragma once
// A one-line progress bar on a terminal stream (stderr), redrawn in place with '\r'.

#include <cstddef>
#include <ostream>
#include <string>

namespace fidseek::sim::cli {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, std::string label) : out_(out), label_(std::move(label)) {}

  // Redraws only when the bar grows (at most 40 times), so a log file of stderr stays short.
  void update(std::size_t done, std::size_t total) {
    constexpr std::size_t kWidth = 40;
    const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
    if (drawn_ && filled == last_filled_ && done != total) {
      return;
    }
    last_filled_ = filled;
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
  std::size_t last_filled_ = 0;
};

}  // namespace fidseek::sim::cli
