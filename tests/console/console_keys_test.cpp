// Keys to operator intents: the e-stop from every state, quit confirmation during a run, the
// speed range, and which intent wins when several come in one cycle.

#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "console/console_model.hpp"

using fidseek::console::ConsoleConfig;
using fidseek::console::ConsoleModel;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::IntentKind;
using fidseek::console::KeyOutcome;
using fidseek::console::OperatorIntent;
using fidseek::mission::MissionPhase;
using fidseek::mission::SearchMethod;

namespace {

ConsoleSnapshot in_phase(MissionPhase phase) {
  ConsoleSnapshot snapshot;
  snapshot.phase = phase;
  return snapshot;
}

// Every intent waiting, in the order poll_intent hands them out.
std::vector<IntentKind> drain(ConsoleModel& model) {
  std::vector<IntentKind> kinds;
  for (OperatorIntent i = model.poll_intent(); i.kind != IntentKind::kNone;
       i = model.poll_intent()) {
    kinds.push_back(i.kind);
  }
  return kinds;
}

using Kinds = std::vector<IntentKind>;

}  // namespace

SCENARIO("The e-stop is one key away in every state of the console") {
  const int key = GENERATE(' ', 'e', 'E');
  ConsoleModel model{ConsoleConfig{}};
  GIVEN("an idle robot") {
    model.update(in_phase(MissionPhase::kIdle));
    THEN("the key sends an e-stop") {
      CHECK(model.handle_key(key) == KeyOutcome::kAccepted);
      CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
    }
  }
  GIVEN("a run in progress") {
    model.update(in_phase(MissionPhase::kRunning));
    THEN("the key sends an e-stop") {
      model.handle_key(key);
      CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
    }
  }
  GIVEN("the help overlay on screen") {
    model.handle_key('h');
    REQUIRE(model.help_visible());
    THEN("the key sends an e-stop") {
      model.handle_key(key);
      CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
    }
  }
  GIVEN("a quit waiting for confirmation during a run") {
    model.update(in_phase(MissionPhase::kRunning));
    model.handle_key('q');
    REQUIRE(model.quit_confirmation_pending());
    WHEN("the key is pressed") {
      model.handle_key(key);
      THEN("it sends an e-stop, not a quit, and the confirmation is gone") {
        CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
        CHECK_FALSE(model.quit_confirmation_pending());
      }
    }
  }
  GIVEN("a start typed in the same cycle, not yet polled") {
    model.handle_key('r');
    WHEN("the key is pressed") {
      model.handle_key(key);
      THEN("only the e-stop comes out: the start is discarded") {
        CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
      }
    }
  }
  GIVEN("an e-stop already latched by the firmware") {
    ConsoleSnapshot stopped = in_phase(MissionPhase::kAborted);
    stopped.emergency_stopped = true;
    model.update(stopped);
    THEN("pressing it again sends it again") {
      model.handle_key(key);
      CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
    }
  }
}

SCENARIO("Starting a run with the selected method and speed") {
  ConsoleModel model{ConsoleConfig{}};  // stochastic, 2 cm/s, 1..3 cm/s in 0.25 cm/s steps
  GIVEN("an idle robot") {
    model.update(in_phase(MissionPhase::kIdle));
    WHEN("r is pressed") {
      CHECK(model.handle_key('r') == KeyOutcome::kAccepted);
      const OperatorIntent intent = model.poll_intent();
      THEN("a start with the configured defaults comes out, once") {
        CHECK(intent.kind == IntentKind::kStartRun);
        CHECK(intent.method == SearchMethod::kStochastic);
        CHECK(intent.speed == Approx(0.02));
        CHECK(model.poll_intent().kind == IntentKind::kNone);
      }
    }
    WHEN("m, + and + come before r") {
      model.handle_key('m');
      model.handle_key('+');
      model.handle_key('+');
      model.handle_key('r');
      const OperatorIntent intent = model.poll_intent();
      THEN("the run is a spiral at 2 + 2 x 0.25 = 2.5 cm/s") {
        CHECK(intent.kind == IntentKind::kStartRun);
        CHECK(intent.method == SearchMethod::kSpiral);
        CHECK(intent.speed == Approx(0.025));
      }
    }
    WHEN("m is pressed twice") {
      model.handle_key('m');
      model.handle_key('m');
      THEN("the third method is selected: bayesian") {
        CHECK(model.selected_method() == SearchMethod::kBayesian);
      }
    }
    WHEN("m is pressed three to six times") {
      for (int k = 0; k < 3; ++k) {
        model.handle_key('m');
      }
      THEN("three give the spiral-filter control, then the two 6DOF methods, the sixth wraps") {
        CHECK(model.selected_method() == SearchMethod::kSpiralFilter);
        model.handle_key('m');
        CHECK(model.selected_method() == SearchMethod::kBayesian6dof);
        model.handle_key('m');
        CHECK(model.selected_method() == SearchMethod::kSpiral6dof);
        model.handle_key('m');
        CHECK(model.selected_method() == SearchMethod::kStochastic);
      }
    }
  }
  GIVEN("a run in progress") {
    model.update(in_phase(MissionPhase::kRunning));
    THEN("r is refused and nothing comes out") {
      CHECK(model.handle_key('r') == KeyOutcome::kRefused);
      CHECK(drain(model).empty());
    }
  }
  GIVEN("a start already requested but not yet polled") {
    model.handle_key('r');
    THEN("a second r is refused: one start only") {
      CHECK(model.handle_key('r') == KeyOutcome::kRefused);
      CHECK(drain(model) == Kinds{IntentKind::kStartRun});
    }
  }
}

