#include "console/top_down_view.hpp"

#include <cmath>

#include "algorithms/common/angle.hpp"

namespace fidseek::console {
namespace {

constexpr double kMinimumExtent = 1e-3;  // m

void include(ViewBounds& b, bool& any, const Vec2& p) {
  if (!p.allFinite()) {
    return;
  }
  if (!any) {
    b = ViewBounds{p.x(), p.x(), p.y(), p.y()};
    any = true;
    return;
  }
  b.x_min = std::fmin(b.x_min, p.x());
  b.x_max = std::fmax(b.x_max, p.x());
  b.y_min = std::fmin(b.y_min, p.y());
  b.y_max = std::fmax(b.y_max, p.y());
}

ViewBounds square_about(const Vec2& centre, double half) {
  return ViewBounds{centre.x() - half, centre.x() + half, centre.y() - half, centre.y() + half};
}

// The footprint: a base_length x base_width rectangle about the base centre, x of B forward.
bool inside_footprint(const Vec2& p, const ConsoleSnapshot& s, const ConsoleConfig& config) {
  const Vec2 in_base = rotate(-s.base_heading, p - s.base_position);
  return std::fabs(in_base.x()) <= 0.5 * config.base_length &&
         std::fabs(in_base.y()) <= 0.5 * config.base_width;
}

char fiducial_symbol(mission::FiducialState state, bool current) {
  switch (state) {
    case mission::FiducialState::kIntercepted:
      return '*';
    case mission::FiducialState::kMissed:
      return 'X';
    case mission::FiducialState::kApproaching:
    case mission::FiducialState::kSearching:
      return '@';
    case mission::FiducialState::kPending:
      break;
  }
  return current ? '@' : 'O';
}

Style fiducial_style(mission::FiducialState state) {
  switch (state) {
    case mission::FiducialState::kIntercepted:
      return Style::kGood;
    case mission::FiducialState::kMissed:
      return Style::kAlarm;
    case mission::FiducialState::kApproaching:
    case mission::FiducialState::kSearching:
      return Style::kWarning;
    case mission::FiducialState::kPending:
      break;
  }
  return Style::kTitle;
}

}  // namespace

bool ViewMapping::cell_of(const Vec2& p, std::size_t& column, std::size_t& row) const {
  if (!p.allFinite()) {
    return false;
  }
  const double c = std::floor((p.x() - x_left) / cell_width);
  const double r = std::floor((y_top - p.y()) / cell_height);
  if (c < 0.0 || r < 0.0 || c >= static_cast<double>(columns) || r >= static_cast<double>(rows)) {
    return false;
  }
  column = static_cast<std::size_t>(c);
  row = static_cast<std::size_t>(r);
  return true;
}

Vec2 ViewMapping::centre_of(std::size_t column, std::size_t row) const {
  return Vec2(x_left + (static_cast<double>(column) + 0.5) * cell_width,
              y_top - (static_cast<double>(row) + 0.5) * cell_height);
}

ViewMapping fit_view(const ViewBounds& bounds, std::size_t columns, std::size_t rows,
                     double cell_aspect) {
  ViewMapping m;
  m.columns = columns;
  m.rows = rows;
  if (columns == 0 || rows == 0) {
    return m;
  }
  const double span_x = std::fmax(bounds.x_max - bounds.x_min, kMinimumExtent);
  const double span_y = std::fmax(bounds.y_max - bounds.y_min, kMinimumExtent);
  const double cols = static_cast<double>(columns);
  const double rws = static_cast<double>(rows);
  // The smallest w with cols w >= span_x and rows (aspect w) >= span_y.
  m.cell_width = std::fmax(span_x / cols, span_y / (rws * cell_aspect));
  m.cell_height = cell_aspect * m.cell_width;
  m.x_left = 0.5 * (bounds.x_min + bounds.x_max) - 0.5 * cols * m.cell_width;
  m.y_top = 0.5 * (bounds.y_min + bounds.y_max) + 0.5 * rws * m.cell_height;
  return m;
}

ViewBounds layout_bounds(const ConsoleSnapshot& s, const ConsoleConfig& config) {
  ViewBounds b;
  bool any = false;
  for (const Vec2& p : s.fiducials) {
    include(b, any, p);
  }
  if (s.base_valid) {
    const double hl = 0.5 * config.base_length;
    const double hw = 0.5 * config.base_width;
    const Vec2 corners[4] = {Vec2(hl, hw), Vec2(hl, -hw), Vec2(-hl, hw), Vec2(-hl, -hw)};
    for (const Vec2& corner : corners) {
      include(b, any, s.base_position + rotate(s.base_heading, corner));
    }
  }
  for (const Vec2& p : s.plan_points) {
    include(b, any, p);
  }
  if (s.tool_valid) {
    include(b, any, s.tool_point);
  }
  if (!any) {
    return square_about(Vec2::Zero(), 0.5);
  }
  b.x_min -= kViewMargin;
  b.x_max += kViewMargin;
  b.y_min -= kViewMargin;
  b.y_max += kViewMargin;
  return b;
}

ViewBounds search_bounds(const ConsoleSnapshot& s, const ConsoleConfig& config) {
  const double half = config.search_view_half_size;
  if (s.current_fiducial >= 0 &&
      static_cast<std::size_t>(s.current_fiducial) < s.fiducials.size()) {
    return square_about(s.fiducials[static_cast<std::size_t>(s.current_fiducial)], half);
  }
  if (s.tool_valid) {
    return square_about(s.tool_point, half);
  }
  if (s.base_valid) {
    return square_about(s.base_position, half);
  }
  return square_about(Vec2::Zero(), half);
}

char heading_arrow(double theta) {
  if (!std::isfinite(theta)) {
    return '?';
  }
  // Octant of theta, 0 centred on +x, counter-clockwise.
  const double turns = theta / (2.0 * kPi);
  const double octant = std::floor((turns - std::floor(turns)) * 8.0 + 0.5);
  static constexpr char kArrows[8] = {'>', '/', '^', '\\', '<', '/', 'v', '\\'};
  return kArrows[static_cast<std::size_t>(octant) % 8];
}

void draw_top_down_view(const ConsoleSnapshot& s, const ConsoleConfig& config,
                        const ViewMapping& mapping, const GridRect& area, TextGrid& grid) {
  grid.fill(area.column, area.row, area.width, area.height, ' ');
  const auto plot = [&](const Vec2& p, char c, Style style) {
    std::size_t column = 0;
    std::size_t row = 0;
    if (mapping.cell_of(p, column, row) && column < area.width && row < area.height) {
      grid.put(area.column + column, area.row + row, c, style);
    }
  };

  // The footprint's outline: cells whose centre is inside, with a 4-neighbour outside.
  if (s.base_valid) {
    for (std::size_t r = 0; r < area.height && r < mapping.rows; ++r) {
      for (std::size_t c = 0; c < area.width && c < mapping.columns; ++c) {
        const Vec2 centre = mapping.centre_of(c, r);
        if (!inside_footprint(centre, s, config)) {
          continue;
        }
        const Vec2 dx(mapping.cell_width, 0.0);
        const Vec2 dy(0.0, mapping.cell_height);
        const bool edge = !inside_footprint(centre + dx, s, config) ||
                          !inside_footprint(centre - dx, s, config) ||
                          !inside_footprint(centre + dy, s, config) ||
                          !inside_footprint(centre - dy, s, config);
        if (edge) {
          grid.put(area.column + c, area.row + r, '#', Style::kDim);
        }
      }
    }
  }
  for (std::size_t k = 0; k < s.plan_points.size(); ++k) {
    const bool visited = k < s.plan_visited;
    plot(s.plan_points[k], visited ? 'o' : '.', visited ? Style::kNormal : Style::kDim);
  }
  if (s.tool_valid) {
    plot(s.tool_point, '+', Style::kTitle);
  }
  for (std::size_t i = 0; i < s.fiducials.size(); ++i) {
    const mission::FiducialState state =
        i < s.records.size() ? s.records[i].state : mission::FiducialState::kPending;
    const bool current = static_cast<int>(i) == s.current_fiducial;
    plot(s.fiducials[i], fiducial_symbol(state, current), fiducial_style(state));
  }
  if (s.base_valid) {
    plot(s.base_position, heading_arrow(s.base_heading), Style::kTitle);
  }
}

}  // namespace fidseek::console
