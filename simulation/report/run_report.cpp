#include "simulation/report/run_report.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>

#include "algorithms/common/angle.hpp"
#include "simulation/experiment/report_files.hpp"
#include "simulation/experiment/statistics.hpp"

namespace fidseek::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kJitterBinMs = 0.25;  // jitter histogram bin width

// 2-sigma ellipse of a 2x2 covariance as gnuplot's `with ellipses` takes it: full major and
// minor axis lengths and the major axis's angle (deg). Axes 2 * 2 sqrt(lambda).
struct Ellipse {
  double major = 0.0;
  double minor = 0.0;
  double angle_deg = 0.0;
};

Ellipse two_sigma_ellipse(const Mat2& covariance) {
  const Eigen::SelfAdjointEigenSolver<Mat2> solver(covariance);
  const Vec2 lambda = solver.eigenvalues().cwiseMax(0.0);  // ascending
  const Vec2 major_axis = solver.eigenvectors().col(1);
  return {4.0 * std::sqrt(lambda(1)), 4.0 * std::sqrt(lambda(0)),
          std::atan2(major_axis.y(), major_axis.x()) * 180.0 / kPi};
}

// Doubles with 17 significant digits, so a checker reads back the values the report used.
std::ofstream data_file(const std::string& path, const char* columns) {
  std::ofstream out = open_file(path);
  out << std::setprecision(17) << "# " << columns << '\n';
  return out;
}

std::optional<Vec2> true_base_at(const RunReportInputs& in, double mission_time) {
  Vec2 p;
  if (in.truth && in.log.epoch_monotonic_s &&
      true_position_at(*in.truth, *in.log.epoch_monotonic_s + mission_time, p)) {
    return p;
  }
  return std::nullopt;
}