SCENARIO("The speed stays inside the configured range in 0.25 cm/s steps") {
  ConsoleModel model{ConsoleConfig{}};
  GIVEN("the default 2 cm/s") {
    WHEN("+ is pressed four times") {
      for (int k = 0; k < 4; ++k) {
        CHECK(model.handle_key('+') == KeyOutcome::kAccepted);
      }
      THEN("the speed is 2 + 4 x 0.25 = 3 cm/s, the maximum, and a fifth + is refused") {
        CHECK(model.selected_speed() == Approx(0.03));
        CHECK(model.handle_key('+') == KeyOutcome::kRefused);
        CHECK(model.selected_speed() == Approx(0.03));
      }
    }
    WHEN("- is pressed four times") {
      for (int k = 0; k < 4; ++k) {
        CHECK(model.handle_key('-') == KeyOutcome::kAccepted);
      }
      THEN("the speed is 1 cm/s, the minimum, and a fifth - is refused") {
        CHECK(model.selected_speed() == Approx(0.01));
        CHECK(model.handle_key('-') == KeyOutcome::kRefused);
        CHECK(model.selected_speed() == Approx(0.01));
      }
    }
    WHEN("= and _ are used (the same keys without shift)") {
      model.handle_key('=');
      THEN("they step like + and -") {
        CHECK(model.selected_speed() == Approx(0.0225));
        model.handle_key('_');
        model.handle_key('_');
        CHECK(model.selected_speed() == Approx(0.0175));
      }
    }
  }
  GIVEN("an initial speed off the grid and out of range") {
    ConsoleConfig config;
    config.initial_speed = 0.05;
    ConsoleModel fast(config);
    THEN("it starts at the maximum") { CHECK(fast.selected_speed() == Approx(0.03)); }
  }
  GIVEN("a range that is not a whole number of steps") {
    ConsoleConfig config;
    config.min_speed = 0.011;
    THEN("the console refuses the configuration") {
      CHECK_THROWS_AS(ConsoleModel(config), std::invalid_argument);
    }
  }
  GIVEN("a minimum above the maximum") {
    ConsoleConfig config;
    config.min_speed = 0.04;
    THEN("the console refuses the configuration") {
      CHECK_THROWS_AS(ConsoleModel(config), std::invalid_argument);
    }
  }
}

SCENARIO("Quitting asks first while a run is active") {
  ConsoleModel model{ConsoleConfig{}};
  GIVEN("no run") {
    model.update(in_phase(MissionPhase::kFinished));
    THEN("q quits at once") {
      model.handle_key('q');
      CHECK(drain(model) == Kinds{IntentKind::kQuit});
    }
  }
  GIVEN("a run in progress") {
    model.update(in_phase(MissionPhase::kRunning));
    WHEN("q is pressed") {
      model.handle_key('q');
      THEN("nothing comes out yet and the prompt names the confirming key") {
        CHECK(drain(model).empty());
        CHECK(model.quit_confirmation_pending());
        CHECK(std::string(model.notice()).find("y quits") != std::string::npos);
      }
      AND_WHEN("y confirms") {
        model.handle_key('y');
        THEN("the quit comes out") { CHECK(drain(model) == Kinds{IntentKind::kQuit}); }
      }
      AND_WHEN("any other key is pressed, even q again") {
        THEN("the quit is cancelled and that key does nothing else") {
          for (const int other : {int{'q'}, int{'n'}, int{'r'}, 27}) {
            ConsoleModel fresh{ConsoleConfig{}};
            fresh.update(in_phase(MissionPhase::kRunning));
            fresh.handle_key('q');
            fresh.handle_key(other);
            CHECK(drain(fresh).empty());
            CHECK_FALSE(fresh.quit_confirmation_pending());
          }
        }
      }
    }
  }
}

SCENARIO("Abort, and which intent comes first") {
  ConsoleModel model{ConsoleConfig{}};
  model.update(in_phase(MissionPhase::kRunning));
  WHEN("a is pressed") {
    model.handle_key('a');
    THEN("an abort comes out") { CHECK(drain(model) == Kinds{IntentKind::kAbort}); }
  }
  WHEN("a and then SPACE come in one cycle") {
    model.handle_key('a');
    model.handle_key(' ');
    THEN("the e-stop is polled first, then the abort") {
      CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop, IntentKind::kAbort});
    }
  }
  GIVEN("no run") {
    model.update(in_phase(MissionPhase::kIdle));
    WHEN("r and then a come in one cycle") {
      model.handle_key('r');
      model.handle_key('a');
      THEN("only the abort comes out") { CHECK(drain(model) == Kinds{IntentKind::kAbort}); }
    }
  }
}

