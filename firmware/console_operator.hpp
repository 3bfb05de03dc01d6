#pragma once
// The firmware's OperatorConsole over the console of console/: each cycle the loop's view goes
// into a ConsoleSnapshot for the ConsoleModel, keys are read (when a screen is attached), the
// operator's intents come back most urgent first, and the screen redraws at its own rate.
// No heap per cycle (the snapshot is a member).

#include "console/console_model.hpp"
#include "console/console_screen.hpp"
#include "firmware/operator_console.hpp"

namespace fidseek::firmware {

class ConsoleOperator final : public OperatorConsole {
 public:
  // `screen` may be null (tests drive the model's keys themselves).
  ConsoleOperator(console::ConsoleModel& model, console::ConsoleScreen* screen);

  // During a run: the run's view in, the intent out (e-stop > abort > quit, which aborts).
  [[nodiscard]] OperatorIntent poll(const LoopView& view) override;

  // Between runs: links and layout only. Returns the intent the operator gave (kStartRun,
  // kQuit, kEmergencyStop, or kNone).
  [[nodiscard]] console::OperatorIntent poll_idle(
      double time, const console::LinkStatus& base, const console::LinkStatus& arm,
      const console::LinkStatus& sensor,
      const FixedVector<Vec2, mission::kMaxFiducials>& fiducials);

  // The operator asked to leave (honoured once the run is stopped).
  [[nodiscard]] bool quit_requested() const { return quit_requested_; }
  void set_emergency_stopped(bool stopped) { snapshot_.emergency_stopped = stopped; }
  [[nodiscard]] console::ConsoleModel& model() { return model_; }

 private:
  void keys_and_draw(double time);

  console::ConsoleModel& model_;
  console::ConsoleScreen* screen_;
  console::ConsoleSnapshot snapshot_;
  bool quit_requested_ = false;
};

}  // namespace fidseek::firmware
