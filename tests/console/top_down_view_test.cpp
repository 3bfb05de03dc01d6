// The top-down view's mapping from W to cells and what it draws where, each cell computed by
// hand from the mapping documented in top_down_view.hpp.

#include <catch2/catch.hpp>
#include <cmath>

#include "console/top_down_view.hpp"

using fidseek::Vec2;
using fidseek::console::ConsoleConfig;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::fit_view;
using fidseek::console::GridRect;
using fidseek::console::heading_arrow;
using fidseek::console::TextGrid;
using fidseek::console::ViewBounds;
using fidseek::console::ViewMapping;
using fidseek::mission::FiducialRecord;
using fidseek::mission::FiducialState;

namespace {

constexpr double kPi = 3.14159265358979323846;

// 20 x 10 cells of 0.1 m x 0.2 m, column 0 starting at x = -1, row 0 ending at y = 1: the view
// covers x in [-1, 1), y in (-1, 1].
ViewMapping hand_mapping() {
  ViewMapping m;
  m.x_left = -1.0;
  m.y_top = 1.0;
  m.cell_width = 0.1;
  m.cell_height = 0.2;
  m.columns = 20;
  m.rows = 10;
  return m;
}

}  // namespace

SCENARIO("fit_view shows the bounds whole, centred, with the cells' aspect") {
  GIVEN("bounds 1 m x 0.5 m on 10 x 5 cells twice as tall as wide") {
    const ViewMapping m = fit_view(ViewBounds{0.0, 1.0, 0.0, 0.5}, 10, 5, 2.0);
    THEN("w = max(1 / 10, 0.5 / (5 x 2)) = 0.1 m, h = 0.2 m, centred on (0.5, 0.25)") {
      CHECK(m.cell_width == Approx(0.1));
      CHECK(m.cell_height == Approx(0.2));
      CHECK(m.x_left == Approx(0.0));
      CHECK(m.y_top == Approx(0.75));  // 0.25 + 5 x 0.2 / 2
    }
    THEN("points land in the cells they fall in") {
      std::size_t c = 99;
      std::size_t r = 99;
      REQUIRE(m.cell_of(Vec2(0.05, 0.7), c, r));
      CHECK((c == 0 && r == 0));
      REQUIRE(m.cell_of(Vec2(0.95, 0.0), c, r));  // row floor(0.75 / 0.2) = 3
      CHECK((c == 9 && r == 3));
      CHECK_FALSE(m.cell_of(Vec2(1.2, 0.0), c, r));
      CHECK_FALSE(m.cell_of(Vec2(0.5, 0.8), c, r));
      CHECK_FALSE(m.cell_of(Vec2(std::nan(""), 0.0), c, r));
    }
  }
  GIVEN("tall bounds, 0.2 m x 2 m, on the same cells") {
    const ViewMapping m = fit_view(ViewBounds{0.0, 0.2, 0.0, 2.0}, 10, 5, 2.0);
    THEN("the height decides: w = 2 / (5 x 2) = 0.2 m") {
      CHECK(m.cell_width == Approx(0.2));
      CHECK(m.cell_height == Approx(0.4));
      CHECK(m.x_left == Approx(0.1 - 1.0));
    }
  }
}

