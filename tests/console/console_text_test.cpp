// Fixed-width numbers and the fiducial table's rows, each row written out by hand from the
// printf widths documented in fiducial_table.hpp.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "console/fiducial_table.hpp"
#include "console/number_text.hpp"

using fidseek::Vec2;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::format_fiducial_row;
using fidseek::console::format_fixed_width;
using fidseek::mission::FiducialRecord;
using fidseek::mission::FiducialState;

namespace {

std::string fixed(double value, int width, int decimals) {
  char out[32];
  format_fixed_width(value, width, decimals, out, sizeof out);
  return out;
}

std::string row(const ConsoleSnapshot& s, std::size_t i) {
  char out[64];
  REQUIRE(format_fiducial_row(s, i, out, sizeof out));
  return out;
}

}  // namespace

TEST_CASE("Numbers keep their field width, losing decimals first") {
  CHECK(fixed(0.94, 5, 2) == " 0.94");
  CHECK(fixed(-0.5, 5, 2) == "-0.50");
  CHECK(fixed(123.456, 5, 2) == "123.5");
  CHECK(fixed(12345.6, 5, 2) == "12346");
  CHECK(fixed(123456.0, 5, 2) == "#####");
  CHECK(fixed(std::nan(""), 5, 2) == "#####");
  char small[4];
  CHECK_FALSE(format_fixed_width(1.0, 5, 2, small, sizeof small));  // no room for 5 + NUL
  CHECK(std::string(small).empty());
}

SCENARIO("The fiducial table shows each fiducial's state, t_i, e_i and points") {
  ConsoleSnapshot s;
  s.run_time = 12.5;  // the run clock (s.time is the session's)
  s.time = 99.0;
  for (const Vec2& p : {Vec2(0.94, 0.34), Vec2(1.14, 0.32), Vec2(1.37, 0.37), Vec2(1.57, 0.32)}) {
    static_cast<void>(s.fiducials.push_back(p));
    static_cast<void>(s.records.push_back(FiducialRecord{}));
  }
  s.records[0].state = FiducialState::kIntercepted;
  s.records[0].search_time = 1.234;
  s.records[0].position_error = 0.0046;
  s.records[0].points_tried = 17;
  s.records[1].state = FiducialState::kSearching;
  s.records[1].arrival_time = 10.0;
  s.records[1].points_tried = 3;
  s.records[3].state = FiducialState::kMissed;
  s.records[3].points_tried = 40;

  THEN("the header names the columns at the rows' widths") {
    CHECK(std::string(fidseek::console::kFiducialTableHeader) ==
          " #   x m   y m state      t s  e mm pts");
  }
  THEN("an intercepted fiducial shows t_i in s and e_i in mm") {
    CHECK(row(s, 0) == " 1  0.94  0.34 found     1.23   4.6  17");
  }
  THEN("one being searched shows the time since its arrival, 12.5 - 10 s") {
    CHECK(row(s, 1) == " 2  1.14  0.32 search    2.50     -   3");
  }
  THEN("a pending one has only its position") {
    CHECK(row(s, 2) == " 3  1.37  0.37 pending      -     -   -");
  }
  THEN("a missed one has no t_i or e_i, but its points") {
    CHECK(row(s, 3) == " 4  1.57  0.32 missed       -     -  40");
  }
  THEN("every row is as wide as the header") {
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK(row(s, i).size() == std::string(fidseek::console::kFiducialTableHeader).size());
    }
  }
  THEN("a fiducial that does not exist gives no row") {
    char out[64];
    CHECK_FALSE(format_fiducial_row(s, 4, out, sizeof out));
  }
  GIVEN("records not yet filled (before the first run)") {
    s.records.clear();
    THEN("the layout shows as pending") {
      CHECK(row(s, 0) == " 1  0.94  0.34 pending      -     -   -");
    }
  }
}
