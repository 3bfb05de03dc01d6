#pragma once
// The summary of one run as JSON: written atomically into the run folder at the end and printed
// on stdout by `fidseek --headless --run`. Formatted into a caller-owned fixed buffer.
//
//   {"outcome": "finished", "completed": true, "method": "stochastic", "speed_m_s": 0.02,
//    "reason": "", "run_folder": "...", "duration_s": 98.4, "cycles": 9840,
//    "intercepted": 6, "fiducials": [{"index": 1, "state": "intercepted", "search_time_s": 0.8,
//    "position_error_m": 0.0031, "points_tried": 3, "plans": 1}, ...],
//    "loop": {"rate_hz": 100, "period_mean_s": ..., "period_min_s": ..., "period_max_s": ...,
//             "jitter_rms_s": ..., "jitter_p50_s": ..., "jitter_p99_s": ..., "jitter_max_s": ...,
//             "latency_max_s": ..., "scheduling": "SCHED_FIFO 80, memory locked",
//             "work_mean_s": ..., "work_max_s": ..., "overruns": 0},
//    "lost_records": 0, "lost_sensor_edges": 0,
//    "devices": {"base": {"name": "Pioneer", "class": "Pioneer", "subclass": "p3dx-sh",
//                "serial_number": "...", "firmware": "...", "limits": {"max_speed_m_s": ...},
//                "limits_as_configured": true, "dist_conv_factor": 1, ...},
//                "servos": [{"id": 0, "model": 310, "model_name": "MX-64", "firmware": 36}, ...],
//                "sensor": "socket /tmp/fidseek-sim/sensor.sock"}}

#include <cstddef>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "firmware/cycle_statistics.hpp"
#include "firmware/device_identity.hpp"
#include "firmware/run_outcome.hpp"

namespace fidseek::firmware {

struct RunSummary {
  RunOutcome outcome = RunOutcome::kRunning;
  const char* reason = "";
  const char* run_folder = "";
  double duration_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t lost_records = 0;
  std::uint64_t lost_sensor_edges = 0;
  const mission::FiducialSearchMission* mission = nullptr;
  // Method and speed when there is no mission (start-up failed before one ran); a mission's
  // own configuration wins when it is set.
  const char* method = nullptr;
  double speed_m_s = 0.0;
  const CycleStatistics* statistics = nullptr;
  const char* scheduling = nullptr;  // the loop's real-time settings (realtime.hpp); in "loop"
  const DeviceIdentity* devices = nullptr;  // what bring-up connected to (device_identity.hpp)
};

inline constexpr std::size_t kMaxSummaryLength = 16384;

// Length written (with a final '\n'), or 0 when it does not fit.
[[nodiscard]] std::size_t format_summary_json(const RunSummary& summary, char* buffer,
                                              std::size_t size);

}  // namespace fidseek::firmware
