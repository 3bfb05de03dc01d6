// The whole screen as text: where things are for a given size, derived from the layout rules
// in console_layout.hpp by hand, and the "too small" screen.

#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "console/console_layout.hpp"

using fidseek::Vec2;
using fidseek::console::ConsoleConfig;
using fidseek::console::ConsoleModel;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::render_console;
using fidseek::console::TextGrid;
using fidseek::mission::MissionPhase;

namespace {

std::string row_text(const TextGrid& grid, std::size_t row) {
  char line[TextGrid::kMaxColumns + 1];
  grid.copy_row(row, line, sizeof line);
  return line;
}

bool screen_contains(const TextGrid& grid, const std::string& text) {
  for (std::size_t r = 0; r < grid.rows(); ++r) {
    if (row_text(grid, r).find(text) != std::string::npos) {
      return true;
    }
  }
  return false;
}

ConsoleSnapshot two_fiducials() {
  ConsoleSnapshot s;
  static_cast<void>(s.fiducials.push_back(Vec2(0.0, 0.0)));
  static_cast<void>(s.fiducials.push_back(Vec2(1.14, 0.06)));
  return s;
}

}  // namespace

SCENARIO("The smallest screen, 64 x 20, puts each part where the layout rules say") {
  ConsoleModel model{ConsoleConfig{}};
  model.update(two_fiducials());
  auto grid = std::make_unique<TextGrid>(64, 20);
  render_console(model, *grid);

  // 7 header rows; R = 20 - 7 - 2 = 11 body rows; L = min(max(2 + 1, 11 / 2), 11 - 6) = 5;
  // the map box takes rows 7..12, its inside rows 8..11 and columns 1..62 (62 x 4 cells); the
  // lower section rows 13..17; the notice row 18, the keys row 19.
  THEN("the frame's corners are at (0, 7) and (63, 12)") {
    CHECK(grid->ascii_at(0, 7) == '+');
    CHECK(grid->ascii_at(63, 7) == '+');
    CHECK(grid->ascii_at(0, 12) == '+');
    CHECK(grid->ascii_at(63, 12) == '+');
    CHECK(grid->ascii_at(0, 9) == '|');
  }
  THEN("the fiducials are where the fitted mapping puts them") {
    // Content bounds with the 0.05 m margin: x [-0.05, 1.19], y [-0.05, 0.11].
    // w = max(1.24 / 62, 0.16 / (4 x 2)) = 0.02 m, h = 0.04 m,
    // x_left = 0.57 - 31 x 0.02 = -0.05, y_top = 0.03 + 2 x 0.04 = 0.11.
    // (0, 0): column floor(0.05 / 0.02) = 2, row floor(0.11 / 0.04) = 2 -> grid (3, 10).
    // (1.14, 0.06): column floor(1.19 / 0.02) = 59, row floor(0.05 / 0.04) = 1 -> grid (60, 9).
    CHECK(grid->ascii_at(3, 10) == 'O');
    CHECK(grid->ascii_at(60, 9) == 'O');
  }
  THEN("the table starts at row 13 with its header, one row per fiducial below") {
    CHECK(row_text(*grid, 13).substr(1, 39) == " #   x m   y m state      t s  e mm pts");
    CHECK(row_text(*grid, 14).substr(1, 39) == " 1  0.00  0.00 pending      -     -   -");
    CHECK(row_text(*grid, 15).substr(1, 39) == " 2  1.14  0.06 pending      -     -   -");
  }
  THEN("the log pane starts at column 43 behind a separator at column 41") {
    CHECK(grid->ascii_at(41, 13) == '|');
    CHECK(row_text(*grid, 13).substr(43, 3) == "log");
    // 64 - 43 = 21 columns, 4 rows below the heading. The log: "   0.0 base connecting"
    // (22 characters: 2 rows), "   0.0 arm connecting" (21: 1 row), "   0.0 sensor
    // connecting" (24: 2 rows, the second under the time stamp, 7 columns in). The newest lines
    // that fit whole: sensor and arm (3 rows); base's 2 more would make 5.
    CHECK(row_text(*grid, 14).substr(43) == "   0.0 arm connecting");
    CHECK(row_text(*grid, 15).substr(43) == "   0.0 sensor        ");
    CHECK(row_text(*grid, 16).substr(43) == "       connecting    ");
    CHECK(row_text(*grid, 17).substr(43) == std::string(21, ' '));
  }
  THEN("the last row starts with the e-stop key") {
    CHECK(row_text(*grid, 19).substr(0, 14) == "SPACE/e E-STOP");
  }
  THEN("the header names the program, the state, found / total and the next run") {
    CHECK(row_text(*grid, 0).substr(0, 40) == "fidseek  IDLE  found 0/2  session 0.0 s ");
    CHECK(row_text(*grid, 3).substr(0, 25) == "next stochastic 2.00 cm/s");
    CHECK(row_text(*grid, 4).substr(0, 9) == "config - ");
    CHECK(row_text(*grid, 5).substr(0, 21) == "ready: r starts a run");
  }
}

