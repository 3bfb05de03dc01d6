#pragma once
// The seam between the control loop and whatever the operator uses (the ncurses console of
// console/, or nothing in a headless run). The loop calls poll() once per cycle with what there
// is to show; the console answers with the operator's intent. Must not block or allocate: the
// console draws from these values, at its own (lower) rate.

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "firmware/cycle_statistics.hpp"
#include "firmware/run_outcome.hpp"

namespace fidseek::firmware {

struct LoopView {
  double time = 0.0;  // mission clock, s
  RunOutcome outcome = RunOutcome::kRunning;
  const char* stop_reason = "";
  const mission::FiducialSearchMission* mission = nullptr;
  const mission::MissionInputs* inputs = nullptr;
  const mission::MissionOutputs* outputs = nullptr;
  const CycleStatistics* statistics = nullptr;
};

class OperatorConsole {
 public:
  virtual ~OperatorConsole() = default;
  [[nodiscard]] virtual OperatorIntent poll(const LoopView& view) = 0;

 protected:
  OperatorConsole() = default;
  OperatorConsole(const OperatorConsole&) = default;
  OperatorConsole& operator=(const OperatorConsole&) = default;
};

}  // namespace fidseek::firmware
