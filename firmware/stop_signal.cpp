#include "firmware/stop_signal.hpp"

#include <signal.h>

#include <atomic>
#include <cstring>

namespace fidseek::firmware {

namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_stop_signal(int number) { g_signal.store(number, std::memory_order_relaxed); }

}  // namespace

bool install_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a blocking call returns EINTR so the loop sees the flag soon.
  action.sa_flags = 0;
  return sigaction(SIGINT, &action, nullptr) == 0 && sigaction(SIGTERM, &action, nullptr) == 0;
}

bool stop_requested() { return g_signal.load(std::memory_order_relaxed) != 0; }
int stop_signal_number() { return g_signal.load(std::memory_order_relaxed); }
void clear_stop_request() { g_signal.store(0, std::memory_order_relaxed); }

}  // namespace fidseek::firmware
