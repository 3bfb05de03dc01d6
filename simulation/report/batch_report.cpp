#include "simulation/report/batch_report.hpp"

#include <fstream>
#include <iomanip>

#include "simulation/experiment/report_files.hpp"
#include "simulation/experiment/statistics.hpp"

namespace fidseek::sim {

namespace {

// Methods in the order they first appear; their index is the box's x position.
std::vector<std::string> methods_of(const std::vector<RunFigures>& runs) {
  std::vector<std::string> methods;
  for (const RunFigures& r : runs) {
    bool known = false;
    for (const std::string& m : methods) {
      known = known || m == r.method;
    }
    if (!known) {
      methods.push_back(r.method);
    }
  }
  return methods;
}

enum class Quantity { kIntercepted, kSearchTime, kErrorMm };

std::vector<double> values_of(const std::vector<RunFigures>& runs, const std::string& method,
                              Quantity q) {
  std::vector<double> values;
  for (const RunFigures& r : runs) {
    if (r.method != method) {
      continue;
    }
    if (q == Quantity::kIntercepted) {
      values.push_back(r.intercepted);
      continue;
    }
    for (const FiducialLine& f : r.fiducials) {
      if (f.state == "intercepted") {
        values.push_back(q == Quantity::kSearchTime ? f.search_time : f.error * 1000.0);
      }
    }
  }
  return values;
}

// Box-plot rows as the paper report's: x min q1 median q3 max mean count.
void write_box_data(const std::string& path, const std::vector<RunFigures>& runs, Quantity q) {
  std::ofstream out = open_file(path);
  out << std::setprecision(17) << "# method_index method x min q1 median q3 max mean count\n";
  const std::vector<std::string> methods = methods_of(runs);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const Distribution d = describe(values_of(runs, methods[m], q));
    out << m << ' ' << methods[m] << ' ' << m + 1 << ' ' << d.min << ' ' << d.q1 << ' ' << d.median
        << ' ' << d.q3 << ' ' << d.max << ' ' << d.mean << ' ' << d.count << '\n';
  }
}

void write_figures(std::ostream& out, std::size_t methods, const char* ext) {
  out << "ext = \"" << ext << "\"\nset output \"batch.\".ext\n"
      << "set multiplot layout 1,3 title \"runs compared (box: quartiles, bar: median, whiskers: "
         "min and max, point: mean)\"\n"
      << "set boxwidth 0.3 absolute\nset grid ytics\nset xrange [0.4:" << methods + 0.6 << "]\n";
  const char* files[] = {"batch-intercepted.dat", "batch-search-time.dat", "batch-error.dat"};
  const char* titles[] = {"intercepted fiducials per run", "search time t_i (s)",
                          "position error e_i (mm)"};
  for (int k = 0; k < 3; ++k) {
    out << "set title \"" << titles[k] << "\"\nset yrange [0:*]\n"
        << "plot \"" << files[k]
        << "\" using 3:5:4:8:7:xticlabels(2) with candlesticks whiskerbars lc rgb \"#1f4e9c\" "
           "notitle, \\\n"
           "     \"\" using 3:6:6:6:6 with candlesticks lc rgb \"#c00000\" lw 2 notitle, \\\n"
           "     \"\" using 3:9 with points pt 7 ps 1 lc rgb \"#2a9d2a\" notitle\n";
  }
  out << "unset multiplot\n";
}

}  // namespace

void write_batch_report(const std::string& folder, const BatchReportInputs& in) {
  make_folder(folder);
  {
    std::ofstream csv = open_file(folder + "/runs.csv");
    csv << std::setprecision(17)
        << "run,method,speed_m_s,complete,outcome,fiducial,state,search_time_s,position_error_m,"
           "points_tried,plans\n";
    for (const RunFigures& r : in.runs) {
      for (const FiducialLine& f : r.fiducials) {
        const bool hit = f.state == "intercepted";
        csv << r.name << ',' << r.method << ',' << r.speed_m_s << ',' << (r.complete ? 1 : 0) << ','
            << r.outcome << ',' << f.index << ',' << f.state << ','
            << (hit ? std::to_string(f.search_time) : "") << ','
            << (hit ? std::to_string(f.error) : "") << ',' << f.points_tried << ',' << f.plans
            << '\n';
      }
    }
  }
  write_box_data(folder + "/batch-intercepted.dat", in.runs, Quantity::kIntercepted);
  write_box_data(folder + "/batch-search-time.dat", in.runs, Quantity::kSearchTime);
  write_box_data(folder + "/batch-error.dat", in.runs, Quantity::kErrorMm);
  const std::size_t methods = methods_of(in.runs).size();
  {
    std::ofstream gp = open_file(folder + "/batch.gp");
    gp << "# Box plots across runs; run `gnuplot batch.gp` in this folder.\n"
          "set datafile commentschars \"#\"\n"
          "set terminal pngcairo size 1200,450 font \"sans,11\"\n";
    write_figures(gp, methods, "png");
    gp << "set terminal svg size 1200,450 dynamic font \"sans,12\"\n";
    write_figures(gp, methods, "svg");
  }
  std::ofstream md = open_file(folder + "/report.md");
  md << "# " << in.runs.size() << " runs\n\nProduced by `" << in.command
     << "`. Each run's own report is in the folder named after it.\n\n"
     << "| run | method | speed (cm/s) | log | outcome | intercepted | t_i mean (s) | t_i worst "
        "(s) | e_i mean (mm) | e_i worst (mm) | duration (s) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunFigures& r : in.runs) {
    const bool any = r.intercepted > 0;
    md << "| [" << r.name << "](" << r.name << "/report.md) | " << r.method << " | "
       << fixed(r.speed_m_s * 100.0, 2) << " | " << (r.complete ? "complete" : "**incomplete**")
       << " | " << (r.outcome.empty() ? "-" : r.outcome) << " | " << r.intercepted << " of "
       << r.fiducials.size() << " | " << (any ? fixed(r.mean_search_time, 2) : "-") << " | "
       << (any ? fixed(r.worst_search_time, 2) : "-") << " | "
       << (any ? fixed(r.mean_error * 1000.0, 1) : "-") << " | "
       << (any ? fixed(r.worst_error * 1000.0, 1) : "-") << " | " << fixed(r.duration_s, 1)
       << " |\n";
  }
  md << "\n| method | runs | intercepted per run: mean (min..max) | t_i median (s) | e_i median "
        "(mm) |\n|---|---|---|---|---|\n";
  for (const std::string& m : methods_of(in.runs)) {
    const Distribution n = describe(values_of(in.runs, m, Quantity::kIntercepted));
    const Distribution t = describe(values_of(in.runs, m, Quantity::kSearchTime));
    const Distribution e = describe(values_of(in.runs, m, Quantity::kErrorMm));
    md << "| " << m << " | " << n.count << " | " << fixed(n.mean, 2) << " (" << fixed(n.min, 0)
       << ".." << fixed(n.max, 0) << ") | " << (t.count > 0 ? fixed(t.median, 2) : "-") << " | "
       << (e.count > 0 ? fixed(e.median, 1) : "-") << " |\n";
  }
  md << "\n![runs compared](batch.png)\n";
  if (!in.unreadable.empty()) {
    md << "\n## Runs without a report\n\n";
    for (const std::string& u : in.unreadable) {
      md << "- " << u << "\n";
    }
  }
}

}  // namespace fidseek::sim