int find_fiducial_event(const RunLogContents& log, const char* kind, int fiducial) {
  for (std::size_t k = 0; k < log.events.size(); ++k) {
    if (log.events[k].kind == kind && log.events[k].fiducial == fiducial) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

std::string millimetres(double metres) { return fixed(metres * 1000.0, 1); }

// Periods between consecutive cycles' inputs (s): the loop's wake-ups as the mission saw them.
std::vector<double> cycle_periods(const RunLogContents& log) {
  std::vector<double> periods;
  for (std::size_t k = 1; k < log.inputs.size(); ++k) {
    periods.push_back(log.inputs[k].inputs.time - log.inputs[k - 1].inputs.time);
  }
  return periods;
}

void write_path(const std::string& folder, const RunReportInputs& in) {
  std::ofstream out = data_file(folder + "/path.dat",
                                "time_s odometry_x_m odometry_y_m belief_x_m belief_y_m "
                                "(cycles with odometry; belief: the replayed mission's)");
  for (std::size_t k = 0; k < in.log.inputs.size(); ++k) {
    const mission::MissionInputs& i = in.log.inputs[k].inputs;
    if (!i.base.valid) {
      continue;
    }
    const bool replayed = k < in.replay.cycles.size();
    out << i.time << ' ' << i.base.position.x() << ' ' << i.base.position.y() << ' '
        << (replayed ? in.replay.cycles[k].belief.x() : kNaN) << ' '
        << (replayed ? in.replay.cycles[k].belief.y() : kNaN) << '\n';
  }
  std::ofstream truth = data_file(folder + "/truth-path.dat", "time_s true_x_m true_y_m");
  if (in.truth && in.log.epoch_monotonic_s && !in.log.inputs.empty()) {
    const double epoch = *in.log.epoch_monotonic_s;
    const double first = in.log.inputs.front().inputs.time;
    const double last = in.log.inputs.back().inputs.time;
    for (const TruthPose& p : in.truth->poses) {
      const double t = p.mono_s - epoch;
      if (t >= first && t <= last) {
        truth << t << ' ' << p.position.x() << ' ' << p.position.y() << '\n';
      }
    }
  }
}

void write_plans_and_points(const std::string& folder, const RunReportInputs& in) {
  std::ofstream plans = data_file(
      folder + "/plans.dat",
      "plan kind(0 approach,1 search,2 replan) fiducial time_s belief_x_m belief_y_m "
      "ellipse_major_m ellipse_minor_m ellipse_angle_deg fiducial_x_m fiducial_y_m points "
      "true_base_x_m true_base_y_m belief_offset_x_m belief_offset_y_m");
  std::ofstream points =
      data_file(folder + "/points.dat",
                "order plan kind fiducial point reached planned_x_m planned_y_m "
                "compensated_x_m compensated_y_m arrive_s started   (execution order; a blank "
                "line between fiducials)");
  if (!in.replay.ran) {
    // Without a replay the log still holds every point reached (its planned position in W).
    int order = 0;
    for (const LoggedEvent& e : in.log.events) {
      if (e.kind == "point_reached") {
        points << order++ << " -1 1 " << e.fiducial << ' ' << e.point << " 1 " << e.position.x()
               << ' ' << e.position.y() << ' ' << kNaN << ' ' << kNaN << ' ' << e.time << " 1\n";
      }
    }
    return;
  }
  int order = 0;
  for (std::size_t p = 0; p < in.replay.plans.size(); ++p) {
    const ReplayedPlan& plan = in.replay.plans[p];
    const Ellipse e =
        plan.has_covariance ? two_sigma_ellipse(plan.belief_covariance) : Ellipse{kNaN, kNaN, kNaN};
    const Vec2 fiducial = in.replay.config.fiducials[static_cast<std::size_t>(plan.fiducial)];
    const std::optional<Vec2> truth = true_base_at(in, plan.time);
    plans << p << ' ' << static_cast<int>(plan.kind) << ' ' << plan.fiducial << ' ' << plan.time
          << ' ' << plan.belief_mean.x() << ' ' << plan.belief_mean.y() << ' ' << e.major << ' '
          << e.minor << ' ' << e.angle_deg << ' ' << fiducial.x() << ' ' << fiducial.y() << ' '
          << plan.points.size() << ' ' << (truth ? truth->x() : kNaN) << ' '
          << (truth ? truth->y() : kNaN) << ' ' << plan.belief_offset.x() << ' '
          << plan.belief_offset.y() << '\n';
    if (p > 0 && in.replay.plans[p - 1].fiducial != plan.fiducial) {
      points << '\n';  // gnuplot's lines join one fiducial's points only
    }
    for (std::size_t k = 0; k < plan.points.size(); ++k) {
      const ReplayedPoint& pt = plan.points[k];
      points << order++ << ' ' << p << ' ' << static_cast<int>(plan.kind) << ' ' << plan.fiducial
             << ' ' << k << ' ' << (pt.reached ? 1 : 0) << ' ' << pt.planned_world.x() << ' '
             << pt.planned_world.y() << ' ' << pt.compensated_world.x() << ' '
             << pt.compensated_world.y() << ' ' << pt.arrive << ' ' << (pt.started ? 1 : 0) << '\n';
    }
  }
}

void write_hits(const std::string& folder, const RunReportInputs& in,
                const std::vector<Vec2>& nominal) {
  std::ofstream hits =
      data_file(folder + "/hits.dat",
                "fiducial time_s x_m y_m e_i_m   (logged intercepted events: the believed tool "
                "ground point; e_i = its distance to p_i)");
  std::ofstream foreign = data_file(folder + "/foreign.dat",
                                    "time_s x_m y_m   (foreign_reflector events: edges ignored)");
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind == "intercepted") {
      const double error = e.fiducial >= 0 && static_cast<std::size_t>(e.fiducial) < nominal.size()
                               ? (e.position - nominal[static_cast<std::size_t>(e.fiducial)]).norm()
                               : kNaN;
      hits << e.fiducial << ' ' << e.time << ' ' << e.position.x() << ' ' << e.position.y() << ' '
           << error << '\n';
    } else if (e.kind == "foreign_reflector") {
      foreign << e.time << ' ' << e.position.x() << ' ' << e.position.y() << '\n';
    }
  }
}

void write_fiducials(const std::string& folder, const RunFigures& figures) {
  std::ofstream out = data_file(folder + "/fiducials.dat",
                                "index nominal_x_m nominal_y_m intercepted t_i_s e_i_m "
                                "points_tried plans true_x_m true_y_m");
  for (const FiducialLine& f : figures.fiducials) {
    const bool hit = f.state == "intercepted";
    out << f.index << ' ' << f.nominal.x() << ' ' << f.nominal.y() << ' ' << (hit ? 1 : 0) << ' '
        << (hit ? f.search_time : kNaN) << ' ' << (hit ? f.error : kNaN) << ' ' << f.points_tried
        << ' ' << f.plans << ' ' << (f.true_position ? f.true_position->x() : kNaN) << ' '
        << (f.true_position ? f.true_position->y() : kNaN) << '\n';
  }
}

