#pragma once
// Real-time operation of the control loop on the robot (`[realtime]` in the configuration):
//
//   lock_memory(config)            start-up, before the devices come up: mlockall(MCL_CURRENT |
//                                  MCL_FUTURE), so no page of the process (code, heap, the
//                                  loop's buffers, thread stacks made later) is ever paged out
//                                  or faulted in on the loop's path; glibc's heap is told not
//                                  to return memory (M_TRIM_THRESHOLD, M_MMAP_MAX).
//   run_realtime(config, report, body, arg)
//                                  runs body(arg) (the loop) on its own thread: SCHED_FIFO at
//                                  `priority`, pinned to `cpu` if one is set, its stack
//                                  pre-faulted; waits for it to end.
//
// Where the system does not allow a step (EPERM without CAP_SYS_NICE or RLIMIT_RTPRIO, ENOMEM
// under RLIMIT_MEMLOCK, a container without the capability, a CPU not in the affinity mask)
// the step is skipped with a warning and the loop runs anyway: a run at normal priority is
// worse, not unsafe, because the loop's own stall bound and the Pioneer client's host-stall
// guard still stop the base. The warnings go to stderr and, by the caller, into the run log.
//
// In sanitizer builds mlockall is the sanitizer runtime's no-op that reports success, so
// "memory locked" there means nothing was refused, not that pages are locked.
//
// Why SCHED_FIFO and priority 80 by default: the loop sleeps ~90 % of each period, so a FIFO
// thread cannot starve the rest of the system (and the kernel's RT throttling,
// sched_rt_runtime_us, caps it at 95 % anyway); 80 is above the kernel's threaded IRQ handlers
// (50) of the USB serial adapters whose replies the loop waits for, as the PREEMPT_RT
// guidelines suggest for a control loop that polls devices itself.

#include <array>
#include <cstddef>

namespace fidseek::firmware {

struct RealtimeConfig {
  bool enabled = true;      // off: the loop runs on the calling thread, normal scheduling
  int priority = 80;        // SCHED_FIFO, 1 .. 99
  bool lock_memory = true;  // mlockall (only when enabled)
  int cpu = -1;             // pin the loop's thread to this CPU; -1: wherever the kernel likes
};

// What was actually put in place, and what was refused.
struct RealtimeReport {
  bool fifo = false;  // the loop's thread runs SCHED_FIFO at `priority`
  bool memory_locked = false;
  bool pinned = false;  // the loop's thread is pinned to `cpu`
  // "SCHED_FIFO 80, memory locked, cpu 1" or "SCHED_OTHER (realtime off)" ...
  std::array<char, 96> summary{};
  // Empty, or what the system refused and why, e.g. "SCHED_FIFO 80 refused (EPERM: ...)".
  std::array<char, 512> warning{};
};

// Start-up: mlockall when enabled and lock_memory. Fills report.memory_locked / warning.
void lock_memory(const RealtimeConfig& config, RealtimeReport& report);

// Runs body(arg) on a SCHED_FIFO thread (enabled) or on this thread (disabled, or no thread
// could be made: a warning), and returns when it has returned. Fills the rest of `report`
// before body starts, so body may log it.
void run_realtime(const RealtimeConfig& config, RealtimeReport& report, void (*body)(void*),
                  void* arg);

// Stack touched by the loop's thread before its body runs (so its first deep call does not
// page-fault); 256 KiB is over ten times what the loop's deepest path (mission step + planner)
// uses.
inline constexpr std::size_t kPrefaultStackBytes = std::size_t{256} * 1024;
inline constexpr std::size_t kLoopThreadStackBytes = std::size_t{8} * 1024 * 1024;

}  // namespace fidseek::firmware