SCENARIO("An 80 x 24 terminal (a default tmux pane) shows every key on one line") {
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot s = two_fiducials();
  s.phase = MissionPhase::kRunning;
  s.time = 40.0;
  s.run_started = true;
  s.run_time = 3.0;
  s.run_time_left = 12.4;
  s.commanded_speed = 0.0175;
  s.method = fidseek::mission::SearchMethod::kSpiral;
  s.loop.period = 0.01;
  s.loop.jitter = 0.00012;
  s.loop.jitter_p99 = 0.00031;
  s.loop.worst_case = 0.01135;
  s.base_link.state = fidseek::console::LinkState::kConnected;
  s.arm_link.state = fidseek::console::LinkState::kFault;
  static_cast<void>(s.arm_link.set_message("overload j3"));
  model.update(s);
  auto grid = std::make_unique<TextGrid>(80, 24);
  render_console(model, *grid);
  THEN("the keys row names them all, the e-stop first") {
    CHECK(row_text(*grid, 23).substr(0, 79) ==
          "SPACE/e E-STOP  r run  a abort  x reset  p park  m +/- next run  h help  q quit");
  }
  THEN("the run, the links and the loop timing are in the header") {
    CHECK(row_text(*grid, 0).substr(0, 66) ==
          "fidseek  RUNNING  found 0/2  run t 3.0 s  left ~12 s  session 40.0");
    CHECK(row_text(*grid, 3).substr(0, 47) == "run spiral 1.75 cm/s  next stochastic 2.00 cm/s");
    CHECK(row_text(*grid, 1).substr(0, 14) == "base connected");
    // The arm's slot starts at 80 / 3 = 26.
    CHECK(row_text(*grid, 1).substr(26, 21) == "arm fault overload j3");
    CHECK(row_text(*grid, 2).substr(0, 46) == "loop 10.00 ms jitter 0.12 p99 0.31 max 11.35  ");
  }
  WHEN("q is pressed during the run") {
    model.handle_key('q');
    render_console(model, *grid);
    THEN("the notice row asks for y") {
      CHECK(row_text(*grid, 22).find("y quits") != std::string::npos);
    }
  }
  WHEN("h is pressed") {
    model.handle_key('h');
    render_console(model, *grid);
    THEN("the help overlay lists the keys with the speed range") {
      CHECK(screen_contains(*grid, "SPACE or e   E-STOP: base stopped, arm holding"));
      CHECK(screen_contains(*grid, "speed in 0.25 cm/s steps, 1.00 to 3.00 cm/s"));
    }
  }
}

SCENARIO("A terminal below 64 x 20 gets a message, not a garbled screen") {
  ConsoleModel model{ConsoleConfig{}};
  model.update(two_fiducials());
  auto grid = std::make_unique<TextGrid>(80, 24);
  render_console(model, *grid);
  REQUIRE_FALSE(screen_contains(*grid, "too small"));
  WHEN("it is resized to 40 x 5") {
    grid->resize(40, 5);
    render_console(model, *grid);
    THEN("it says what it needs and still names the e-stop key") {
      CHECK(row_text(*grid, 0) == "terminal too small: need 64x20          ");
      CHECK(row_text(*grid, 1).substr(0, 15) == "SPACE/e: E-STOP");
      CHECK(row_text(*grid, 2) == std::string(40, ' '));
    }
  }
  WHEN("only one dimension is short") {
    const std::size_t sizes[2][2] = {{63, 20}, {64, 19}};
    THEN("it is too small either way") {
      for (const auto& size : sizes) {
        grid->resize(size[0], size[1]);
        render_console(model, *grid);
        CHECK(row_text(*grid, 0).substr(0, 18) == "terminal too small");
      }
    }
  }
  WHEN("it is resized to a single cell") {
    grid->resize(1, 1);
    render_console(model, *grid);
    THEN("nothing is drawn outside it") { CHECK(row_text(*grid, 0) == "t"); }
  }
}