void write_timing(const std::string& folder, const RunReportInputs& in, double nominal_period) {
  std::ofstream timing = data_file(folder + "/timing.dat", "cycle time_s period_ms");
  for (std::size_t k = 1; k < in.log.inputs.size(); ++k) {
    timing << in.log.inputs[k].cycle << ' ' << in.log.inputs[k].inputs.time << ' '
           << (in.log.inputs[k].inputs.time - in.log.inputs[k - 1].inputs.time) * 1e3 << '\n';
  }
  std::ofstream histogram =
      data_file(folder + "/jitter.dat",
                "bin_low_ms bin_high_ms bin_centre_ms cycles   (period - nominal period)");
  const std::vector<double> periods = cycle_periods(in.log);
  if (periods.empty()) {
    return;
  }
  std::vector<int> bins;
  int first_bin = std::numeric_limits<int>::max();
  int last_bin = std::numeric_limits<int>::min();
  for (double p : periods) {
    const int bin = static_cast<int>(std::floor((p - nominal_period) * 1e3 / kJitterBinMs));
    first_bin = std::min(first_bin, bin);
    last_bin = std::max(last_bin, bin);
  }
  bins.assign(static_cast<std::size_t>(last_bin - first_bin) + 1, 0);
  for (double p : periods) {
    const int bin = static_cast<int>(std::floor((p - nominal_period) * 1e3 / kJitterBinMs));
    ++bins[static_cast<std::size_t>(bin - first_bin)];
  }
  for (std::size_t b = 0; b < bins.size(); ++b) {
    const double low = (first_bin + static_cast<int>(b)) * kJitterBinMs;
    histogram << low << ' ' << low + kJitterBinMs << ' ' << low + 0.5 * kJitterBinMs << ' '
              << bins[b] << '\n';
  }
}

// Canvas sizes (px): the top-down view, a row of search panels, the timing figure.
constexpr int kFigureWidth = 1200;
constexpr int kTopDownHeight = 700;
constexpr int kSearchRowHeight = 420;

