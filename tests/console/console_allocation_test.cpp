// The console on the control-loop path touches no heap: update, key handling, polling and
// rendering to the text grid, with every container full.

#include <catch2/catch.hpp>
#include <memory>

#include "console/console_layout.hpp"
#include "console/console_model.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Vec2;
using fidseek::console::ConsoleConfig;
using fidseek::console::ConsoleModel;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::IntentKind;
using fidseek::console::render_console;
using fidseek::console::TextGrid;
using fidseek::mission::EventKind;
using fidseek::mission::FiducialRecord;
using fidseek::mission::FiducialState;
using fidseek::mission::MissionEvent;
using fidseek::test::count_allocations;

namespace {

ConsoleSnapshot full_snapshot() {
  ConsoleSnapshot s;
  s.time = 42.0;
  s.phase = fidseek::mission::MissionPhase::kRunning;
  s.base_valid = true;
  s.base_position = Vec2(1.0, 0.01);
  s.tool_valid = true;
  s.tool_point = Vec2(1.1, 0.3);
  static_cast<void>(s.base_link.set_message("/dev/ttyS0"));
  while (!s.fiducials.full()) {
    const double k = static_cast<double>(s.fiducials.size());
    static_cast<void>(s.fiducials.push_back(Vec2(0.94 + 0.2 * k, 0.34)));
    FiducialRecord record;
    record.state = FiducialState::kIntercepted;
    record.search_time = 1.5;
    static_cast<void>(s.records.push_back(record));
  }
  s.current_fiducial = 3;
  while (!s.plan_points.full()) {
    const double k = static_cast<double>(s.plan_points.size());
    static_cast<void>(s.plan_points.push_back(Vec2(1.5 + 0.001 * k, 0.3)));
  }
  s.plan_visited = 100;
  const EventKind kinds[] = {EventKind::kIntercepted, EventKind::kMissed, EventKind::kPlanFailed,
                             EventKind::kSearchStarted};
  while (!s.events.full()) {
    MissionEvent e;
    e.kind = kinds[s.events.size() % 4];
    e.fiducial = 2;
    static_cast<void>(s.events.push_back(e));
  }
  s.events_overflowed = true;
  return s;
}

}  // namespace

SCENARIO("The console runs without the heap once constructed") {
  ConsoleModel model{ConsoleConfig{}};
  const ConsoleSnapshot snapshot = full_snapshot();
  ConsoleSnapshot links_changed = snapshot;
  links_changed.arm_link.state = fidseek::console::LinkState::kLost;
  links_changed.emergency_stopped = true;
  auto grid = std::make_unique<TextGrid>(80, 24);
  auto big = std::make_unique<TextGrid>(TextGrid::kMaxColumns, TextGrid::kMaxRows);
  auto tiny = std::make_unique<TextGrid>(10, 3);
  int intents = 0;

  WHEN("snapshots come in for longer than the log holds") {
    const std::size_t n = count_allocations([&] {
      for (int k = 0; k < 50; ++k) {
        model.update(k % 2 == 0 ? snapshot : links_changed);
      }
    });
    THEN("nothing was allocated") {
      CHECK(n == 0);
      CHECK(model.log().dropped() > 0);  // the ring did wrap
    }
  }
  WHEN("every key is pressed and every intent polled") {
    model.update(snapshot);
    const std::size_t n = count_allocations([&] {
      const int keys[] = {'h', 'm', '+', '-', 'z', 'r', 'a', 'q',
                          'x', 'y', 'q', 'n', ' ', 'e', 27,  0x19a};
      for (const int key : keys) {
        model.handle_key(key);
        for (auto i = model.poll_intent(); i.kind != IntentKind::kNone; i = model.poll_intent()) {
          ++intents;
        }
      }
      model.note("a firmware note");
    });
    THEN("nothing was allocated") {
      CHECK(n == 0);
      CHECK(intents > 0);
    }
  }
  WHEN("the screen is rendered at 80 x 24, the largest size, tiny, with help and zoom") {
    model.update(snapshot);
    const std::size_t n = count_allocations([&] {
      render_console(model, *grid);
      render_console(model, *big);
      render_console(model, *tiny);
      model.handle_key('h');
      model.handle_key('z');
      model.handle_key('q');
      render_console(model, *grid);
      grid->resize(64, 20);
      render_console(model, *grid);
    });
    THEN("nothing was allocated") {
      CHECK(n == 0);
      CHECK(grid->ascii_at(0, 0) == 'f');
    }
  }
}
