// The loop's real-time thread (firmware/realtime.hpp): what run_realtime reports is what the
// body's thread really has, checked from inside the body with the kernel's own calls; and a
// process the kernel refuses real-time scheduling and memory locking gets warnings, not a
// failure, and still runs its body.
#include "firmware/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <string>

using fidseek::firmware::lock_memory;
using fidseek::firmware::RealtimeConfig;
using fidseek::firmware::RealtimeReport;
using fidseek::firmware::run_realtime;

namespace {

// The sanitizers replace mlockall with a no-op that reports success (sanitizer_common's
// interceptor), so a refused lock cannot be seen in those builds.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMlockIntercepted = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kMlockIntercepted = true;
#else
constexpr bool kMlockIntercepted = false;
#endif
#else
constexpr bool kMlockIntercepted = false;
#endif

// What the body's thread sees of itself.
struct Seen {
  pthread_t thread{};
  int policy = -1;
  int priority = -1;
  int cpu = -1;
  int cpus_allowed = -1;
  bool ran = false;
};

void look(void* p) {
  Seen& seen = *static_cast<Seen*>(p);
  seen.ran = true;
  seen.thread = pthread_self();
  sched_param param{};
  static_cast<void>(pthread_getschedparam(pthread_self(), &seen.policy, &param));
  seen.priority = param.sched_priority;
  seen.cpu = sched_getcpu();
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) == 0) {
    seen.cpus_allowed = CPU_COUNT(&set);
  }
}

bool contains(const char* text, const char* part) { return std::strstr(text, part) != nullptr; }

}  // namespace

SCENARIO("real time off: the body runs on the calling thread, nothing is changed") {
  RealtimeConfig config;
  config.enabled = false;
  RealtimeReport report;
  lock_memory(config, report);
  Seen seen;
  run_realtime(config, report, &look, &seen);
  CHECK(seen.ran);
  CHECK(pthread_equal(seen.thread, pthread_self()) != 0);
  CHECK(seen.policy == SCHED_OTHER);
  CHECK_FALSE(report.fifo);
  CHECK_FALSE(report.memory_locked);
  CHECK(std::string(report.summary.data()) == "SCHED_OTHER (realtime off)");
  CHECK(report.warning[0] == '\0');
}

SCENARIO("real time on: the report says what the body's thread has") {
  RealtimeConfig config;
  config.priority = 17;
  config.cpu = 0;
  RealtimeReport report;
  Seen seen;
  run_realtime(config, report, &look, &seen);
  REQUIRE(seen.ran);
  CHECK(pthread_equal(seen.thread, pthread_self()) == 0);  // its own thread
  // Allowed or refused (root, a container, qemu), the report must match the kernel's view.
  CHECK(report.fifo == (seen.policy == SCHED_FIFO && seen.priority == 17));
  if (report.fifo) {
    CHECK(std::string(report.summary.data()).rfind("SCHED_FIFO 17, ", 0) == 0);
  } else {
    CHECK(contains(report.warning.data(), "SCHED_FIFO 17 refused"));
  }
  CHECK(report.pinned == (seen.cpu == 0 && seen.cpus_allowed == 1));
  CHECK(contains(report.summary.data(), ", cpu 0") == report.pinned);
}

SCENARIO("a CPU the process cannot use is a warning, and the body still runs") {
  RealtimeConfig config;
  config.cpu = 1023;  // CPU_SETSIZE - 1: not an online CPU on any machine this runs on
  RealtimeReport report;
  Seen seen;
  run_realtime(config, report, &look, &seen);
  CHECK(seen.ran);
  CHECK_FALSE(report.pinned);
  CHECK(contains(report.warning.data(), "CPU 1023 refused (EINVAL"));
  CHECK_FALSE(contains(report.summary.data(), "cpu"));
}

SCENARIO("a process without real-time rights gets warnings naming the limit, and runs") {
  // In a child: RLIMIT_RTPRIO and RLIMIT_MEMLOCK 0, and no root (setuid to nobody when root),
  // so the kernel refuses SCHED_FIFO (EPERM) and mlockall (ENOMEM or EPERM).
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const rlimit zero{0, 0};
    if (setrlimit(RLIMIT_RTPRIO, &zero) != 0 || setrlimit(RLIMIT_MEMLOCK, &zero) != 0) {
      _exit(10);
    }
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) {
      _exit(11);
    }
    RealtimeConfig config;
    RealtimeReport report;
    lock_memory(config, report);
    Seen seen;
    run_realtime(config, report, &look, &seen);
    const char* w = report.warning.data();
    int code = 0;
    code |= seen.ran ? 0 : 1;
    code |= !report.fifo && seen.policy == SCHED_OTHER ? 0 : 2;
    code |= contains(w,
                     "SCHED_FIFO 80 refused (EPERM: needs CAP_SYS_NICE or RLIMIT_RTPRIO >= "
                     "80, which is 0;")
                ? 0
                : 4;
    if (!kMlockIntercepted) {
      code |= !report.memory_locked && contains(w, "memory not locked (mlockall: ") ? 0 : 8;
      code |= contains(report.summary.data(), "SCHED_OTHER, memory not locked") ? 0 : 16;
    }
    _exit(code);
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  // 1 body, 2 policy, 4 FIFO warning, 8 mlockall warning, 16 summary; 10/11 set-up failed.
  CHECK(WEXITSTATUS(status) == 0);
}