void write_figures(std::ostream& out, const RunReportInputs& in, const RunFigures& figures,
                   const std::string& terminal) {
  // Top-down view, whole run, equal scales.
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
  bool first = true;
  auto extend = [&](const Vec2& p) {
    x_min = first ? p.x() : std::min(x_min, p.x());
    x_max = first ? p.x() : std::max(x_max, p.x());
    y_min = first ? p.y() : std::min(y_min, p.y());
    y_max = first ? p.y() : std::max(y_max, p.y());
    first = false;
  };
  for (const LoggedInput& i : in.log.inputs) {
    if (i.inputs.base.valid) {
      extend(i.inputs.base.position);
    }
  }
  for (const FiducialLine& f : figures.fiducials) {
    extend(f.nominal);
  }
  if (first) {
    extend(Vec2::Zero());
  }
  const double margin = 0.06;
  out << "set terminal " << terminal << " size " << kFigureWidth << "," << kTopDownHeight << "\n"
      << "set output \"topdown.\".ext\n"
      << "set title \"" << in.log.name << ": top-down view (W)"
      << (in.log.complete() ? "" : ", INCOMPLETE log (the run was cut off)") << "\" noenhanced\n"
      << "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\nset size ratio -1\nset grid\n"
      << "set key outside right top box opaque\n"
      << "set xrange [" << x_min - margin << ":" << x_max + margin << "]\n"
      << "set yrange [" << y_min - margin << ":" << y_max + margin << "]\n";
  out << "plot \"path.dat\" using 2:3 with lines lw 3 lc rgb \"#1f4e9c\" title \"odometry\", \\\n"
         "     \"truth-path.dat\" using 2:3 with lines lw 1.5 lc rgb \"#2a9d2a\" title \"true "
         "base\", \\\n"
         "     \"path.dat\" using 4:5 with lines lw 1.5 dt 2 lc rgb \"#e08a00\" title \"believed "
         "base\", \\\n"
         "     \"plans.dat\" using 5:6:7:8:9 with ellipses lc rgb \"#c00000\" title \"2σ belief "
         "at each plan\", \\\n"
         "     \"fiducials.dat\" using 2:3 with points pt 6 ps 2 lc rgb \"black\" title "
         "\"fiducial p_i (nominal)\", \\\n"
         "     \"\" using 9:10 with points pt 1 ps 2 lc rgb \"#2a9d2a\" title \"fiducial (true)\", "
         "\\\n"
         "     \"points.dat\" using ($12==1?$7:1/0):8 with linespoints pt 7 ps 0.5 lw 0.6 lc rgb "
         "\"#7b3294\" title \"points moved to, in order\", \\\n"
         "     \"\" using ($12==0?$7:1/0):8 with points pt 6 ps 0.4 lc rgb \"#c2a5cf\" title "
         "\"planned, not reached\", \\\n"
         "     \"\" using 9:10 with points pt 6 ps 0.4 lc rgb \"#999999\" title \"compensated "
         "(eq. 7)\", \\\n"
         "     \"hits.dat\" using 3:4 with points pt 3 ps 2.5 lw 2 lc rgb \"#c00000\" title "
         "\"sensor fired\", \\\n"
         "     \"foreign.dat\" using 2:3 with points pt 2 ps 2 lc rgb \"#e08a00\" title \"foreign "
         "reflector\"\n\n";
  // Searches: one panel per fiducial, +-45 mm about p_i, in mm.
  const std::size_t n = std::max<std::size_t>(1, figures.fiducials.size());
  const std::size_t columns = std::min<std::size_t>(n, 4);
  const std::size_t rows = (n + columns - 1) / columns;
  out << "set terminal " << terminal << " size " << kFigureWidth << ","
      << kSearchRowHeight * rows + 40 << "\nset output \"searches.\".ext\nset key off\n"
      << "set xlabel \"x - p_i (mm)\"\nset ylabel \"y - p_i (mm)\"\n"
      << "set xrange [-45:45]\nset yrange [-45:45]\nset xtics 15\nset ytics 15\n"
      << "set multiplot layout " << rows << "," << columns << " title \""
      << in.log.name
      // Two lines: on one, the key ran past the 1200 px figure and lost the run's name.
      << ": searches\\n(filled: moved to, in order; pale: planned, not reached; grey: "
         "compensated; "
      << (in.replay.config.method == mission::SearchMethod::kStochastic
              ? "red ring: 2σ region eq. 6 sampled; "
          : mission::uses_belief(in.replay.config.method)
              ? "red ring: 2σ of the belief planned from; "
              : "")
      << "black: aperture; star: hit)\" noenhanced font \",10\"\n";
  for (const FiducialLine& f : figures.fiducials) {
    const std::string i = std::to_string(f.index);
    // Column `c` (m, W) as mm from p_i along x or y.
    const auto dxy = [&f](int c, bool y) {
      return "(1000*($" + std::to_string(c) + "-" + fixed(y ? f.nominal.y() : f.nominal.x(), 17) +
             "))";
    };
    out << "set title \"fiducial " << f.index + 1 << ": " << f.state
        << "\"\n"
        // The ring about p_i - G m_e: the bayesian belief's points aim at p_i less the error
        // they test (G m_e: plans.dat's belief offset, zero for the stochastic method).
        << "plot \"plans.dat\" using ($3==" << i
        << "?-1000*$15:1/0):(-1000*$16):(1000*$7):(1000*$8):9 with "
        << "ellipses lc rgb \"#c00000\", \\\n"
        << "     \"points.dat\" using ($4==" << i << "&&$12==1?" << dxy(7, false)
        << ":1/0):" << dxy(8, true)
        << " with linespoints pt 7 ps 0.6 lw 0.6 lc rgb \"#7b3294\", \\\n"
        << "     \"\" using ($4==" << i << "&&$12==0?" << dxy(7, false) << ":1/0):" << dxy(8, true)
        << " with points pt 6 ps 0.5 lc rgb \"#c2a5cf\", \\\n"
        << "     \"\" using ($4==" << i << "?" << dxy(9, false) << ":1/0):" << dxy(10, true)
        << " with points pt 6 ps 0.5 lc rgb \"#999999\", \\\n"
        << "     \"fiducials.dat\" using ($1==" << i << "?0:1/0):(0):(6.35) with circles lc rgb "
        << "\"black\", \\\n"
        << "     \"hits.dat\" using ($1==" << i << "?" << dxy(3, false) << ":1/0):" << dxy(4, true)
        << " with points pt 3 ps 2.5 lw 2 lc rgb \"#c00000\"\n";
  }
  out << "unset multiplot\nset size noratio\nset xtics autofreq\nset ytics autofreq\n\n";
  // Loop timing: the histogram shows -T .. 2T of jitter; the text says how many lie beyond.
  const double period_ms = 1e3 / in.log.header.rate_hz;
  std::size_t beyond = 0;
  for (double p : cycle_periods(in.log)) {
    beyond += p * 1e3 - period_ms > 2.0 * period_ms ? 1 : 0;
  }
  out << "set terminal " << terminal << " size " << kFigureWidth << ",500\n"
      << "set output \"timing.\".ext\nunset key\nset multiplot layout 1,2 title \"" << in.log.name
      << ": control loop\" noenhanced\n"
      << "set title \"period per cycle\"\nset xlabel \"mission time (s)\"\n"
      << "set ylabel \"period (ms)\"\nset autoscale\nset yrange [0:*]\n"
      << "plot \"timing.dat\" using 2:3 with points pt 7 ps 0.25 lc rgb \"#1f4e9c\", "
      << fixed(period_ms, 3) << " with lines lc rgb \"#c00000\"\n"
      << "set title \"jitter histogram, bins of " << kJitterBinMs << " ms (" << beyond
      << " cycles beyond +" << fixed(2.0 * period_ms, 0) << " ms not shown)\"\n"
      << "set xlabel \"period - nominal (ms)\"\nset ylabel \"cycles\"\nset logscale y\n"
      << "set xrange [" << -period_ms << ":" << 2.0 * period_ms << "]\nset yrange [0.8:*]\n"
      << "set style fill solid 0.6\nplot \"jitter.dat\" using 3:($4>0?$4:1/0):(" << kJitterBinMs
      << ") with boxes lc rgb \"#1f4e9c\"\nunset logscale y\nunset multiplot\n\n";
}

