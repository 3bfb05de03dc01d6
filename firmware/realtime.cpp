#include "firmware/realtime.hpp"

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fidseek::firmware {

namespace {

// Appends "; text" (or text) to the report's warning.
void warn(RealtimeReport& report, const char* text) {
  const std::size_t used = std::strlen(report.warning.data());
  std::snprintf(report.warning.data() + used, report.warning.size() - used, "%s%s",
                used == 0 ? "" : "; ", text);
}

const char* errno_name(int error) {
  switch (error) {
    case EPERM:
      return "EPERM";
    case EINVAL:
      return "EINVAL";
    case ENOMEM:
      return "ENOMEM";
    case EAGAIN:
      return "EAGAIN";
    default:
      return "error";
  }
}

// "unlimited" or the number, for the messages.
void limit_text(int resource, char* out, std::size_t size) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0) {
    std::snprintf(out, size, "unknown");
  } else if (limit.rlim_cur == RLIM_INFINITY) {
    std::snprintf(out, size, "unlimited");
  } else {
    std::snprintf(out, size, "%llu", static_cast<unsigned long long>(limit.rlim_cur));
  }
}

// Touches every page of a stack frame of kPrefaultStackBytes, so those pages are resident
// before the loop's first cycle (with mlockall they then stay). noinline: the frame must be
// real, and volatile keeps the writes.
[[gnu::noinline]] void prefault_stack() {
  volatile unsigned char frame[kPrefaultStackBytes];
  for (std::size_t i = 0; i < sizeof frame; i += 4096) {
    frame[i] = 0;
  }
  frame[sizeof frame - 1] = 0;
}

// On the loop's own thread: scheduling, affinity, stack.
void set_up_this_thread(const RealtimeConfig& config, RealtimeReport& report) {
  sched_param param{};
  param.sched_priority = config.priority;
  const int fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  report.fifo = fifo == 0;
  if (!report.fifo) {
    char limit[32];
    limit_text(RLIMIT_RTPRIO, limit, sizeof limit);
    char text[256];
    std::snprintf(text, sizeof text,
                  "SCHED_FIFO %d refused (%s: needs CAP_SYS_NICE or RLIMIT_RTPRIO >= %d, which is "
                  "%s; in a container: --cap-add SYS_NICE), the loop runs at normal priority",
                  config.priority, errno_name(fifo), config.priority, limit);
    warn(report, text);
  }
  if (config.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(config.cpu), &set);
    const int pinned = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    report.pinned = pinned == 0;
    if (!report.pinned) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "CPU %d refused (%s: not an online CPU this process may use), not pinned",
                    config.cpu, errno_name(pinned));
      warn(report, text);
    }
  }
  prefault_stack();
}

void write_summary(const RealtimeConfig& config, RealtimeReport& report) {
  if (!config.enabled) {
    std::snprintf(report.summary.data(), report.summary.size(), "SCHED_OTHER (realtime off)");
    return;
  }
  char cpu[24] = "";
  if (report.pinned) {
    std::snprintf(cpu, sizeof cpu, ", cpu %d", config.cpu);
  }
  char policy[24];
  if (report.fifo) {
    std::snprintf(policy, sizeof policy, "SCHED_FIFO %d", config.priority);
  } else {
    std::snprintf(policy, sizeof policy, "SCHED_OTHER");
  }
  std::snprintf(report.summary.data(), report.summary.size(), "%s, memory %s%s", policy,
                report.memory_locked ? "locked" : "not locked", cpu);
}

struct ThreadStart {
  const RealtimeConfig* config;
  RealtimeReport* report;
  void (*body)(void*);
  void* arg;
};

void* thread_main(void* p) {
  const ThreadStart& start = *static_cast<const ThreadStart*>(p);
  set_up_this_thread(*start.config, *start.report);
  write_summary(*start.config, *start.report);
  start.body(start.arg);
  return nullptr;
}

}  // namespace

void lock_memory(const RealtimeConfig& config, RealtimeReport& report) {
  report.memory_locked = false;
  if (!config.enabled || !config.lock_memory) {
    return;
  }
  // Freed heap stays mapped (and locked) instead of going back to the kernel and being faulted
  // in again; large blocks come from the locked heap, not fresh mmaps (glibc mallopt(3)).
  static_cast<void>(mallopt(M_TRIM_THRESHOLD, -1));
  static_cast<void>(mallopt(M_MMAP_MAX, 0));
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    report.memory_locked = true;
    return;
  }
  const int error = errno;
  char limit[32];
  limit_text(RLIMIT_MEMLOCK, limit, sizeof limit);
  char text[224];
  std::snprintf(text, sizeof text,
                "memory not locked (mlockall: %s: needs CAP_IPC_LOCK or RLIMIT_MEMLOCK above the "
                "process size, which is %s bytes), pages may fault on the loop's path",
                errno_name(error), limit);
  warn(report, text);
}

void run_realtime(const RealtimeConfig& config, RealtimeReport& report, void (*body)(void*),
                  void* arg) {
  int made = -1;
  if (config.enabled) {
    pthread_attr_t attr;
    made = pthread_attr_init(&attr);
    if (made == 0) {
      static_cast<void>(pthread_attr_setstacksize(&attr, kLoopThreadStackBytes));
      ThreadStart start{&config, &report, body, arg};
      pthread_t thread{};
      made = pthread_create(&thread, &attr, &thread_main, &start);
      pthread_attr_destroy(&attr);
      if (made == 0) {
        pthread_join(thread, nullptr);
        return;
      }
    }
    char text[112];
    std::snprintf(text, sizeof text,
                  "no thread for the loop (pthread_create: %s), it runs at normal priority",
                  errno_name(made));
    warn(report, text);
  }
  write_summary(config, report);
  body(arg);
}

}  // namespace fidseek::firmware
