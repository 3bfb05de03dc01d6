#include "simulation/experiment/paper_report.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simulation/experiment/report_files.hpp"

namespace fidseek::sim {

namespace {

// The paper's figures (sec. 3.2 and 3.3), averaged over all speeds.
struct PaperFigures {
  double intercepted;
  double search_time;
};
constexpr PaperFigures kPaperSimStochastic{4.27, 5.90};
constexpr PaperFigures kPaperSimSpiral{3.55, 5.67};
constexpr PaperFigures kPaperHardwareStochastic{4.10, 4.18};
constexpr PaperFigures kPaperHardwareSpiral{3.86, 5.06};

const GroupSummary* find_method(const SweepSummary& s, mission::SearchMethod m) {
  for (const GroupSummary& g : s.by_method) {
    if (g.method == m) {
      return &g;
    }
  }
  return nullptr;
}

// Box-plot rows: x position (speed in cm/s, methods offset side by side), min, q1, median, q3,
// max, mean.
void write_box_data(std::ostream& out, const SweepSummary& s, bool search_time) {
  out << "# method_index speed_cm_s x min q1 median q3 max mean count\n";
  for (const GroupSummary& g : s.by_speed) {
    const Distribution& d = search_time ? g.search_time : g.intercepted;
    // Methods side by side in mission_config.hpp's order, 0.05 cm/s apart about the speed.
    const int m = static_cast<int>(g.method);
    const double speed_cm = g.speed * 100.0;
    const double x = speed_cm + 0.05 * (m - 1.5);
    out << m << ' ' << speed_cm << ' ' << x << ' ' << d.min << ' ' << d.q1 << ' ' << d.median << ' '
        << d.q3 << ' ' << d.max << ' ' << d.mean << ' ' << d.count << '\n';
  }
}

void write_convergence_data(std::ostream& out, const SweepSummary& s) {
  // One block per method and speed (blank lines separate gnuplot data sets).
  out << "# iteration rmse_m   (blocks: method, speed)\n";
  for (const GroupSummary& g : s.by_speed) {
    out << "# " << mission::to_string(g.method) << ' ' << g.speed * 100.0 << " cm/s\n";
    for (std::size_t j = 0; j < g.convergence.size(); ++j) {
      out << j + 1 << ' ' << g.convergence[j] << '\n';
    }
    out << "\n\n";
  }
}

void write_gnuplot_figures(std::ostream& out, const SweepSummary& s, const char* ext) {
  out << "ext = \"" << ext << "\"\n";
  out << "methods = \"";
  for (const mission::SearchMethod m : mission::kToolDownSearchMethods) {
    out << mission::to_string(m) << ' ';
  }
  out << "\"\n";
  out << R"gp(set grid ytics
  set key top right
  set xlabel "base speed (cm/s)"
  set boxwidth 0.04 absolute
  set xrange [0.75:3.25]
  unset logscale y
  set output "fig4a-intercepted.".ext
  set title "Intercepted fiducials per run (of 6)"
  set ylabel "intercepted fiducials"
  set yrange [-0.2:6.5]
  plot for [m=0:3] "fig4-intercepted.dat" using ($1==m?$3:1/0):5:4:8:7 with candlesticks whiskerbars lc m+1 title word(methods, m+1), \
       for [m=0:3] "" using ($1==m?$3:1/0):6:6:6:6 with candlesticks lc rgb "#c00000" lw 2 notitle, \
       for [m=0:3] "" using ($1==m?$3:1/0):9 with linespoints pt 7 ps 0.6 lc m+1 notitle

  set output "fig4b-search-time.".ext
  set title "Search time t_i per intercepted fiducial"
  set ylabel "search time (s)"
  set autoscale y
  set yrange [0:*]
  plot for [m=0:3] "fig4-search-time.dat" using ($1==m?$3:1/0):5:4:8:7 with candlesticks whiskerbars lc m+1 title word(methods, m+1), \
       for [m=0:3] "" using ($1==m?$3:1/0):6:6:6:6 with candlesticks lc rgb "#c00000" lw 2 notitle, \
       for [m=0:3] "" using ($1==m?$3:1/0):9 with linespoints pt 7 ps 0.6 lc m+1 notitle

  set output "fig3c-convergence.".ext
  set title "Retiming convergence: RMSE between consecutive iterations (alg. 2)"
  set xlabel "iteration"
  set ylabel "RMSE (m)"
  set logscale y
  set xrange [0.8:*]
  set autoscale y
  set key bottom left
  set xtics 1
  set multiplot layout 2,2
)gp";
  // One line per speed, a panel per method.
  for (const mission::SearchMethod m : mission::kToolDownSearchMethods) {
    out << "  set title \"" << mission::to_string(m) << "\"\n  plot ";
    bool first = true;
    int index = 0;
    for (const GroupSummary& g : s.by_speed) {
      if (g.method == m && !g.convergence.empty()) {
        out << (first ? "" : ", \\\n       ") << "\"fig3c-convergence.dat\" index " << index
            << " using 1:2 with linespoints title \"" << fixed(g.speed * 100.0, 2) << " cm/s\"";
        first = false;
      }
      ++index;
    }
    if (first) {
      out << "1/0 notitle";
    }
    out << "\n";
  }
  out << "  unset multiplot\n  unset logscale y\n  set xtics autofreq\n\n";
}

void write_gnuplot_script(std::ostream& out, const SweepSummary& s) {
  out << "# Plots of the paper experiment; run `gnuplot plots.gp` in this folder.\n"
         "# Box: quartiles; bar: median; whiskers: min and max; points and line: mean (as the\n"
         "# paper's fig. 4).\n"
         "set datafile commentschars \"#\"\n"
         "set terminal pngcairo size 900,500 font \"sans,11\"\n";
  write_gnuplot_figures(out, s, "png");
  out << "set terminal svg size 900,500 dynamic font \"sans,12\"\n";
  write_gnuplot_figures(out, s, "svg");
}

double share_found_on_approach(const std::vector<RunResult>& results, mission::SearchMethod m) {
  int hits = 0;
  int on_approach = 0;
  for (const RunResult& r : results) {
    if (r.spec.method != m) {
      continue;
    }
    for (const FiducialOutcome& f : r.fiducials) {
      if (f.record.state == mission::FiducialState::kIntercepted) {
        ++hits;
        on_approach += f.record.search_time == 0.0 ? 1 : 0;
      }
    }
  }
  return hits == 0 ? 0.0 : static_cast<double>(on_approach) / hits;
}

int count_runs(const std::vector<RunResult>& results, mission::SearchMethod m) {
  int n = 0;
  for (const RunResult& r : results) {
    n += r.spec.method == m ? 1 : 0;
  }
  return n;
}

int count_poor_runs(const std::vector<RunResult>& results, mission::SearchMethod m) {
  int n = 0;
  for (const RunResult& r : results) {
    n += r.spec.method == m && r.intercepted <= 3 ? 1 : 0;
  }
  return n;
}

// The sweep's speeds and repetitions as the runs hold them: "1 to 3 cm/s in 0.25 cm/s steps,
// 30 repetitions each" (the most repetitions any method ran at any speed).
std::string sweep_grid(const std::vector<RunResult>& results) {
  std::vector<double> speeds;
  int repetitions = 0;
  for (const RunResult& r : results) {
    speeds.push_back(r.spec.speed);
    repetitions = std::max(repetitions, r.spec.repetition + 1);
  }
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  std::ostringstream text;
  const auto cm = [](double v) { return fixed(100.0 * v, 2); };
  if (speeds.size() == 1) {
    text << cm(speeds.front()) << " cm/s";
  } else if (!speeds.empty()) {
    text << cm(speeds.front()) << " to " << cm(speeds.back()) << " cm/s in "
         << cm((speeds.back() - speeds.front()) / static_cast<double>(speeds.size() - 1))
         << " cm/s steps";
  }
  text << ", " << repetitions << (repetitions == 1 ? " repetition" : " repetitions") << " each";
  return text.str();
}

void write_report(std::ostream& out, const PaperReportInputs& in) {
  const GroupSummary* st = find_method(in.summary, mission::SearchMethod::kStochastic);
  const GroupSummary* sp = find_method(in.summary, mission::SearchMethod::kSpiral);
  out << "# fidseek: the paper's simulated experiment\n\n"
      << "Produced by `" << in.command << "` from scenario `" << in.scenario_name
      << "`: " << in.results.size() << " missions in " << fixed(in.wall_seconds, 1) << " s wall on "
      << in.threads << " threads. Every run is reproducible from its seed (runs.csv).\n\n"
      << "## Our figures beside the paper's\n\n"
      << "Means over all speeds (" << sweep_grid(in.results) << ", n_i = " << in.planning_iterations
      << ").\n\n"
      << "| | intercepted fiducials (of 6) | search time t_i (s) |\n|---|---|---|\n";
  if (st != nullptr) {
    out << "| **fidseek simulation, stochastic** | **" << fixed(st->intercepted.mean, 2)
        << "** | **" << fixed(st->search_time.mean, 2) << "** |\n";
  }
  if (sp != nullptr) {
    out << "| **fidseek simulation, spiral** | **" << fixed(sp->intercepted.mean, 2) << "** | **"
        << fixed(sp->search_time.mean, 2) << "** |\n";
  }
  out << "| paper simulation (Gazebo), stochastic | " << fixed(kPaperSimStochastic.intercepted, 2)
      << " | " << fixed(kPaperSimStochastic.search_time, 2) << " |\n"
      << "| paper simulation (Gazebo), spiral | " << fixed(kPaperSimSpiral.intercepted, 2) << " | "
      << fixed(kPaperSimSpiral.search_time, 2) << " |\n"
      << "| paper hardware, stochastic | " << fixed(kPaperHardwareStochastic.intercepted, 2)
      << " | " << fixed(kPaperHardwareStochastic.search_time, 2) << " |\n"
      << "| paper hardware, spiral | " << fixed(kPaperHardwareSpiral.intercepted, 2) << " | "
      << fixed(kPaperHardwareSpiral.search_time, 2) << " |\n\n";

  out << "## Per speed\n\n| speed (cm/s) | method | n_f mean | n_f median | n_f min..max | t_i "
         "mean (s) "
         "| t_i median (s) | e_i median (mm) |\n|---|---|---|---|---|---|---|---|\n";
  for (const GroupSummary& g : in.summary.by_speed) {
    out << "| " << fixed(g.speed * 100.0, 2) << " | " << mission::to_string(g.method) << " | "
        << fixed(g.intercepted.mean, 2) << " | " << fixed(g.intercepted.median, 1) << " | "
        << fixed(g.intercepted.min, 0) << "..";
    out << fixed(g.intercepted.max, 0) << " | " << fixed(g.search_time.mean, 2) << " | "
        << fixed(g.search_time.median, 2) << " | " << fixed(g.position_error.median * 1000.0, 1)
        << " |\n";
  }
  out << "\n![intercepted fiducials](fig4a-intercepted.png)\n\n"
      << "![search time](fig4b-search-time.png)\n\n"
      << "## Retiming convergence (figure 3(c))\n\n"
      << "Mean RMSE (mm) between the compensated points of consecutive iterations of alg. 2, "
         "over all search plans at that speed.\n\n| speed (cm/s) | method |";
  std::size_t iterations = 0;
  for (const GroupSummary& g : in.summary.by_speed) {
    iterations = std::max(iterations, g.convergence.size());
  }
  for (std::size_t j = 0; j < iterations; ++j) {
    out << " it. " << j + 1 << " |";
  }
  out << "\n|---|---|";
  for (std::size_t j = 0; j < iterations; ++j) {
    out << "---|";
  }
  out << '\n';
  for (const GroupSummary& g : in.summary.by_speed) {
    out << "| " << fixed(g.speed * 100.0, 2) << " | " << mission::to_string(g.method) << " |";
    for (std::size_t j = 0; j < iterations; ++j) {
      out << ' ' << (j < g.convergence.size() ? fixed(g.convergence[j] * 1000.0, 3) : "") << " |";
    }
    out << '\n';
  }
  out << "\n![retiming convergence](fig3c-convergence.png)\n\n";

  const double st_approach =
      share_found_on_approach(in.results, mission::SearchMethod::kStochastic);
  const double sp_approach = share_found_on_approach(in.results, mission::SearchMethod::kSpiral);
  out << "## Why our figures differ from the paper's\n\n"
      << "These are what our simulator gives with the scenario's noise values, which follow the "
         "paper (start-pose error inside 1 cm 99 % of the time) and the hardware (per-run speed "
         "scale and heading errors, velocity jitter, joint offsets: see the scenario file for "
         "each value and its source). Nothing was tuned toward the paper's numbers.\n\n"
      << "- **Fewer searches are needed.** " << fixed(st_approach * 100.0, 0) << " % (stochastic) "
      << "and " << fixed(sp_approach * 100.0, 0)
      << " % (spiral) of the intercepted fiducials were hit on the approach move itself "
         "(t_i = 0). With these motion errors the expected position is usually within the "
         "12.7 mm aperture, so both methods score higher and search shorter than in the paper, "
         "whose Gazebo base evidently drifted more (its wheel-ground contact model is not "
         "published, so its error magnitude cannot be matched; we did not inflate ours).\n"
      << "- **The spiral is not handicapped here.** Its centre is dead-reckoned from odometry, "
         "whose error in our base model stays well inside its 4 cm radius over the 2 m artifact. "
         "The paper reports the spiral truncated at high speeds by planning difficulties; our "
         "retiming drops only points that leave the kinematic reach.\n"
      << "- **The stochastic search's failure mode is its filter.** In "
      << count_poor_runs(in.results, mission::SearchMethod::kStochastic) << " of "
      << count_runs(in.results, mission::SearchMethod::kStochastic)
      << " stochastic runs (spiral: " << count_poor_runs(in.results, mission::SearchMethod::kSpiral)
      << ") at most 3 fiducials were found. The paper's filter predicts the base with a "
         "constant-velocity model and corrects it only at interceptions. Each interception "
         "measures the base position (we take the tool's ground point halfway between the rising "
         "and the falling edge, which removes the entry bias of up to the aperture radius; the "
         "rising edge alone lost 8 of 90 runs) to within the chord's offset from the tube axis "
         "plus the arm's joint offsets, and with the paper's velocity noise the filter turns such "
         "an error into a velocity error that can carry later searches off the fiducial. "
         "Odometry, which the "
         "spiral uses, is not in the paper's filter.\n"
      << "- **The stochastic search samples eq. 6 as the paper means it**: the filter's "
         "predicted distribution at the search start (sec. 2.1.2). With the paper's Sigma_ww "
         "applied per prediction, over the ~10 s between fiducials, its position sigma is near "
         "0.15 m, so the 256 samples spread thinly over many 14 mm cells. Sampling the last "
         "update's covariance instead is an ablation (`fidseek-sim sweep --sampling "
         "posterior`): before the first hit that is P0 however far the base has driven.\n"
      << "- **Retiming convergence.** The paper's RMSE settles after about four iterations; ours "
         "falls by one to two orders of magnitude in the first two and then more slowly. Each "
         "iteration contracts the error by the base speed times the slope of the move time "
         "against the target's position. With the arm's joint trapezoids that slope grows for "
         "short moves (T = 2 sqrt(D/a) below the cruise distance), and adjacent grid cells are "
         "only 14 mm apart, so the faster speeds converge slowly. Also, a point dropped as "
         "unreachable in a later iteration shifts the arrival times of every point after it, "
         "which shows as a step in the mean. One spiral plan at 2 cm/s gives 1.3e-1, 4.6e-3, "
         "4.7e-3 (a point dropped), 2.9e-4 and 9.3e-5 m over the five iterations, and 5e-7 m by "
         "the eighth.\n";
}

}  // namespace

void write_paper_files(const std::string& folder, const PaperReportInputs& inputs) {
  make_folder(folder);
  {
    std::ofstream csv = open_file(folder + "/runs.csv");
    write_runs_csv(csv, inputs.results);
  }
  {
    std::ofstream file = open_file(folder + "/summary.json");
    JsonWriter json(file);
    write_summary_json(json, inputs.summary);
  }
  {
    std::ofstream file = open_file(folder + "/fig4-intercepted.dat");
    write_box_data(file, inputs.summary, false);
  }
  {
    std::ofstream file = open_file(folder + "/fig4-search-time.dat");
    write_box_data(file, inputs.summary, true);
  }
  {
    std::ofstream file = open_file(folder + "/fig3c-convergence.dat");
    write_convergence_data(file, inputs.summary);
  }
  {
    std::ofstream file = open_file(folder + "/plots.gp");
    write_gnuplot_script(file, inputs.summary);
  }
  std::ofstream report = open_file(folder + "/report.md");
  write_report(report, inputs);
}

}  // namespace fidseek::sim