void write_gnuplot_script(std::ostream& out, const RunReportInputs& in, const RunFigures& f) {
  out << "# Figures of one run's report; run `gnuplot plots.gp` in this folder.\n"
         "set datafile commentschars \"#\"\nset datafile missing \"nan\"\n"
         "ext = \"png\"\n";
  write_figures(out, in, f, "pngcairo font \"sans,11\"");
  out << "ext = \"svg\"\n";
  write_figures(out, in, f, "svg dynamic font \"sans,12\"");
}

// The world's rising edge at fiducial i's logged interception (the firmware's edge time is
// the world's, carried over the sensor line): which reflector the beam really reached.
std::string lit_reflector(const RunReportInputs& in, int fiducial) {
  const int hit = find_fiducial_event(in.log, "intercepted", fiducial);
  if (hit < 0 || !in.log.epoch_monotonic_s) {
    return "-";
  }
  const double at = *in.log.epoch_monotonic_s + in.log.events[static_cast<std::size_t>(hit)].time;
  const TruthEdge* nearest = nullptr;
  for (const TruthEdge& e : in.truth->edges) {
    if (e.rising &&
        (nearest == nullptr || std::abs(e.mono_s - at) < std::abs(nearest->mono_s - at))) {
      nearest = &e;
    }
  }
  constexpr double kSameEdge = 0.002;  // s: the line's stamp against the world's edge
  if (nearest == nullptr || std::abs(nearest->mono_s - at) > kSameEdge) {
    return "no world edge within 2 ms";
  }
  const std::string which = "fiducial " + std::to_string(nearest->fiducial + 1);
  return nearest->fiducial == fiducial ? which : "**" + which + "** (not the one searched)";
}