SCENARIO("The view draws the base, the plan, the tool and the fiducials where they are") {
  ConsoleConfig config;  // footprint 0.511 m x 0.425 m
  ConsoleSnapshot s;
  TextGrid grid(20, 10);
  const ViewMapping m = hand_mapping();
  const GridRect all{0, 0, 20, 10};

  GIVEN("the base at the origin heading along +x") {
    s.base_valid = true;
    draw_top_down_view(s, config, m, all, grid);
    THEN("its centre cell (floor(1 / 0.1), floor(1 / 0.2)) = (10, 5) shows the heading") {
      CHECK(grid.ascii_at(10, 5) == '>');
    }
    THEN("its footprint covers the cells with centres inside |x| <= 0.2555, |y| <= 0.2125") {
      // Centres x = -1 + (c + 0.5) 0.1: columns 7..12; y = 1 - (r + 0.5) 0.2: rows 4 and 5.
      // Two rows deep, every covered cell is an edge cell.
      for (std::size_t c = 7; c <= 12; ++c) {
        CHECK(grid.ascii_at(c, 4) == '#');
        if (c != 10) {
          CHECK(grid.ascii_at(c, 5) == '#');
        }
      }
      CHECK(grid.ascii_at(6, 4) == ' ');
      CHECK(grid.ascii_at(13, 4) == ' ');
      CHECK(grid.ascii_at(7, 3) == ' ');
      CHECK(grid.ascii_at(7, 6) == ' ');
    }
  }
  GIVEN("fiducials in each state") {
    const Vec2 points[4] = {Vec2(-0.95, 0.95), Vec2(0.55, 0.45), Vec2(0.15, -0.35),
                            Vec2(0.95, -0.95)};
    const FiducialState states[4] = {FiducialState::kIntercepted, FiducialState::kSearching,
                                     FiducialState::kPending, FiducialState::kMissed};
    for (std::size_t i = 0; i < 4; ++i) {
      static_cast<void>(s.fiducials.push_back(points[i]));
      FiducialRecord record;
      record.state = states[i];
      static_cast<void>(s.records.push_back(record));
    }
    s.current_fiducial = 1;
    draw_top_down_view(s, config, m, all, grid);
    THEN("each symbol sits in its cell: column floor((x + 1) / 0.1), row floor((1 - y) / 0.2)") {
      CHECK(grid.ascii_at(0, 0) == '*');   // (-0.95, 0.95): (0.5, 0.25)
      CHECK(grid.ascii_at(15, 2) == '@');  // (0.55, 0.45): (15.5, 2.75)
      CHECK(grid.ascii_at(11, 6) == 'O');  // (0.15, -0.35): (11.5, 6.75)
      CHECK(grid.ascii_at(19, 9) == 'X');  // (0.95, -0.95): (19.5, 9.75)
    }
  }
  GIVEN("a plan of three points, the first visited, and the tool") {
    static_cast<void>(s.plan_points.push_back(Vec2(-0.45, 0.65)));  // (5.5, 1.75)
    static_cast<void>(s.plan_points.push_back(Vec2(-0.35, 0.65)));  // (6.5, 1.75)
    static_cast<void>(s.plan_points.push_back(Vec2(-0.25, 0.65)));  // (7.5, 1.75)
    s.plan_visited = 1;
    s.tool_valid = true;
    s.tool_point = Vec2(-0.05, 0.05);  // (9.5, 4.75)
    draw_top_down_view(s, config, m, all, grid);
    THEN("visited is o, planned is ., the tool is +") {
      CHECK(grid.ascii_at(5, 1) == 'o');
      CHECK(grid.ascii_at(6, 1) == '.');
      CHECK(grid.ascii_at(7, 1) == '.');
      CHECK(grid.ascii_at(9, 4) == '+');
    }
  }
  GIVEN("a view drawn into a rectangle offset in the grid") {
    TextGrid big(30, 15);
    static_cast<void>(s.fiducials.push_back(Vec2(0.15, -0.35)));  // cell (11, 6) of the view
    draw_top_down_view(s, config, m, GridRect{3, 2, 20, 10}, big);
    THEN("the cell is shifted by the rectangle's corner") { CHECK(big.ascii_at(14, 8) == 'O'); }
  }
}

TEST_CASE("The heading arrow points where the base heads") {
  CHECK(heading_arrow(0.0) == '>');
  CHECK(heading_arrow(kPi / 4.0) == '/');
  CHECK(heading_arrow(kPi / 2.0) == '^');
  CHECK(heading_arrow(3.0 * kPi / 4.0) == '\\');
  CHECK(heading_arrow(kPi) == '<');
  CHECK(heading_arrow(-kPi / 2.0) == 'v');
  CHECK(heading_arrow(2.0 * kPi - 0.1) == '>');
  CHECK(heading_arrow(-kPi / 4.0) == '\\');
}