SCENARIO("Help, view and unknown keys do not command the robot") {
  ConsoleModel model{ConsoleConfig{}};
  THEN("h and ? toggle the help, ESC hides it") {
    model.handle_key('h');
    CHECK(model.help_visible());
    model.handle_key('?');
    CHECK_FALSE(model.help_visible());
    model.handle_key('?');
    model.handle_key(27);
    CHECK_FALSE(model.help_visible());
  }
  THEN("z switches the view and back") {
    model.handle_key('z');
    CHECK(model.view_mode() == fidseek::console::ViewMode::kSearch);
    model.handle_key('z');
    CHECK(model.view_mode() == fidseek::console::ViewMode::kLayout);
  }
  THEN("a key without a meaning is reported as unknown") {
    CHECK(model.handle_key('k') == KeyOutcome::kUnknown);
    CHECK(model.handle_key(0x1b5) == KeyOutcome::kUnknown);  // a curses function key
    CHECK(drain(model).empty());
  }
}

SCENARIO("A latched e-stop blocks every start until a confirmed reset") {
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot latched = in_phase(MissionPhase::kAborted);
  latched.emergency_stopped = true;
  model.update(latched);
  GIVEN("the firmware reports the e-stop latched") {
    WHEN("r is pressed") {
      THEN("it is refused, no start comes out, and the notice names the reset key") {
        CHECK(model.handle_key('r') == KeyOutcome::kRefused);
        CHECK(drain(model).empty());
        CHECK(std::string(model.notice()).find("x resets") != std::string::npos);
      }
    }
    WHEN("x is pressed") {
      CHECK(model.handle_key('x') == KeyOutcome::kAccepted);
      THEN("it only asks: nothing is reset yet") {
        CHECK(model.reset_confirmation_pending());
        CHECK(drain(model).empty());
      }
      AND_WHEN("y confirms") {
        CHECK(model.handle_key('y') == KeyOutcome::kAccepted);
        THEN("the reset intent comes out once, and no start with it") {
          CHECK(drain(model) == Kinds{IntentKind::kResetEmergencyStop});
          CHECK(drain(model).empty());
        }
      }
      AND_WHEN("any other key answers") {
        CHECK(model.handle_key('r') == KeyOutcome::kAccepted);
        THEN("the reset is cancelled and the start is not taken either") {
          CHECK_FALSE(model.reset_confirmation_pending());
          CHECK(drain(model).empty());
        }
      }
      AND_WHEN("SPACE comes instead") {
        CHECK(model.handle_key(' ') == KeyOutcome::kAccepted);
        THEN("the e-stop wins and the prompt is gone") {
          CHECK_FALSE(model.reset_confirmation_pending());
          CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop});
        }
      }
    }
    WHEN("y is pressed and then r, while the reset is not yet acted on") {
      static_cast<void>(model.handle_key('x'));
      static_cast<void>(model.handle_key('y'));
      THEN("r is still refused: the firmware has not released the latch") {
        CHECK(model.handle_key('r') == KeyOutcome::kRefused);
        CHECK(drain(model) == Kinds{IntentKind::kResetEmergencyStop});
      }
    }
  }
  GIVEN("no e-stop latched") {
    model.update(in_phase(MissionPhase::kIdle));
    THEN("x does nothing but say so") {
      CHECK(model.handle_key('x') == KeyOutcome::kRefused);
      CHECK_FALSE(model.reset_confirmation_pending());
      CHECK(drain(model).empty());
    }
  }
}

SCENARIO("p parks the arm between runs, never during a run or a latched e-stop") {
  ConsoleModel model{ConsoleConfig{}};
  GIVEN("no run and no latch") {
    model.update(in_phase(MissionPhase::kFinished));
    THEN("p asks the firmware to park, once") {
      CHECK(model.handle_key('p') == KeyOutcome::kAccepted);
      CHECK(drain(model) == Kinds{IntentKind::kParkArm});
      CHECK(drain(model).empty());
    }
  }
  GIVEN("a run in progress") {
    model.update(in_phase(MissionPhase::kRunning));
    THEN("p is refused: the mission moves the arm") {
      CHECK(model.handle_key('p') == KeyOutcome::kRefused);
      CHECK(drain(model).empty());
    }
  }
  GIVEN("a latched e-stop") {
    ConsoleSnapshot latched = in_phase(MissionPhase::kAborted);
    latched.emergency_stopped = true;
    model.update(latched);
    THEN("p is refused: nothing moves until the reset") {
      CHECK(model.handle_key('p') == KeyOutcome::kRefused);
      CHECK(drain(model).empty());
    }
  }
  GIVEN("p then SPACE in one cycle") {
    model.update(in_phase(MissionPhase::kIdle));
    static_cast<void>(model.handle_key('p'));
    static_cast<void>(model.handle_key(' '));
    THEN("only the e-stop comes out") { CHECK(drain(model) == Kinds{IntentKind::kEmergencyStop}); }
  }
}