void write_markdown(std::ostream& out, const RunReportInputs& in, const RunFigures& f) {
  const RunLogContents& log = in.log;
  out << "# Run " << log.name << "\n\n";
  if (log.complete()) {
    out << "**Complete** run log";
  } else {
    out << "**INCOMPLETE run log**: this report shows what the log holds.\n\n";
    for (const std::string& d : log.damage) {
      out << "- " << d << "\n";
    }
    out << "\n";
  }
  out << (log.complete() ? " from " : "Written by ") << "fidseek " << log.header.firmware_version
      << " (run log v" << log.header.log_version << "): method " << log.header.method << ", "
      << fixed(log.header.speed_m_s * 100.0, 2) << " cm/s, heading "
      << fixed(log.header.heading_rad, 3) << " rad, seed " << log.header.seed << ", loop "
      << fixed(log.header.rate_hz, 0) << " Hz; " << log.inputs.size() << " cycles logged over "
      << fixed(f.duration_s, 2) << " s. Outcome: "
      << (f.outcome.empty() ? "none logged (the run did not reach its safe stop)" : f.outcome)
      << ". Produced by `" << in.command << "`.\n\n";
  out << "Replay: " << (in.replay.ran ? in.replay.comparison : "not run: " + in.replay.not_run)
      << ".\n\n";

  out << "## Fiducials\n\n| # | p_i x (m) | p_i y (m) | state | t_i (s) | e_i (mm) | points tried "
         "| plans |";
  const bool truth = in.truth.has_value() && !in.truth->fiducials.empty();
  out << (truth ? " true offset x, y (mm) | reflector the world lit at the hit |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n"
                : "\n|---|---|---|---|---|---|---|---|\n");
  for (const FiducialLine& l : f.fiducials) {
    const bool hit = l.state == "intercepted";
    out << "| " << l.index + 1 << " | " << fixed(l.nominal.x(), 3) << " | "
        << fixed(l.nominal.y(), 3) << " | " << l.state << " | "
        << (hit ? fixed(l.search_time, 2) : "-") << " | " << (hit ? millimetres(l.error) : "-")
        << " | " << l.points_tried << " | " << l.plans << " |";
    if (truth) {
      out << ' '
          << (l.true_position ? millimetres((*l.true_position - l.nominal).x()) + ", " +
                                    millimetres((*l.true_position - l.nominal).y())
                              : "-")
          << " | " << lit_reflector(in, l.index) << " |";
    }
    out << '\n';
  }
  out << "\nIntercepted " << f.intercepted << " of " << f.fiducials.size() << ". t_i mean "
      << (f.intercepted > 0
              ? fixed(f.mean_search_time, 2) + " s, worst " + fixed(f.worst_search_time, 2) + " s"
              : "-")
      << "; e_i mean "
      << (f.intercepted > 0
              ? millimetres(f.mean_error) + " mm, worst " + millimetres(f.worst_error) + " mm"
              : "-")
      << ". (t_i: arrival at the expected position to the sensor's rising edge; e_i: distance "
         "from p_i to where the robot believed its tool's ground point was at that edge.)\n\n";
  out << "![top-down view](topdown.png)\n\n![searches](searches.png)\n\n";

  out << "## Plans\n\n| plan | kind | fiducial | t (s) | points | believed base x, y (m) | 2σ "
         "ellipse (mm) |"
      << (in.truth ? " belief error (mm) |\n|---|---|---|---|---|---|---|---|\n"
                   : "\n|---|---|---|---|---|---|---|\n");
  for (std::size_t p = 0; p < in.replay.plans.size(); ++p) {
    const ReplayedPlan& plan = in.replay.plans[p];
    const Ellipse e = plan.has_covariance ? two_sigma_ellipse(plan.belief_covariance) : Ellipse{};
    out << "| " << p << " | " << to_string(plan.kind) << " | " << plan.fiducial + 1 << " | "
        << fixed(plan.time, 2) << " | " << plan.points.size() << " | "
        << fixed(plan.belief_mean.x(), 4) << ", " << fixed(plan.belief_mean.y(), 4) << " | "
        << (plan.has_covariance ? millimetres(e.major) + " x " + millimetres(e.minor) : "-")
        << " |";
    if (in.truth) {
      const std::optional<Vec2> t = true_base_at(in, plan.time);
      out << ' ' << (t ? millimetres((plan.belief_mean - *t).norm()) : "-") << " |";
    }
    out << '\n';
  }
  if (!in.replay.ran) {
    out << "\n(no replay: the points drawn are those the log reports reached)\n";
  } else if (in.replay.config.method == mission::SearchMethod::kStochastic &&
             in.replay.config.sampling == mission::SamplingCovariance::kPredicted) {
    out << "\n(sampling = predicted: the ellipse is the last update's covariance, narrower than "
           "the prediction the sampler drew from)\n";
  } else if (mission::uses_belief(in.replay.config.method)) {
    out << "\n(" << mission::to_string(in.replay.config.method)
        << ": the base and ellipse are the belief's mean and 2σ moments when it planned, after "
           "the misses told to it, as the planner maps them to that time; its prior is the "
           "filter's prediction widened by the aim error and a heavier tail, and what misses "
           "leave is no Gaussian)\n";
  }

  out << "\n## Simulated world's truth\n\n";
  if (!in.truth) {
    out << "None: " << in.truth_source << ".\n\n";
  } else {
    double worst = 0.0;
    double sum_sq = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < in.replay.cycles.size(); ++k) {
      const std::optional<Vec2> t = true_base_at(in, in.replay.cycles[k].time);
      if (t) {
        const double d = (in.replay.cycles[k].belief - *t).norm();
        worst = std::max(worst, d);
        sum_sq += d * d;
        ++count;
      }
    }
    out << "From `" << in.truth_source << "` (" << in.truth->header.substr(2) << "), aligned by "
        << "the log's CLOCK_MONOTONIC epoch. Believed base against the true base over " << count
        << " cycles: rms " << (count > 0 ? millimetres(std::sqrt(sum_sq / count)) : "-")
        << " mm, worst " << (count > 0 ? millimetres(worst) : "-")
        << " mm. The true path is drawn green in the top-down view.\n\n";
  }

  out << "## Control loop\n\n";
  const std::vector<double> periods = cycle_periods(log);
  if (!periods.empty()) {
    const Distribution d = describe(periods);
    const double nominal = 1.0 / log.header.rate_hz;
    double rms = 0.0;
    double worst = 0.0;
    for (double p : periods) {
      rms += (p - nominal) * (p - nominal);
      worst = std::max(worst, std::abs(p - nominal));
    }
    rms = std::sqrt(rms / static_cast<double>(periods.size()));
    out << "From the logged cycle times (" << periods.size() << " periods): mean "
        << fixed(d.mean * 1e3, 3) << " ms (nominal " << fixed(nominal * 1e3, 3) << "), median "
        << fixed(d.median * 1e3, 3) << ", min " << fixed(d.min * 1e3, 3) << ", max "
        << fixed(d.max * 1e3, 3) << " ms; jitter rms " << fixed(rms * 1e3, 3) << " ms, worst "
        << fixed(worst * 1e3, 3) << " ms.\n\n";
  }
  if (!log.loop_statistics.empty()) {
    const LoggedLoopStatistics& p = log.loop_statistics.back();
    out << "The loop's own statistics (last P record, cycle " << p.cycle << ", " << p.cycles
        << " cycles): period " << fixed(p.period_mean * 1e3, 3) << " ms ("
        << fixed(p.period_min * 1e3, 3) << " .. " << fixed(p.period_max * 1e3, 3)
        << "), jitter rms " << fixed(p.jitter_rms * 1e3, 3) << " ms, max "
        << fixed(p.jitter_max * 1e3, 3) << " ms, wake-up latency mean "
        << fixed(p.latency_mean * 1e3, 3) << " ms, max " << fixed(p.latency_max * 1e3, 3)
        << " ms, work mean " << fixed(p.work_mean * 1e3, 3) << " ms, max "
        << fixed(p.work_max * 1e3, 3) << " ms, **overruns " << p.overruns << "**.\n\n";
  } else {
    out << "No loop statistics record (P) in the log.\n\n";
  }
  out << "![loop timing](timing.png)\n\n## Faults and stops\n\n";
  if (log.faults.empty()) {
    out << "No fault recorded.\n";
  }
  for (const LoggedFault& fault : log.faults) {
    out << "- fault, cycle " << fault.cycle << ", t = " << fixed(fault.time, 3) << " s, "
        << fault.device << ": " << fault.message << "\n";
  }
  for (const LoggedNote& note : log.notes) {
    if (note.text.rfind("stop (", 0) == 0 || note.text.rfind("closed:", 0) == 0 ||
        note.text.find("e-stop") != std::string::npos) {
      out << "- note, cycle " << note.cycle << ", t = " << fixed(note.time, 3)
          << " s: " << note.text << "\n";
    }
  }
  for (const LoggedEvent& e : log.events) {
    if (e.kind == "plan_failed" || e.kind == "sensor_stuck" || e.kind == "run_aborted") {
      out << "- mission event, t = " << fixed(e.time, 3) << " s: " << e.kind << " (fiducial "
          << e.fiducial + 1 << ", code " << e.code << ")\n";
    }
  }
  out << "\nData: path.dat, truth-path.dat, plans.dat, points.dat, hits.dat, foreign.dat, "
         "fiducials.dat, timing.dat, jitter.dat; figures: plots.gp (PNG and SVG).\n";
}

}  // namespace