SCENARIO("The search view zooms on the fiducial being worked on") {
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot s = two_fiducials();
  s.current_fiducial = 1;
  model.update(s);
  model.handle_key('z');
  // 65 x 26: R = 26 - 9 = 17, L = min(max(3, 8), 11) = 8, map box rows 7..15, inside 63 x 7
  // cells at rows 8..14, columns 1..63 (odd sizes, so the centre of the view is a cell's
  // centre).
  auto grid = std::make_unique<TextGrid>(65, 26);
  render_console(model, *grid);
  THEN("the fiducial is in the middle cell (31, 3) of the view, grid (32, 11)") {
    // A 0.16 m square about (1.14, 0.06): w = max(0.16 / 63, 0.16 / (7 x 2)) = 0.16 / 14,
    // centred, so (1.14, 0.06) is at (31.5, 3.5) cells from the view's corner.
    CHECK(grid->ascii_at(32, 11) == '@');
  }
  THEN("the other fiducial, 1.14 m away, is outside the view") {
    std::size_t others = 0;
    for (std::size_t r = 8; r <= 14; ++r) {
      for (std::size_t c = 1; c <= 63; ++c) {
        others += grid->ascii_at(c, r) == 'O' ? 1 : 0;
      }
    }
    CHECK(others == 0);
  }
}

SCENARIO("A latched e-stop and a long fault are readable in full at 80 x 24") {
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot s = two_fiducials();
  s.phase = MissionPhase::kAborted;
  s.emergency_stopped = true;
  fidseek::console::copy_text(s.config_file, sizeof s.config_file, "/etc/fidseek/fidseek.toml");
  fidseek::console::copy_text(s.run_folder, sizeof s.run_folder,
                              "/var/lib/fidseek/runs/20261215T101010Z-stochastic");
  model.update(s);
  auto grid = std::make_unique<TextGrid>(80, 24);
  render_console(model, *grid);
  THEN("the header says E-STOP LATCHED and the detail row how to reset it") {
    CHECK(row_text(*grid, 0).substr(0, 31) == "fidseek  E-STOP LATCHED  found ");
    CHECK(row_text(*grid, 5).substr(0, 64) ==
          "E-STOP LATCHED: motors held off, no run starts. x then y resets ");
  }
  THEN("the configuration file and the run folder are on row 4, each in its half") {
    CHECK(row_text(*grid, 4).substr(0, 32) == "config /etc/fidseek/fidseek.toml");
    // 40 columns from column 40: "log ", then "..." and the last 33 of the folder's 49
    // characters.
    CHECK(row_text(*grid, 4).substr(40) == "log .../runs/20261215T101010Z-stochastic");
  }
  WHEN("a fault of 105 characters is the cause") {
    const std::string cause =
        "base: pioneer on /tmp/fidseek-e2e-console.abcdef/robot/pioneer: link lost: no SIP for "
        "0.6 s (limit 0.5 s)";
    REQUIRE(cause.size() == 105);
    s.emergency_stopped = false;
    fidseek::console::copy_text(s.fault, sizeof s.fault, cause.c_str());
    model.update(s);
    render_console(model, *grid);
    THEN("FAULT is the state and the cause wraps onto the second detail row, nothing cut") {
      CHECK(row_text(*grid, 0).substr(0, 16) == "fidseek  FAULT  ");
      const std::string detail = "FAULT " + cause;
      // "FAULT " + 105 = 111 characters; the 81st is a space: the break, which row 6 drops.
      REQUIRE(detail[80] == ' ');
      CHECK(row_text(*grid, 5) == detail.substr(0, 80));
      CHECK(row_text(*grid, 6).substr(0, detail.size() - 81) == detail.substr(81));
      CHECK(row_text(*grid, 6).substr(0, 11) == "no SIP for ");
    }
  }
  WHEN("a cause would be cut inside a word at column 80") {
    const std::string cause =
        "sensor: sensor socket /tmp/fidseek-e2e-recovery.Ab3dEf/robot/sensor.sock: active for "
        "more than 1.000 s without a break: sensor stuck on?";
    s.emergency_stopped = false;
    fidseek::console::copy_text(s.fault, sizeof s.fault, cause.c_str());
    model.update(s);
    render_console(model, *grid);
    THEN("the row breaks after the last space that fits; every word is whole on one row") {
      // "FAULT sensor: ... sensor.sock:" is 79 characters, the space after it column 79, and
      // column 80 falls inside "active": the row ends at that space.
      CHECK(row_text(*grid, 5) ==
            "FAULT sensor: sensor socket /tmp/fidseek-e2e-recovery.Ab3dEf/robot/sensor.sock: ");
      CHECK(row_text(*grid, 6).substr(0, 63) ==
            "active for more than 1.000 s without a break: sensor stuck on? ");
    }
  }
}