RunFigures run_figures(const RunReportInputs& in) {
  RunFigures f;
  f.name = in.log.name;
  f.method = in.log.header.method;
  f.speed_m_s = in.log.header.speed_m_s;
  f.complete = in.log.complete();
  f.outcome = in.log.outcome();
  f.duration_s = in.log.inputs.empty() ? 0.0 : in.log.inputs.back().inputs.time;
  std::vector<Vec2> nominal;
  if (in.replay.ran) {
    nominal.assign(in.replay.config.fiducials.begin(), in.replay.config.fiducials.end());
  } else if (in.log.config_text) {
    try {
      const mission::MissionConfig c = mission_config_of(in.log);
      nominal.assign(c.fiducials.begin(), c.fiducials.end());
    } catch (const std::exception&) {
      // no nominal positions: the table stays empty
    }
  }
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    FiducialLine line;
    line.index = static_cast<int>(i);
    line.nominal = nominal[i];
    if (in.replay.ran && i < in.replay.records.size()) {
      const mission::FiducialRecord& r = in.replay.records[i];
      line.state = mission::to_string(r.state);
      line.search_time = r.search_time;
      line.error = r.position_error;
      line.points_tried = r.points_tried;
      line.plans = r.plans;
    } else {
      // From the events alone: state and e_i; t_i needs the arrival time, which only the
      // mission knows (replay) or the summary holds.
      const int hit = find_fiducial_event(in.log, "intercepted", line.index);
      line.state = hit >= 0                                                 ? "intercepted"
                   : find_fiducial_event(in.log, "missed", line.index) >= 0 ? "missed"
                                                                            : "pending";
      line.search_time = kNaN;
      line.error = hit >= 0
                       ? (in.log.events[static_cast<std::size_t>(hit)].position - nominal[i]).norm()
                       : kNaN;
      for (const LoggedEvent& e : in.log.events) {
        line.points_tried += e.kind == "point_reached" && e.fiducial == line.index ? 1 : 0;
        line.plans +=
            (e.kind == "search_started" || e.kind == "replanned") && e.fiducial == line.index;
      }
    }
    if (in.truth && i < in.truth->fiducials.size()) {
      line.true_position = in.truth->fiducials[i];
    }
    if (line.state == "intercepted") {
      ++f.intercepted;
      f.mean_search_time += line.search_time;
      f.mean_error += line.error;
      f.worst_search_time = std::max(f.worst_search_time, line.search_time);
      f.worst_error = std::max(f.worst_error, line.error);
    }
    f.fiducials.push_back(line);
  }
  if (f.intercepted > 0) {
    f.mean_search_time /= f.intercepted;
    f.mean_error /= f.intercepted;
  }
  return f;
}

void write_run_report(const std::string& folder, const RunReportInputs& in) {
  make_folder(folder);
  const RunFigures figures = run_figures(in);
  std::vector<Vec2> nominal;
  for (const FiducialLine& l : figures.fiducials) {
    nominal.push_back(l.nominal);
  }
  write_path(folder, in);
  write_plans_and_points(folder, in);
  write_hits(folder, in, nominal);
  write_fiducials(folder, figures);
  write_timing(folder, in, 1.0 / in.log.header.rate_hz);
  {
    std::ofstream script = open_file(folder + "/plots.gp");
    write_gnuplot_script(script, in, figures);
  }
  std::ofstream report = open_file(folder + "/report.md");
  write_markdown(report, in, figures);
}

}  // namespace fidseek::sim