SCENARIO("Every header row fits 80 columns with the widest values a run can show") {
  // The widest values: 16 fiducials (kMaxFiducials), a run of 999.9 s with ~999 s left, a day
  // of session, negative coordinates, a heading of -180 deg, loop figures at their field
  // widths, the longest method name on both the run and the next run.
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot s;
  for (int k = 0; k < 16; ++k) {
    static_cast<void>(s.fiducials.push_back(Vec2(0.5 + 0.1 * k, 0.3)));
  }
  s.phase = MissionPhase::kRunning;
  s.time = 86399.9;
  s.run_started = true;
  s.run_time = 999.9;
  s.run_time_left = 999.0;
  s.method = fidseek::mission::SearchMethod::kSpiralFilter;
  s.commanded_speed = 0.03;
  s.loop.period = 0.09999;
  s.loop.jitter = 0.00999;
  s.loop.jitter_p99 = 0.00999;
  s.loop.worst_case = 0.12345;
  s.base_valid = true;
  s.base_position = Vec2(-1.234, -0.345);
  s.base_heading = -3.14159265358979323846;
  s.base_speed = -0.03;
  model.update(s);
  for (int k = 0; k < 3; ++k) {
    model.handle_key('m');  // stochastic -> spiral -> bayesian -> spiral-filter
  }
  auto narrow = std::make_unique<TextGrid>(80, 24);
  auto wide = std::make_unique<TextGrid>(200, 24);
  render_console(model, *narrow);
  render_console(model, *wide);
  THEN("rows 0, 2 and 3 end before column 80 on a 200-column screen, so 80 cuts nothing") {
    for (std::size_t row : {0U, 2U, 3U}) {
      const std::string line = row_text(*wide, row);
      INFO("row " << row << ": " << line);
      CHECK(line.find_last_not_of(' ') < 80);
      CHECK(row_text(*narrow, row) == line.substr(0, 80));
    }
  }
  THEN("each row reads as written by hand from its fields") {
    // 7 + 2 + 7 + 2 + 10 + 2 + 13 + 2 + 11 + 2 + 17 = 75 columns.
    CHECK(row_text(*narrow, 0).substr(0, 78) ==
          "fidseek  RUNNING  found 0/16  run t 999.9 s  left ~999 s  session 86399.9 s   ");
    // 44 + 2 + 32 = 78: 99.99 ms fills its 5 columns, 123.45 ms drops a decimal to fit them.
    CHECK(row_text(*narrow, 2) ==
          "loop 99.99 ms jitter 9.99 p99 9.99 max 123.5  base (-1.234, -0.345) m -180 deg  ");
    CHECK(row_text(*narrow, 3).substr(0, 75) ==
          "run spiral-filter 3.00 cm/s  next spiral-filter 2.00 cm/s  base -3.00 cm/s ");
  }
}

SCENARIO("A long log line, a start refused with its reason, wraps in the log pane at 80 x 24") {
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot s = two_fiducials();
  s.time = 12.3;
  model.update(s);
  const std::string note =
      "start refused: base 0.35 m from the start (> 0.02 m); move it back, or r again within "
      "10 s if it is back";
  REQUIRE(model.note(note.c_str()));
  auto grid = std::make_unique<TextGrid>(80, 24);
  render_console(model, *grid);
  // The pane is 80 - 43 = 37 columns; continuation rows start 7 columns in (under the stamp),
  // so they hold 30. Breaks fall after the last space that fits. The layout: R = 24 - 9 = 15,
  // L = max(3, 7) = 7 from row 7 + 8 = 15: the pane's heading on row 15, its lines on rows
  // 16..21; the note's 4 rows are the last of them.
  THEN("the note's rows are the newest in the pane, every word of it on screen") {
    CHECK(row_text(*grid, 18).substr(43) == "  12.3 start refused: base 0.35 m    ");
    CHECK(row_text(*grid, 19).substr(43) == "       from the start (> 0.02 m);    ");
    CHECK(row_text(*grid, 20).substr(43) == "       move it back, or r again      ");
    CHECK(row_text(*grid, 21).substr(43) == "       within 10 s if it is back     ");
  }
}
